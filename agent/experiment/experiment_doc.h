// A document whose experiment tables are generated (EXPERIMENTS.md): each section between
//   <!-- begin tables:PLAN -->
//   <!-- end tables:PLAN -->
// holds PLAN's tables and claims (experiment_tables.h) computed from a results file, its
// headings one level down. The prose around the markers is the document's own; the figures
// inside come from the results alone, so that a test can recompute the document and diff it.
#pragma once

#include "agent/experiment/experiment_results.h"

#include <string>
#include <vector>

namespace emnav::agent {

// `doc` with every marked section recomputed from `rows`. Throws emnav::Error naming `doc_name`
// for a begin marker without its end or an unknown plan; `results_name` is what the tables'
// errors name.
std::string renderMarkedTables(const std::string& doc, const std::vector<ResultRow>& rows, const std::string& doc_name,
                               const std::string& results_name);

}  // namespace emnav::agent
