// The seam between the agent and whatever it navigates: plain structs, no torch, so that the
// Simulator adapter, the synthetic test environment and a remote actor can all fill them.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace emnav::agent {

enum class Task : std::uint8_t { kVln = 0, kNdh = 1 };
constexpr int kNumTasks = 2;
const char* taskName(Task t);
Task parseTask(const std::string& name);  // "vln" | "ndh"; throws emnav::Error otherwise

constexpr int kNumViews = 36;  // viewIndex = 12 * elevationIndex + headingIndex (MatterSim)

// One episode as the agent sees it. `key` is opaque to the agent: it tells the environment
// which of its episodes to start (an index into its own list).
struct Episode {
  std::string id;           // instr_id for predictions
  std::vector<int> tokens;  // instruction / dialog history, already in vocabulary ids
  Task task = Task::kVln;
  int house = 0;  // house index, the environment classifier's label
  std::int64_t key = 0;
};

// What the agent observes at one step. Candidate 0 is always "stop" (MatterSim's
// navigableLocations[0], the stay-here location); candidates 1..K-1 are navigable
// directions. Features are F floats each: the CNN feature of the view plus its
// orientation [sin heading, cos heading, sin elevation, cos elevation].
struct Observation {
  int feature_dim = 0;
  // [36 * F]; shared because the same viewpoint's features are seen by many steps (an
  // environment may alias memory-mapped storage with a no-op deleter).
  std::shared_ptr<const float> views;
  std::vector<float> candidates;        // [K * F]
  int num_candidates = 0;               // K >= 1
  std::vector<std::uint8_t> navigable;  // [K] 1 = can be chosen; empty = all can
  int teacher_action = -1;              // the demonstrated / shortest-path action, -1 if unknown
  std::string viewpoint;                // for predictions (R2R leaderboard format)
  // [K] the viewpoint each candidate leads to (0: this one), for logs; empty = not given.
  std::vector<std::string> candidate_viewpoints;
  float heading = 0, elevation = 0;
  // For --finetune-vision (the CNN trained with the policy): the 36 rendered views as uint8
  // RGB [36 * H * W * 3] (view_images.h; may alias a mapping), and the view each candidate's
  // feature came from [K]. Null / empty when the environment has no images.
  std::shared_ptr<const std::uint8_t> images;
  int image_width = 0, image_height = 0;
  std::vector<int> candidate_views;
};

struct StepResult {
  Observation observation;  // meaningless when done
  float reward = 0;         // shaped reward of the action just taken
  bool done = false;
};

// One running episode at a time; an actor owns one per batch slot.
class Environment {
 public:
  virtual ~Environment() = default;
  virtual Observation reset(const Episode& episode) = 0;
  virtual StepResult step(int action) = 0;  // action indexes the last observation's candidates
};

}  // namespace emnav::agent
