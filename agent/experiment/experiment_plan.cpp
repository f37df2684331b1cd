#include "agent/experiment/experiment_plan.h"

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

namespace {

// The dialog inputs of the ndh-inputs and encoders plans: the flag value and a name suffix.
// t0,ai is every run's default (tools/demo_training.cpp), so its configurations are the plain
// st-ndh and mt-envag, shared with table1.
struct DialogInput {
  const char *value, *suffix, *label;
};
constexpr DialogInput kDialogInputs[] = {
    {"t0", "-t0", "t0"}, {"t0,ai", "", "t0 + A_i"}, {"t0,ai,qi", "-t0aiqi", "t0 + A_i + Q_i"}, {"all", "-all", "all"}};
// The fixed-paths plan: training paths in all (the default data has 2,080 NDH and 3,600 VLN
// training episodes, so every fraction up to 0.8 fits) and the VLN fractions.
constexpr const char* kFixedPaths = "2000";
constexpr const char* kVlnFractions[] = {"0", "0.1", "0.2", "0.3", "0.4", "0.6", "0.8"};

std::vector<std::string> with(std::vector<std::string> flags, const std::vector<std::string>& more) {
  flags.insert(flags.end(), more.begin(), more.end());
  return flags;
}

}  // namespace

const std::vector<Configuration>& configurations() {
  // ST-RCM is the single-task agent without the environment classifier; EnvAg adds the
  // classifier behind the gradient reversal layer; "aware" trains the classifier without the
  // reversal (the paper's environment-aware ablation, Table 4).
  static const std::vector<Configuration> all = [] {
    std::vector<Configuration> all = {
        {"st-vln", "ST-RCM (VLN)", {"--task", "vln", "--env-loss", "none"}},
        {"st-ndh", "ST-RCM (NDH)", {"--task", "ndh", "--env-loss", "none"}},
        {"st-vln-envag", "ST-RCM + EnvAg (VLN)", {"--task", "vln", "--env-loss", "agnostic"}},
        {"st-ndh-envag", "ST-RCM + EnvAg (NDH)", {"--task", "ndh", "--env-loss", "agnostic"}},
        {"st-vln-aware", "ST-RCM + env-aware (VLN)", {"--task", "vln", "--env-loss", "aware"}},
        {"st-ndh-aware", "ST-RCM + env-aware (NDH)", {"--task", "ndh", "--env-loss", "aware"}},
        {"mt", "MT-RCM", {"--task", "vln,ndh", "--env-loss", "none"}},
        {"mt-envag", "MT-RCM + EnvAg", {"--task", "vln,ndh", "--env-loss", "agnostic"}},
    };
    const std::vector<std::string> st_ndh = {"--task", "ndh", "--env-loss", "none"},
                                   mt_envag = {"--task", "vln,ndh", "--env-loss", "agnostic"};
    for (const auto& in : kDialogInputs) {
      const std::string suffix = in.suffix, label = std::string(" (") + in.label + ")";
      if (!suffix.empty()) {
        all.push_back({"st-ndh" + suffix, "ST-RCM (NDH)" + label, with(st_ndh, {"--ndh-inputs", in.value})});
        all.push_back({"mt-envag" + suffix, "MT-RCM + EnvAg" + label, with(mt_envag, {"--ndh-inputs", in.value})});
      }
      all.push_back({"mt-envag-sep" + suffix, "MT-RCM + EnvAg, separate encoders" + label,
                     suffix.empty() ? with(mt_envag, {"--separate-encoders"})
                                    : with(mt_envag, {"--separate-encoders", "--ndh-inputs", in.value})});
    }
    all.push_back({"st-ndh-loc", "ST-RCM (NDH), reward: exact location", with(st_ndh, {"--ndh-reward", "location"})});
    all.push_back(
        {"mt-envag-loc", "MT-RCM + EnvAg, reward: exact location", with(mt_envag, {"--ndh-reward", "location"})});
    for (const char* f : kVlnFractions)
      all.push_back({std::string("mt-envag-vln") + f, std::string("MT-RCM + EnvAg, VLN fraction ") + f,
                     with(mt_envag, {"--total-paths", kFixedPaths, "--vln-fraction", f})});
    return all;
  }();
  return all;
}

const std::vector<Claim>& claims() {
  // The claims. "Unseen" is the test split.
  static const std::vector<Claim> all = [] {
    std::vector<Claim> all = {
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
    Claim shared{6, "A shared language encoder beats separate ones on unseen NDH progress and VLN SR", {}};
    for (const auto& in : kDialogInputs)
      for (const auto& [task, metric] : {std::pair{"ndh", "progress"}, {"vln", "sr"}})
        shared.comparisons.push_back(
            {task, metric, "test", std::string("mt-envag") + in.suffix, std::string("mt-envag-sep") + in.suffix});
    all.push_back(shared);
    all.push_back({7,
                   "Rewarding distance to the goal room beats distance to the exact location, on unseen NDH",
                   {{"ndh", "progress", "test", "st-ndh", "st-ndh-loc"},
                    {"ndh", "progress", "test", "mt-envag", "mt-envag-loc"}}});
    all.push_back({8,
                   "Under a fixed number of paths, a VLN fraction of 0.1-0.3 beats 0 on unseen NDH progress",
                   {{"ndh", "progress", "test", "mt-envag-vln0.1", "mt-envag-vln0"},
                    {"ndh", "progress", "test", "mt-envag-vln0.2", "mt-envag-vln0"},
                    {"ndh", "progress", "test", "mt-envag-vln0.3", "mt-envag-vln0"}}});
    return all;
  }();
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
  TableLayout inputs{"Table 2: dialog history inputs (NDH)",
                     "t0: the target; A_i / Q_i: the last oracle answer / navigator question; all: every turn. "
                     "The paper's figures for this table are not reproduced here.",
                     {}};
  TableLayout encoders{"Table 3: shared vs separate language encoders (MT-RCM + EnvAg)",
                       "Separate: one encoder per task (--separate-encoders). The paper's figures for this table are "
                       "not reproduced here.",
                       {}};
  std::vector<std::string> input_configs, encoder_configs;
  for (const auto& in : kDialogInputs) {
    const std::string suffix = in.suffix;
    inputs.rows.push_back({std::string("NDH only, ") + in.label, "", "st-ndh" + suffix, {}});
    inputs.rows.push_back({std::string("MT-RCM + EnvAg, ") + in.label, "mt-envag" + suffix, "mt-envag" + suffix, {}});
    encoders.rows.push_back({std::string("shared, ") + in.label, "mt-envag" + suffix, "mt-envag" + suffix, {}});
    encoders.rows.push_back(
        {std::string("separate, ") + in.label, "mt-envag-sep" + suffix, "mt-envag-sep" + suffix, {}});
    input_configs.insert(input_configs.end(), {"st-ndh" + suffix, "mt-envag" + suffix});
    encoder_configs.insert(encoder_configs.end(), {"mt-envag" + suffix, "mt-envag-sep" + suffix});
  }
  const TableLayout reward{"Reward shaping (NDH): distance to the goal room vs to the exact location",
                           "location: the reference path's last viewpoint (--ndh-reward location). The paper's figures "
                           "for this table are not reproduced here.",
                           {{"NDH only, room", "", "st-ndh", {}},
                            {"NDH only, location", "", "st-ndh-loc", {}},
                            {"MT-RCM + EnvAg, room", "mt-envag", "mt-envag", {}},
                            {"MT-RCM + EnvAg, location", "mt-envag-loc", "mt-envag-loc", {}}}};
  TableLayout fixed{std::string("Fixed number of training paths (") + kFixedPaths + "), VLN fraction (MT-RCM + EnvAg)",
                    "The rest of the paths are NDH dialogs; a fraction of 0 trains no VLN. The paper's figures for "
                    "this table are not reproduced here.",
                    {}};
  std::vector<std::string> fixed_configs;
  for (const char* f : kVlnFractions) {
    const std::string name = std::string("mt-envag-vln") + f;
    fixed.rows.push_back({std::string("VLN fraction ") + f, std::string(f) == "0" ? "" : name, name, {}});
    fixed_configs.push_back(name);
  }
  auto unionOf = [](std::initializer_list<const std::vector<std::string>*> lists) {
    std::vector<std::string> out;
    for (const auto* l : lists)
      for (const auto& c : *l)
        if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
    return out;
  };
  const std::vector<std::string> table1_configs = {"st-vln",       "st-ndh", "st-vln-envag",
                                                   "st-ndh-envag", "mt",     "mt-envag"},
                                 env_configs = {"st-vln", "st-vln-aware", "st-vln-envag",
                                                "st-ndh", "st-ndh-aware", "st-ndh-envag"},
                                 reward_configs = {"st-ndh", "st-ndh-loc", "mt-envag", "mt-envag-loc"};
  static const std::vector<Plan> all = {
      {"table1",
       "the paper's Table 1: ST-RCM on VLN and on NDH, each with EnvAg, MT-RCM, MT-RCM + EnvAg",
       table1_configs,
       {table1},
       {1, 2, 3, 5}},
      {"env",
       "the paper's Table 4: environment loss none / aware / agnostic, for VLN and for NDH",
       env_configs,
       {env},
       {4}},
      {"ndh-inputs",
       "the paper's Table 2: NDH dialog inputs t0; t0 + A_i; t0 + A_i + Q_i; all, NDH only and multitask",
       input_configs,
       {inputs},
       {}},
      {"encoders",
       "the paper's Table 3: shared vs separate language encoders, with each dialog input",
       encoder_configs,
       {encoders},
       {6}},
      {"reward", "NDH rewarded by distance to the goal room vs to the exact location", reward_configs, {reward}, {7}},
      {"fixed-paths",
       std::string("a fixed number of training paths (") + kFixedPaths +
           ") with VLN fractions 0, 0.1, 0.2, 0.3, 0.4, 0.6, 0.8 (needs that many NDH training dialogs)",
       fixed_configs,
       {fixed},
       {8}},
      {"paper",
       "every plan above (the configurations they share run once)",
       unionOf({&table1_configs, &env_configs, &input_configs, &encoder_configs, &reward_configs, &fixed_configs}),
       {table1, env, inputs, encoders, reward, fixed},
       {1, 2, 3, 4, 5, 6, 7, 8}},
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
