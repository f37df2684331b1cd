// `emnav gen-tasks`: VLN (R2R format) and NDH (CVDN format) tasks on generated houses, per
// split, with vocabularies and statistics. Graphs are read from `emnav graph` outputs when
// present and built otherwise (sim/task_house_io.h); the graphs used are written to
// OUT/graphs so that `emnav eval --graphs OUT/graphs` scores the tasks.
#include "assets/core/atomic_file.h"
#include "assets/core/progress.h"
#include "render/parallel.h"
#include "sim/episodes/task_generator.h"
#include "sim/episodes/task_house_io.h"
#include "sim/nav/connectivity.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

#include <unistd.h>

#include <cstdio>
#include <exception>
#include <filesystem>

namespace emnav::tools {
namespace {

struct GenTasksOptions {
  std::string houses, out, graphs;
  sim::TaskGenConfig gen;
  int vis_size = 48;
  int threads = 0;
};

void printStats(const nlohmann::json& st) {
  std::printf("%-10s %6s %7s %7s %7s | %6s %6s %7s %7s %8s %8s\n", "split", "paths", "instr", "words", "len_m", "games",
              "inst", "w/inst", "w/dlg", "player_m", "dlg_m");
  for (const auto& [name, s] : st["splits"].items())
    std::printf("%-10s %6d %7d %7.1f %7.2f | %6d %6d %7.1f %7.1f %8.2f %8.2f\n", name.c_str(),
                s["vln_paths"].get<int>(), s["vln_instructions"].get<int>(),
                s["vln_words_per_instruction"].get<double>(), s["vln_path_length_m"].get<double>(),
                s["ndh_dialogs"].get<int>(), s["ndh_instances"].get<int>(), s["ndh_words_per_instance"].get<double>(),
                s["ndh_words_per_dialog"].get<double>(), s["ndh_player_path_m"].get<double>(),
                s["ndh_dialog_path_m"].get<double>());
  std::printf("vocabulary (count >= %d in train): vln %d, ndh %d, joint %d\n", st["vocab"]["min_count"].get<int>(),
              st["vocab"]["vln"].get<int>(), st["vocab"]["ndh"].get<int>(), st["vocab"]["joint"].get<int>());
  const auto& unlabelled = st["rooms"]["unlabelled_houses"];
  if (!unlabelled.empty())
    std::printf(
        "%zu house(s) with unlabelled rooms (%s): their instructions use turns, doors and objects, not room "
        "names\n",
        unlabelled.size(), unlabelled.dump().c_str());
}

void runGenTasks(const GenTasksOptions& o) {
  namespace fs = std::filesystem;
  const auto refs = sim::listHouses(o.houses);
  sim::VisibilityConfig vis;
  vis.width = o.vis_size;
  vis.height = o.vis_size * 3 / 4;
  // One house per thread: building a graph is serial work, and a house's graph and visibility
  // depend on the house alone, so the outputs are the same for any thread count.
  const int threads = resolveThreads(o.threads);
  vis.threads = refs.size() > 1 ? 1 : threads;
  std::vector<sim::TaskHouse> houses;
  std::vector<sim::LoadedHouse> loaded(refs.size());
  {
    Progress bar("houses", refs.size(), isatty(2));
    std::vector<std::exception_ptr> failed(refs.size());
    render::parallelFor(refs.size(), threads, [&](std::size_t i, int) {
      try {
        loaded[i] = sim::loadTaskHouse(refs[i], o.houses, o.graphs, vis);
      } catch (...) {
        failed[i] = std::current_exception();
      }
      bar.tick();
    });
    for (const auto& e : failed)  // the first house's error in list order, whatever the timing
      if (e) std::rethrow_exception(e);
  }
  for (const auto& l : loaded) houses.push_back(l.house);
  const sim::GeneratedTasks t = sim::generateTasks(houses, o.gen);
  // All outputs go to a temporary folder renamed at the end: nothing half-written.
  AtomicPath out(o.out);
  fs::create_directories(out.tmp() / "graphs");
  sim::writeGeneratedTasks(t, out.tmp());
  for (const auto& l : loaded) sim::writeGraph(*l.house.graph, out.tmp() / "graphs", l.sidecar);
  nlohmann::json splits;
  for (const auto& r : refs) splits[r.split].push_back(r.scan);
  writeJsonAtomic(out.tmp() / "splits.json", splits);
  nlohmann::json cfg = o.gen.toJson();
  cfg["houses"] = o.houses;
  cfg["graphs"] = o.graphs;
  cfg["out"] = o.out;
  cfg["vis_size"] = o.vis_size;
  int built = 0;
  for (const auto& l : loaded) built += l.built;
  cfg["graphs_built"] = built;
  writeConfig(out.tmp(), "gen-tasks", cfg);
  out.commit();
  printStats(t.stats);
  std::printf("wrote %s (%d graphs built, %zu read)\n", o.out.c_str(), built, loaded.size() - std::size_t(built));
}

}  // namespace

void addGenTasksCommand(CLI::App& app) {
  auto o = std::make_shared<GenTasksOptions>();
  CLI::App* cmd = app.add_subcommand(
      "gen-tasks",
      "Generate VLN (R2R format) and NDH (CVDN format) tasks on generated houses: "
      "R2R_/NDH_{train,val_seen,val_unseen,test}.json, vocab_{vln,ndh,joint}.txt, stats.json, graphs/");
  cmd->add_option("--houses", o->houses, "folder of houses (houses.json with splits, or house folders with house.glb)")
      ->required();
  cmd->add_option("--out", o->out, "output folder (replaced)")->required();
  cmd->add_option("--graphs", o->graphs,
                  "folder of <scan>_connectivity.json to use (default: look in the houses, "
                  "else build)");
  cmd->add_option("--vln-per-house", o->gen.vln_per_house, "VLN paths per house (3 instructions each)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--ndh-per-house", o->gen.ndh_per_house, "NDH dialogs per house (one instance per turn)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--val-seen-fraction", o->gen.val_seen_fraction, "val_seen paths per train house, as a fraction")
      ->capture_default_str();
  cmd->add_flag("--terse-oracle", o->gen.dialog.terse_oracle,
                "NDH answers describe only the 2-3 steps the navigator heeds, not the whole planner path "
                "(CVDN-like terse answers; the planner path's last steps are then never said)");
  cmd->add_option("--seed", o->gen.seed, "random seed")->capture_default_str();
  cmd->add_option("--min-count", o->gen.min_vocab_count, "vocabulary: minimum count in the training text")
      ->capture_default_str();
  cmd->add_option("--vis-size", o->vis_size, "width of the semantic views rendered for landmark visibility")
      ->check(CLI::Range(8, 512))
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "render threads (0 = all cores)")->capture_default_str();
  cmd->callback([o] { runGenTasks(*o); });
}

}  // namespace emnav::tools
