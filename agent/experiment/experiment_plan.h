// The paper's experiments as data (`emnav experiment --plan NAME`, issue #19): each plan is a
// list of configurations (a name and the `emnav train` flags that make it), the tables it
// fills (laid out like the paper's, with the paper's own figures beside ours) and the claims it
// can decide. A configuration's run folder is named by its settings (configurationKey), so one
// that several plans share runs once. Plain header (no torch).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace emnav::agent {

struct Configuration {
  std::string name;                // "mt-envag"
  std::string label;               // "MT-RCM + EnvAg"
  std::vector<std::string> flags;  // `emnav train` flags: {"--task", "vln,ndh", "--env-loss", "agnostic"}
};

// The run folder's name for `flags` (e.g. "env-loss=agnostic_task=vln+ndh"): the flags sorted
// by name, so that the same settings give the same folder whatever the plan; commas become "+"
// (the name is also a results.csv field).
std::string configurationKey(const std::vector<std::string>& flags);

// One row of a results table: the configuration its VLN columns and its NDH columns come from
// (a single-task strategy is two runs, one per task), and the paper's figures (R2R / CVDN, mean
// of 3 runs; SR and SPL in %, progress in m) where the paper gives them.
struct PaperFigures {
  std::optional<double> vln_sr_seen, vln_sr_unseen, vln_spl_unseen, ndh_seen, ndh_unseen;
};
struct TableRow {
  std::string label;
  std::string vln, ndh;  // configuration names ("" = none)
  PaperFigures paper;
};
struct TableLayout {
  std::string title, note;
  std::vector<TableRow> rows;
};

// A claim: a list of comparisons, each "config A beats config B" on one task and metric, on a
// split, or on the seen-unseen gap (val_seen minus test: a smaller gap is better).
struct Comparison {
  std::string task;    // vln | ndh
  std::string metric;  // sr | spl | progress
  std::string split;   // test | val_seen | gap
  std::string better, worse;
};
struct Claim {
  int id = 0;
  std::string text;
  std::vector<Comparison> comparisons;
};

struct Plan {
  std::string name, about;
  std::vector<std::string> configurations;  // names
  std::vector<TableLayout> tables;
  std::vector<int> claims;  // ids in claims()
};

const std::vector<Configuration>& configurations();
const std::vector<Claim>& claims();
const std::vector<Plan>& plans();
std::vector<std::string> planNames();
// Throws emnav::Error naming `where` for an unknown name.
const Plan& planNamed(const std::string& name, const std::string& where = "--plan");
const Configuration& configurationNamed(const std::string& name);

}  // namespace emnav::agent
