#include "sim/tasks/r2r.h"

#include "assets/core/atomic_file.h"
#include "sim/tasks/task_json.h"

#include <unordered_set>

namespace emnav::sim {

namespace {
const char* const kR2RFields[] = {"distance", "scan", "path_id", "path", "heading", "instructions"};
}

std::vector<R2REntry> parseR2R(const nlohmann::json& doc, const std::string& file) {
  const auto& list = expectList(doc, file);
  std::vector<R2REntry> out;
  out.reserve(list.size());
  std::unordered_set<long long> ids;
  for (std::size_t i = 0; i < list.size(); ++i) {
    EntryReader r(list[i], file, i);
    R2REntry e;
    if (r.has("distance")) e.distance = r.num("distance");
    e.scan = r.str("scan");
    e.path_id = r.integer("path_id");
    e.path = r.strList("path");
    if (e.path.empty()) r.fail("path", "empty (needs at least the start viewpoint)");
    e.heading = r.num("heading");
    e.instructions = r.strList("instructions");
    if (!ids.insert(e.path_id).second) r.fail("path_id", "repeats path_id " + std::to_string(e.path_id));
    e.extra = r.otherFields(kR2RFields);
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<R2REntry> readR2R(const std::filesystem::path& file) { return parseR2R(readJson(file), file.string()); }

nlohmann::json r2rToJson(const R2REntry& e) {
  nlohmann::json j = nlohmann::json::object();
  if (e.distance) j["distance"] = *e.distance;
  j["scan"] = e.scan;
  j["path_id"] = e.path_id;
  j["path"] = e.path;
  j["heading"] = e.heading;
  j["instructions"] = e.instructions;
  for (auto it = e.extra.begin(); it != e.extra.end(); ++it) j[it.key()] = it.value();
  return j;
}

void writeR2R(const std::filesystem::path& file, const std::vector<R2REntry>& entries) {
  nlohmann::json doc = nlohmann::json::array();
  for (const auto& e : entries) doc.push_back(r2rToJson(e));
  writeJsonAtomic(file, doc, 2);
}

}  // namespace emnav::sim
