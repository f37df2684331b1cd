#include "agent/experiment/experiment_doc.h"

#include "agent/experiment/experiment_plan.h"
#include "agent/experiment/experiment_tables.h"
#include "assets/core/error.h"

#include <algorithm>
#include <sstream>

namespace emnav::agent {

namespace {

// Every heading one level down ("# x" -> "## x"), so the tables nest under the document's own.
std::string demoteHeadings(const std::string& md) {
  std::istringstream in(md);
  std::string line, out;
  while (std::getline(in, line)) out += (line.rfind('#', 0) == 0 ? "#" : "") + line + "\n";
  return out;
}

}  // namespace

std::string renderMarkedTables(const std::string& doc, const std::vector<ResultRow>& rows, const std::string& doc_name,
                               const std::string& results_name) {
  const std::string begin = "<!-- begin tables:";
  std::string out;
  std::size_t at = 0;
  for (;;) {
    const std::size_t b = doc.find(begin, at);
    if (b == std::string::npos) break;
    const std::size_t name_end = doc.find(" -->", b);
    if (name_end == std::string::npos) throw Error(doc_name, "a '" + begin + "' marker without its ' -->'");
    const std::string plan = doc.substr(b + begin.size(), name_end - b - begin.size());
    const std::string end_marker = "<!-- end tables:" + plan + " -->";
    const std::size_t e = doc.find(end_marker, name_end);
    if (e == std::string::npos) throw Error(doc_name, "'<!-- begin tables:" + plan + " -->' without its end marker");
    const auto names = planNames();
    if (std::find(names.begin(), names.end(), plan) == names.end())
      throw Error(doc_name, "tables of an unknown plan '" + plan + "'");
    const std::size_t content = name_end + 4;
    out += doc.substr(at, content - at);
    out += "\n" + demoteHeadings(experimentTables(rows, planNamed(plan), {results_name}));
    at = e;
  }
  return out + doc.substr(at);
}

}  // namespace emnav::agent
