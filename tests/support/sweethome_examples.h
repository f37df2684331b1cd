// The 9 example homes inside Debian's sweethome3d jar (real homes nobody here made): their
// Home.xml texts by name, and a skip for machines without the package.
#pragma once

#include "assets/sweethome_scene.h"
#include "assets/zip_archive.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace emnav::testkit {

// Name ("4BedroomHouse") -> Home.xml text; empty without the jar.
inline std::map<std::string, std::string> sweetHomeExamples() {
  static const std::string kExamples = "com/eteks/sweethome3d/io/resources/examples/";
  std::map<std::string, std::string> homes;
  const std::filesystem::path jar = assets::defaultSweetHomeCatalog();
  if (jar.empty()) return homes;
  assets::ZipArchive zip(jar);
  for (const auto& e : zip.entries())
    if (e.rfind(kExamples, 0) == 0 && e.size() > 4 && e.substr(e.size() - 4) == ".xml")
      homes[e.substr(kExamples.size(), e.size() - kExamples.size() - 4)] = zip.read(e);
  return homes;
}

}  // namespace emnav::testkit

#define SKIP_WITHOUT_SWEETHOME3D()                                                                           \
  if (emnav::assets::defaultSweetHomeCatalog().empty())                                                      \
  GTEST_SKIP() << "Debian's sweethome3d package is not installed (/usr/share/sweethome3d/sweethome3d.jar); " \
                  "tools/install-deps.sh --test installs it"
