#include "sim/episodes/instruction_generator.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <map>

namespace emnav::sim {

namespace {

constexpr double kDeg = M_PI / 180.0;

const std::string& pick(std::mt19937_64& rng, const std::vector<std::string>& options) {
  return options[std::uniform_int_distribution<std::size_t>(0, options.size() - 1)(rng)];
}

bool chance(std::mt19937_64& rng, double p) { return std::uniform_real_distribution<double>(0, 1)(rng) < p; }

std::string fill(std::string s, const std::string& key, const std::string& value) {
  for (std::size_t p; (p = s.find(key)) != std::string::npos;) s.replace(p, key.size(), value);
  return s;
}

bool isLeft(Turn t) { return t == Turn::kLeft || t == Turn::kSlightLeft; }

std::string turnClause(Turn t, std::mt19937_64& rng) {
  switch (t) {
    case Turn::kAround:
      return pick(rng, {"turn around", "turn back", "turn all the way around", "turn to face the other way",
                        "make a u-turn", "spin around", "face the opposite direction"});
    case Turn::kLeft:
    case Turn::kRight: {
      const std::string d = isLeft(t) ? "left" : "right";
      return fill(pick(rng, {"turn {d}", "turn to your {d}", "make a {d}", "take a {d}", "go {d}", "hang a {d}",
                             "make a {d} turn", "swing {d}", "head {d}", "go to your {d}"}),
                  "{d}", d);
    }
    case Turn::kSlightLeft:
    case Turn::kSlightRight: {
      const std::string d = isLeft(t) ? "left" : "right";
      return fill(pick(rng, {"bear {d}", "veer {d}", "turn slightly {d}", "go slightly {d}", "curve to the {d}",
                             "angle {d}", "turn a little to the {d}"}),
                  "{d}", d);
    }
    case Turn::kStraight: break;
  }
  return pick(rng, {"walk forward", "go straight", "head straight ahead", "move forward", "walk straight ahead",
                    "continue forward", "proceed forward", "go ahead", "walk straight", "head forward"});
}

}  // namespace

const std::vector<std::string>& categoryNames(const std::string& c) {
  static const std::map<std::string, std::vector<std::string>> syn = {
      {"sofa", {"sofa", "couch"}},
      {"tv", {"tv", "television"}},
      {"fridge", {"fridge", "refrigerator"}},
      {"painting", {"painting", "picture", "artwork"}},
      {"plant", {"plant", "potted plant", "houseplant"}},
      {"rug", {"rug", "carpet", "mat"}},
      {"bookshelf", {"bookshelf", "bookcase", "shelves of books"}},
      {"stove", {"stove", "oven", "cooker"}},
      {"nightstand", {"nightstand", "bedside table"}},
      {"counter", {"counter", "countertop"}},
      {"dresser", {"dresser", "chest of drawers"}},
      {"tv stand", {"tv stand", "tv cabinet"}},
      {"bathtub", {"bathtub", "tub", "bath"}},
      {"washing machine", {"washing machine", "washer"}},
      {"cabinet", {"cabinet", "cupboard"}},
      {"lamp", {"lamp", "floor lamp"}},
      {"armchair", {"armchair", "easy chair"}},
      {"dining table", {"dining table", "table"}},
      {"coffee table", {"coffee table", "low table"}},
      {"side table", {"side table", "end table"}},
      {"desk", {"desk", "work desk"}},
      {"mirror", {"mirror", "looking glass"}},
      {"laundry basket", {"laundry basket", "hamper"}},
      {"wardrobe", {"wardrobe", "armoire"}},
  };
  auto it = syn.find(c);
  if (it != syn.end()) return it->second;
  static const std::vector<std::string> none;
  return none;  // callers fall back to the category itself
}

const std::vector<std::string>& roomNames(const std::string& label) {
  static const std::map<std::string, std::vector<std::string>> syn = {
      {"hallway", {"hallway", "corridor", "hall", "passage"}},
      {"living room", {"living room", "lounge", "sitting room"}},
      {"office", {"office", "study"}},
      {"toilet", {"toilet", "restroom", "washroom"}},
      {"bathroom", {"bathroom", "washroom"}},
      {"entryway", {"entryway", "entrance hall", "foyer"}},
      {"dining room", {"dining room", "dining area"}},
      {"laundry room", {"laundry room", "utility room"}},
      {"closet", {"closet", "storage room"}},
      {"bedroom", {"bedroom", "bed room"}},
  };
  auto it = syn.find(label);
  static const std::vector<std::string> none;
  return it == syn.end() ? none : it->second;
}

namespace {

std::string synonym(const std::vector<std::string>& names, const std::string& fallback, std::mt19937_64& rng) {
  if (names.empty() || chance(rng, 0.55)) return fallback;
  return pick(rng, names);
}

std::string room(const std::string& label, std::mt19937_64& rng) {
  return "the " + synonym(roomNames(label), label, rng);
}

}  // namespace

Turn classifyTurn(double d) {
  const double a = std::abs(d);
  if (a < 35 * kDeg) return Turn::kStraight;
  if (a > 145 * kDeg) return Turn::kAround;
  if (a < 65 * kDeg) return d > 0 ? Turn::kSlightRight : Turn::kSlightLeft;
  return d > 0 ? Turn::kRight : Turn::kLeft;
}

std::string InstructionGrammar::sideOf(double heading, double facing) {
  const double d = wrapAngle(float(heading - facing));
  if (std::abs(d) < 40 * kDeg) return "ahead";
  if (std::abs(d) > 140 * kDeg) return "behind you";
  return d > 0 ? "right" : "left";
}

std::string joinClauses(const std::vector<std::string>& clauses, std::mt19937_64& rng) {
  std::string out;
  std::size_t in_sentence = 0;
  for (std::size_t i = 0; i < clauses.size(); ++i) {
    std::string c = clauses[i];
    if (c.empty()) continue;
    const bool last = i + 1 == clauses.size();
    auto opener = [&](bool first) {
      if (first && chance(rng, 0.15)) return pick(rng, {"first, ", "to start, ", "starting out, ", "from here, "});
      if (!first && last && chance(rng, 0.3))
        return pick(rng, {"finally, ", "at last, ", "once there, ", "at the end, "});
      if (!first && chance(rng, 0.2))
        return pick(rng, {"next, ", "after that, ", "now ", "from there, ", "afterwards, "});
      return std::string();
    };
    if (in_sentence == 0) {
      if (!out.empty()) out += " ";
      c = opener(true) + c;
      c[0] = char(std::toupper(static_cast<unsigned char>(c[0])));
      out += c;
      in_sentence = 1;
    } else if (in_sentence >= 2 || chance(rng, 0.3)) {
      out += ". ";
      c = opener(false) + c;
      c[0] = char(std::toupper(static_cast<unsigned char>(c[0])));
      out += c;
      in_sentence = 1;
    } else {
      out += pick(rng, {" and ", ", then ", " and then ", ", ", " then ", ", and ", "; "}) + c;
      ++in_sentence;
    }
    if (last) out += ".";
  }
  return out;
}

struct InstructionGrammar::Clauses {
  std::vector<std::string> text;
  std::vector<NamedLandmark> named;
};

int InstructionGrammar::landmarkAt(int node, float radius, const std::vector<NamedLandmark>& named) const {
  int best = 0;
  float best_d = radius;
  for (const auto& v : h_.visible[std::size_t(node)]) {
    bool used = false;
    for (const auto& n : named) used = used || n.object == v.object || h_.category(n.object) == h_.category(v.object);
    if (used || v.distance > best_d) continue;
    best_d = v.distance;
    best = v.object;
  }
  return best;
}

namespace {

const char* const kNumbers[] = {"one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"};

std::string sharpTurn(bool left, std::mt19937_64& rng) {
  const std::string d = left ? "left" : "right";
  return fill(pick(rng, {"make a sharp {d}", "turn sharply {d}", "take a hard {d}", "double back to the {d}"}), "{d}",
              d);
}

}  // namespace

std::string InstructionGrammar::whichWay(int v, int next, double facing, std::mt19937_64& rng, bool* names_room,
                                         int came_from) const {
  const NavGraph& g = *h_.graph;
  if (names_room) *names_room = false;
  const double d_next = wrapAngle(float(g.heading(v, next) - facing));
  const Turn t = classifyTurn(d_next);
  // Angles as seen after the turn: behind you, left and right swap.
  auto afterTurn = [&](double d) { return t == Turn::kAround ? double(wrapAngle(float(d - M_PI))) : d; };
  const double a_next = afterTurn(d_next);
  std::vector<int> others;
  for (const auto& nb : g.neighbors(v)) {
    if (nb.node == next) continue;
    const double d = wrapAngle(float(g.heading(v, nb.node) - facing));
    const bool close = std::abs(wrapAngle(float(d - d_next))) < 30 * kDeg;
    if ((classifyTurn(d) == t && nb.node != came_from) || close) others.push_back(nb.node);
  }
  if (others.empty()) return "";
  const int next_room = h_.node_room[std::size_t(next)];
  bool room_unique = next_room >= 0 && next_room != h_.node_room[std::size_t(v)] && !h_.roomLabel(next).empty();
  for (int o : others) room_unique = room_unique && h_.node_room[std::size_t(o)] != next_room;
  if (room_unique && chance(rng, 0.5)) {
    if (names_room) *names_room = true;
    return pick(rng, {" into ", " towards ", " and go into "}) + room(h_.roomLabel(next), rng);
  }
  int left_of_next = 0, right_of_next = 0;  // other candidates on either side of next
  for (int o : others)
    (afterTurn(wrapAngle(float(g.heading(v, o) - facing))) < a_next ? left_of_next : right_of_next)++;
  const std::string which = left_of_next == 0 ? "left" : right_of_next == 0 ? "right" : "middle";
  if (which == "middle") return pick(rng, {" and take the middle one", " and take the middle way"});
  return fill(pick(rng, {" and take the {w} one", ", keeping {w}", " and take the {w}most way", " and stay {w}"}),
              "{w}", which);
}

bool InstructionGrammar::goesOn(int v, int next, double facing) const {
  const NavGraph& g = *h_.graph;
  const double off_next = std::abs(wrapAngle(float(g.heading(v, next) - facing)));
  for (const auto& nb : g.neighbors(v))
    if (nb.node != next && std::abs(wrapAngle(float(g.heading(v, nb.node) - facing))) < off_next + 15 * kDeg)
      return false;
  return true;
}

void InstructionGrammar::walk(const std::vector<int>& path, double start_heading, int style, std::mt19937_64& rng,
                              Clauses& out) const {
  const NavGraph& g = *h_.graph;
  const std::size_t n = path.size() - 1;  // edges
  std::vector<double> head(n);
  for (std::size_t k = 0; k < n; ++k) head[k] = g.heading(path[k], path[k + 1]);
  const double p_landmark = style == 0 ? 0.35 : style == 1 ? 0.12 : 0.6;
  auto name = [&](int object, int node, bool color) {
    const std::string cat = h_.category(object), col = h_.color(object);
    NamedLandmark l{object, node,
                    "the " + (color && !col.empty() ? col + " " : "") + synonym(categoryNames(cat), cat, rng)};
    out.named.push_back(l);
    return l.phrase;
  };
  // "the room with the fridge" (an object of node's room seen from there, not named yet), or "".
  auto roomWithObject = [&](int node) {
    const int region = h_.node_room[std::size_t(node)];
    for (const auto& v : h_.visible[std::size_t(node)]) {
      if (h_.scene->objects[std::size_t(v.object - 1)].region != region || v.distance > 4.0f) continue;
      bool used = false;
      for (const auto& l : out.named) used = used || h_.category(l.object) == h_.category(v.object);
      if (used) continue;
      return pick(rng, {"the room with ", "the room that has "}) + name(v.object, node, chance(rng, 0.6));
    }
    return std::string();
  };
  // "the kitchen", or "the room with the fridge".
  auto roomPhrase = [&](int node) {
    const std::string label = h_.roomLabel(node);
    if (chance(rng, style == 2 ? 0.45 : 0.2))
      if (std::string with = roomWithObject(node); !with.empty()) return with;
    return room(label, rng);
  };
  bool left_start = false;
  double straight_run = 0.0;               // metres walked straight since the last clause
  int said_floor = g.node(path[0]).floor;  // the storey the text has the follower on
  for (std::size_t k = 0; k < n; ++k) {
    const int v = path[k], next = path[k + 1];
    // A step onto another storey: the stairs, said once per flight.
    if (const int to = g.node(next).floor; to != g.node(v).floor && to != said_floor) {
      const bool up = to > said_floor;
      out.text.push_back(
          up ? pick(rng, {"go up the stairs", "climb the stairs", "take the stairs up", "walk up the stairs",
                          "head upstairs"})
             : pick(rng, {"go down the stairs", "walk down the stairs", "take the stairs down", "head downstairs"}));
      said_floor = to, straight_run = 0.0;
      continue;
    }
    const double facing = k == 0 ? start_heading : head[k - 1];
    const double delta = wrapAngle(float(head[k] - facing));
    Turn t = classifyTurn(delta);
    std::string c;
    bool way_names_room = false;  // then the clause already says which room this step enters
    if (k == 0) {
      // The first step always says which way when another one reads the same.
      const std::string way = whichWay(v, next, facing, rng, &way_names_room);
      if (t != Turn::kStraight || !way.empty() || chance(rng, 0.6) || !goesOn(v, next, facing))
        c = turnClause(t, rng) + way;
    } else if (t == Turn::kAround) {
      c = sharpTurn(delta < 0, rng) + whichWay(v, next, facing, rng, &way_names_room, path[k - 1]);
    } else if (t == Turn::kLeft || t == Turn::kRight || (style == 0 && t != Turn::kStraight && chance(rng, 0.3)) ||
               !goesOn(v, next, facing)) {
      c = turnClause(t, rng) + whichWay(v, next, facing, rng, &way_names_room, path[k - 1]);
      if (chance(rng, p_landmark * 0.5))
        if (int o = landmarkAt(v, 2.0f, out.named))
          c += pick(rng, {" at ", " by ", " next to ", " when you reach ", " just past "}) +
               name(o, v, chance(rng, 0.7));
    }
    // Rooms: leaving the start room, passing through, entering the last.
    const bool change = h_.node_room[std::size_t(v)] != h_.node_room[std::size_t(next)];
    std::string r;
    if (change && way_names_room) {
      left_start = true;
    } else if (change) {
      std::size_t run_end = k + 1;  // last path index in next's room
      while (run_end < n && h_.node_room[std::size_t(path[run_end + 1])] == h_.node_room[std::size_t(next)]) ++run_end;
      const bool final_room = run_end == n;
      const std::string ra = h_.roomLabel(v), rb = h_.roomLabel(next);
      if (!left_start && !ra.empty() && h_.node_room[std::size_t(v)] == h_.node_room[std::size_t(path[0])] &&
          (style != 2 || chance(rng, 0.5))) {
        r = fill(pick(rng, {"exit {r}", "leave {r}", "walk out of {r}", "go out of {r}", "step out of {r}",
                            "get out of {r}"}),
                 "{r}", room(ra, rng));
        left_start = true;
        if (!rb.empty() && chance(rng, 0.35))
          r += fill(pick(rng, {" into {r}", " and enter {r}", " through the doorway into {r}"}), "{r}",
                    roomPhrase(next));
      } else if (rb.empty() && h_.node_room[std::size_t(next)] >= 0 && (style != 2 || final_room || chance(rng, 0.5))) {
        // A room with no type to say (segmented from the floor): its doorway and what is in it.
        r = pick(rng, {"go through the doorway", "walk through the door", "pass through the doorway",
                       "go through the door", "step through the doorway"});
        if (const std::string with = roomWithObject(next); !with.empty())
          r += pick(rng, {" into ", " and enter "}) + with;
        else if (final_room)
          r += pick(rng, {" into the next room", " into the room ahead"});
      } else if (!rb.empty() && (style != 2 || final_room || chance(rng, 0.4))) {
        if (final_room)
          r = fill(pick(rng, {"enter {r}", "walk into {r}", "go into {r}", "step into {r}", "head into {r}",
                              "go through the doorway into {r}", "walk through the door into {r}"}),
                   "{r}", roomPhrase(next));
        else if (rb == "hallway" || rb == "entryway")
          r = fill(pick(rng, {"walk down {r}", "go down {r}", "go through {r}", "follow {r}", "walk along {r}"}), "{r}",
                   room(rb, rng));
        else
          r = fill(
              pick(rng, {"go through {r}", "walk through {r}", "cross {r}", "walk across {r}", "pass through {r}"}),
              "{r}", roomPhrase(next));
      }
    }
    if (!c.empty() && !r.empty())
      c += pick(rng, {" and ", " to ", " then "}) + r;
    else if (c.empty())
      c = r;
    if (!c.empty()) {
      out.text.push_back(c);
      straight_run = 0.0;
      continue;
    }
    // Straight stretches: a landmark passed on the way, a distance, or nothing.
    straight_run += g.distance(v, next);
    if (k + 1 < n && chance(rng, p_landmark)) {
      if (int o = landmarkAt(next, 2.5f, out.named)) {
        double obj_heading = head[k];
        for (const auto& vo : h_.visible[std::size_t(next)])
          if (vo.object == o) obj_heading = vo.heading;
        const std::string side = sideOf(obj_heading, head[k]);
        const std::string ph = name(o, next, chance(rng, 0.8));
        if ((side == "left" || side == "right") && chance(rng, 0.4))
          out.text.push_back(fill(fill(pick(rng, {"walk past {o} on your {s}", "keep {o} on your {s}",
                                                  "pass {o} on your {s}", "go by {o} on the {s}"}),
                                       "{o}", ph),
                                  "{s}", side));
        else
          out.text.push_back(
              fill(pick(rng, {"walk past {o}", "go past {o}", "pass {o}", "walk towards {o}", "head towards {o}",
                              "go by {o}", "walk along {o}", "continue past {o}", "move towards {o}"}),
                   "{o}", ph));
        straight_run = 0.0;
        continue;
      }
    }
    if (style != 1 && chance(rng, 0.2) && straight_run >= 1.5) {
      const int m = std::clamp(int(std::lround(straight_run)), 1, 10);
      out.text.push_back(fill(fill(pick(rng, {"walk forward about {n} {u}", "go straight for {n} {u}",
                                              "continue ahead roughly {n} {u}", "walk {n} {u} forward"}),
                                   "{n}", kNumbers[m - 1]),
                              "{u}", m == 1 ? "meter" : "meters"));
      straight_run = 0.0;
    }
  }
}

GeneratedText InstructionGrammar::instruction(const std::vector<int>& path, double start_heading, int style,
                                              std::mt19937_64& rng) const {
  Clauses c;
  walk(path, start_heading, style, rng, c);
  const int last = path.back();
  const std::string r = h_.roomLabel(last);
  std::string stop;
  if (int o = landmarkAt(last, 2.0f, c.named)) {
    const std::string cat = h_.category(o), col = h_.color(o);
    const bool with_color = (style != 1 || chance(rng, 0.5)) && !col.empty();
    NamedLandmark l{o, last, "the " + (with_color ? col + " " : "") + synonym(categoryNames(cat), cat, rng)};
    c.named.push_back(l);
    stop = fill(pick(rng, {"stop next to {o}", "wait by {o}", "stop in front of {o}", "stop near {o}",
                           "wait next to {o}", "stop when you reach {o}", "stand next to {o}", "stop beside {o}",
                           "wait beside {o}", "stop right by {o}", "come to a stop at {o}", "your goal is {o}",
                           "finish at {o}", "halt near {o}", "wait in front of {o}", "stop once you get to {o}"}),
                "{o}", l.phrase);
    if (!r.empty() && chance(rng, style == 1 ? 0.6 : 0.25)) stop += " in " + room(r, rng);
  } else if (!r.empty()) {
    stop = fill(pick(rng, {"stop in {r}", "wait in {r}", "stop once you are in {r}", "stop inside {r}",
                           "wait inside {r}", "stop as soon as you enter {r}", "that is your goal in {r}"}),
                "{r}", room(r, rng));
  } else {
    stop = pick(rng, {"stop there", "wait there", "stop"});
  }
  c.text.push_back(stop);
  return {joinClauses(c.text, rng), c.named};
}

GeneratedText InstructionGrammar::partial(const std::vector<int>& path, double heading, int goal_room,
                                          const std::string& target_phrase, std::mt19937_64& rng) const {
  Clauses c;
  if (path.size() >= 2) walk(path, heading, int(std::uniform_int_distribution<int>(0, 2)(rng)), rng, c);
  const bool reaches = h_.node_room[std::size_t(path.back())] == goal_room;
  const std::string r = h_.regionLabel(goal_room);
  if (reaches && r.empty())  // an unlabelled room: no type to say
    c.text.push_back(fill(pick(rng, {"{t} is in that room", "you will find {t} in there", "{t} should be right there",
                                     "look for {t} in that room"}),
                          "{t}", target_phrase));
  else if (reaches)
    c.text.push_back(fill(fill(pick(rng, {"{t} is in {r}", "you will find {t} in {r}", "{r} has {t}",
                                          "{t} should be right there in {r}"}),
                               "{t}", target_phrase),
                          "{r}", room(r, rng)));
  else if (c.text.empty())
    c.text.push_back(pick(rng, {"keep going", "go straight", "continue that way"}));
  else if (chance(rng, 0.4))
    c.text.push_back(pick(rng, {"ask me again from there", "keep going that way", "check with me there"}));
  return {joinClauses(c.text, rng), c.named};
}

}  // namespace emnav::sim
