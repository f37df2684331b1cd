#include "agent/experiment_plan.h"

#include "assets/core/check.h"
#include "assets/core/error.h"

#include <algorithm>
#include <map>

namespace emnav::agent {

std::string configurationKey(const std::vector<std::string>& flags) {
  std::vector<std::string> pairs;
  for (std::size_t i = 0; i < flags.size(); ++i) {
    std::string name = flags[i];
    while (!name.empty() && name[0] == '-') name.erase(0, 1);
    const bool has_value = i + 1 < flags.size() && flags[i + 1].rfind("--", 0) != 0;
    pairs.push_back(has_value ? name + "=" + flags[++i] : name);
  }
  std::sort(pairs.begin(), pairs.end());
  for (auto& p : pairs) std::replace(p.begin(), p.end(), ',', '+');  // a folder name and a CSV field
  std::string key;
  for (const auto& p : pairs) key += (key.empty() ? "" : "_") + p;
  return key.empty() ? "defaults" : key;
}

const std::vector<Configuration>& configurations() {
  // ST-RCM is the single-task agent without the environment classifier; EnvAg adds the
  // classifier behind the gradient reversal layer; "aware" trains the classifier without the
  // reversal (the paper's environment-aware ablation, Table 4).
  static const std::vector<Configuration> all = {
      {"st-vln", "ST-RCM (VLN)", {"--task", "vln", "--env-loss", "none"}},
      {"st-ndh", "ST-RCM (NDH)", {"--task", "ndh", "--env-loss", "none"}},
      {"st-vln-envag", "ST-RCM + EnvAg (VLN)", {"--task", "vln", "--env-loss", "agnostic"}},
      {"st-ndh-envag", "ST-RCM + EnvAg (NDH)", {"--task", "ndh", "--env-loss", "agnostic"}},
      {"st-vln-aware", "ST-RCM + env-aware (VLN)", {"--task", "vln", "--env-loss", "aware"}},
      {"st-ndh-aware", "ST-RCM + env-aware (NDH)", {"--task", "ndh", "--env-loss", "aware"}},
      {"mt", "MT-RCM", {"--task", "vln,ndh", "--env-loss", "none"}},
      {"mt-envag", "MT-RCM + EnvAg", {"--task", "vln,ndh", "--env-loss", "agnostic"}},
  };
  return all;
}

const std::vector<Claim>& claims() {
  // The claims 1-5 (6-8 need plans not implemented yet). "Unseen" is the test split.
  static const std::vector<Claim> all = {
      {1,
       "MT-RCM + EnvAg beats ST-RCM on unseen houses, on VLN SR and on NDH progress",
       {{"vln", "sr", "test", "mt-envag", "st-vln"}, {"ndh", "progress", "test", "mt-envag", "st-ndh"}}},
      {2,
       "MT-RCM beats ST-RCM on unseen houses, on NDH progress and on VLN SR",
       {{"ndh", "progress", "test", "mt", "st-ndh"}, {"vln", "sr", "test", "mt", "st-vln"}}},
      {3,
       "EnvAg beats no environment loss on unseen houses, for each task, single- and multitask",
       {{"vln", "sr", "test", "st-vln-envag", "st-vln"},
        {"ndh", "progress", "test", "st-ndh-envag", "st-ndh"},
        {"vln", "sr", "test", "mt-envag", "mt"},
        {"ndh", "progress", "test", "mt-envag", "mt"}}},
      {4,
       "Environment-aware training is best of none/aware/agnostic on seen houses and worst on unseen",
       {{"vln", "sr", "val_seen", "st-vln-aware", "st-vln"},
        {"vln", "sr", "val_seen", "st-vln-aware", "st-vln-envag"},
        {"vln", "sr", "test", "st-vln", "st-vln-aware"},
        {"vln", "sr", "test", "st-vln-envag", "st-vln-aware"},
        {"ndh", "progress", "val_seen", "st-ndh-aware", "st-ndh"},
        {"ndh", "progress", "val_seen", "st-ndh-aware", "st-ndh-envag"},
        {"ndh", "progress", "test", "st-ndh", "st-ndh-aware"},
        {"ndh", "progress", "test", "st-ndh-envag", "st-ndh-aware"}}},
      {5,
       "MT and EnvAg each shrink the seen-unseen gap (val_seen - test) against ST-RCM",
       {{"vln", "sr", "gap", "mt", "st-vln"},
        {"ndh", "progress", "gap", "mt", "st-ndh"},
        {"vln", "sr", "gap", "st-vln-envag", "st-vln"},
        {"ndh", "progress", "gap", "st-ndh-envag", "st-ndh"}}},
  };
  return all;
}

const std::vector<Plan>& plans() {
  const TableLayout table1{
      "Table 1: single-task vs multitask, with and without EnvAg",
      "Paper: R2R / CVDN val unseen (seen where given), mean of 3 runs. Ours: val_unseen selects the "
      "checkpoint (best.pt); test is the headline.",
      {{"ST-RCM", "st-vln", "st-ndh", {52.39, 42.93, 38.88, 6.49, 2.64}},
       {"ST-RCM + EnvAg", "st-vln-envag", "st-ndh-envag", {{}, 44.40, 40.30, {}, 3.15}},
       {"MT-RCM", "mt", "mt", {{}, 46.20, 44.19, {}, 4.36}},
       {"MT-RCM + EnvAg", "mt-envag", "mt-envag", {53.30, 47.22, 41.80, 5.07, 4.65}}}};
  const TableLayout env{"Table 4: environment loss none / aware / agnostic (single-task)",
                        "Paper: none = Table 1's ST-RCM, agnostic = ST-RCM + EnvAg; aware from the paper's Table 4.",
                        {{"none", "st-vln", "st-ndh", {52.39, 42.93, 38.88, 6.49, 2.64}},
                         {"aware", "st-vln-aware", "st-ndh-aware", {57.59, 38.83, {}, 8.38, 1.81}},
                         {"agnostic", "st-vln-envag", "st-ndh-envag", {{}, 44.40, 40.30, {}, 3.15}}}};
  static const std::vector<Plan> all = {
      {"table1",
       "the paper's Table 1: ST-RCM on VLN and on NDH, each with EnvAg, MT-RCM, MT-RCM + EnvAg",
       {"st-vln", "st-ndh", "st-vln-envag", "st-ndh-envag", "mt", "mt-envag"},
       {table1},
       {1, 2, 3, 5}},
      {"env",
       "the paper's Table 4: environment loss none / aware / agnostic, for VLN and for NDH",
       {"st-vln", "st-vln-aware", "st-vln-envag", "st-ndh", "st-ndh-aware", "st-ndh-envag"},
       {env},
       {4}},
      {"paper",
       "every plan above (the configurations they share run once)",
       {"st-vln", "st-ndh", "st-vln-envag", "st-ndh-envag", "mt", "mt-envag", "st-vln-aware", "st-ndh-aware"},
       {table1, env},
       {1, 2, 3, 4, 5}},
  };
  return all;
}

std::vector<std::string> planNames() {
  std::vector<std::string> out;
  for (const auto& p : plans()) out.push_back(p.name);
  return out;
}

const Plan& planNamed(const std::string& name, const std::string& where) {
  for (const auto& p : plans())
    if (p.name == name) return p;
  std::string known;
  for (const auto& n : planNames()) known += (known.empty() ? "" : ", ") + n;
  throw Error(where, "unknown plan '" + name + "' (plans: " + known + ")");
}

const Configuration& configurationNamed(const std::string& name) {
  for (const auto& c : configurations())
    if (c.name == name) return c;
  EMNAV_CHECK(false, "a plan names a configuration that configurations() lacks");
  return configurations().front();
}

}  // namespace emnav::agent
