// NDH (CVDN-style) dialogs on a TaskHouse. A game: a target object category in a goal room
// (end_panos = the room's nodes reachable from the start), a navigator that starts far from it, asks a question, gets
// an instruction from an oracle who sees and describes the next steps of the shortest path
// (planner_path, at most `planner_steps` edges as CVDN's), follows 1-3 steps of it and sometimes
// wanders, and asks again, until it stands in the goal room. One NdhEntry per turn, with the
// dialog history up to that turn, the navigator's path so far (nav_history, ending at the
// current node), the oracle's planner_path and the navigator's next moves (player_path) from
// the current node, as CVDN does.
#pragma once

#include "sim/episodes/instruction_generator.h"
#include "sim/tasks/ndh.h"

#include <random>
#include <vector>

namespace emnav::sim {

struct DialogConfig {
  int planner_steps = 5;            // edges of the oracle's view of the shortest path
  int max_turns = 7;                // question/answer pairs before the oracle walks it home
  double wander = 0.4;              // chance of 1-3 random steps after following an answer
  float min_start_distance = 6.0f;  // metres from the start to the goal room
  // The oracle describes only the 2-3 steps the navigator will heed, as CVDN's terse human
  // answers often do, instead of the whole planner path (the trusted supervision still walks
  // all of it, so the rest must be guessed).
  bool terse_oracle = false;
};

struct GeneratedDialog {
  std::vector<NdhEntry> instances;                    // one per turn
  std::vector<std::vector<NamedLandmark>> landmarks;  // per oracle answer (incl. the target)
  std::vector<std::string> full_player_path;
  int target_object = 0;
};

// Returns false when the house has no usable goal room/start pair. `game_idx` and the
// first `inst_idx` number the entries (inst_idx increments per instance). `rng` draws the
// game (goal, start, heading, the navigator's moves) and `words` everything said, so that a
// change to the wording leaves the games as they were.
bool generateDialog(const TaskHouse& h, const InstructionGrammar& grammar, const DialogConfig& cfg,
                    std::mt19937_64& rng, std::mt19937_64& words, long long game_idx, long long first_inst_idx,
                    GeneratedDialog& out);

}  // namespace emnav::sim
