// A generative grammar for R2R-style instructions over a path on a TaskHouse: rooms passed
// through ("leave the bedroom", "go through the hallway"), turns from the edge headings
// ("turn left", "bear right", "turn around"), and landmarks from the objects rendered in the
// node panoramas ("walk past the green sofa", "stop next to the white fridge"), with
// synonyms and three styles (detailed, room-level, landmark-level) so that the three
// instructions of a path differ. The same machinery gives the NDH oracle's partial
// instructions. Every landmark named is returned with the node it is visible from.
#pragma once

#include "sim/episodes/task_house.h"

#include <random>
#include <string>
#include <vector>

namespace emnav::sim {

struct NamedLandmark {
  int object = 0;      // object id
  int node = -1;       // path node the object is visible from (in TaskHouse::visible)
  std::string phrase;  // as written: "the green sofa"
};

struct GeneratedText {
  std::string text;
  std::vector<NamedLandmark> landmarks;
};

// Turn classes from a heading change (radians, clockwise positive = right).
enum class Turn { kStraight, kSlightLeft, kSlightRight, kLeft, kRight, kAround };
Turn classifyTurn(double delta);

class InstructionGrammar {
 public:
  explicit InstructionGrammar(const TaskHouse& house) : h_(house) {}

  // A full instruction for `path` (node indices, >= 2 nodes) starting with heading
  // `start_heading`; style 0 detailed, 1 room-level, 2 landmark-level.
  GeneratedText instruction(const std::vector<int>& path, double start_heading, int style, std::mt19937_64& rng) const;
  // The oracle's partial instruction for the next steps; ends with where the target is when
  // the steps reach the goal room (`target_phrase` "the plant", `goal_room` its region).
  GeneratedText partial(const std::vector<int>& path, double heading, int goal_room, const std::string& target_phrase,
                        std::mt19937_64& rng) const;

  // "left" / "right" / "ahead" / "behind you" of a heading relative to `facing`.
  static std::string sideOf(double heading, double facing);

  // What tells the step v -> next apart from the other neighbours of v that a listener
  // facing `facing` would read into the same turn words (same turn class, or within 30
  // degrees): "" when none does; else " into the kitchen" when next alone leads to its room,
  // or which of them to take, counted from the left after turning (" and take the left
  // one", " and take the middle one"). `names_room` (if given) tells which of the two it is.
  // `came_from` (the node the listener just left, if any) does not count unless it lies
  // within 30 degrees of next: nobody reads "make a sharp right" as "go back".
  std::string whichWay(int v, int next, double facing, std::mt19937_64& rng, bool* names_room = nullptr,
                       int came_from = -1) const;

  // Whether a listener at v facing `facing` who is told nothing about this step takes next:
  // next is the straightest way on, by a margin of 15 degrees over every other neighbour.
  // Steps for which this is false always get turn words, even slight turns and straight steps
  // that another neighbour lies straighter than; unsaid, they are guesses for any listener.
  bool goesOn(int v, int next, double facing) const;

 private:
  struct Clauses;
  void walk(const std::vector<int>& path, double start_heading, int style, std::mt19937_64& rng, Clauses& out) const;
  // The visible object nearest `node` (within `radius`), not yet named; 0 if none.
  int landmarkAt(int node, float radius, const std::vector<NamedLandmark>& named) const;

  const TaskHouse& h_;
};

// The words an instruction may use for an object category / a room label: the category
// itself first, then synonyms ("sofa": "couch"; "hallway": "corridor", "hall").
const std::vector<std::string>& categoryNames(const std::string& category);
const std::vector<std::string>& roomNames(const std::string& label);

// Joins clauses into sentences: capitalised, "and"/"then" connectors, final period.
std::string joinClauses(const std::vector<std::string>& clauses, std::mt19937_64& rng);

}  // namespace emnav::sim
