#include "sim/instruction_generator.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <initializer_list>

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
                        "make a u-turn"});
    case Turn::kLeft:
    case Turn::kRight: {
      const std::string d = isLeft(t) ? "left" : "right";
      return fill(pick(rng, {"turn {d}", "turn to your {d}", "make a {d}", "take a {d}", "go {d}", "hang a {d}",
                             "make a {d} turn"}),
                  "{d}", d);
    }
    case Turn::kSlightLeft:
    case Turn::kSlightRight: {
      const std::string d = isLeft(t) ? "left" : "right";
      return fill(pick(rng, {"bear {d}", "veer {d}", "turn slightly {d}", "go slightly {d}", "curve to the {d}"}),
                  "{d}", d);
    }
    case Turn::kStraight: break;
  }
  return pick(rng, {"walk forward", "go straight", "head straight ahead", "move forward", "walk straight ahead",
                    "continue forward"});
}

std::string moveClause(std::mt19937_64& rng) {
  return pick(rng, {"walk forward", "go straight", "keep going", "continue straight", "walk ahead",
                    "keep walking", "go forward a bit", "continue on"});
}

std::string room(const std::string& label) { return "the " + label; }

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
    if (in_sentence == 0) {
      if (!out.empty()) out += " ";
      c[0] = char(std::toupper(static_cast<unsigned char>(c[0])));
      out += c;
      in_sentence = 1;
    } else if (in_sentence >= 2 || chance(rng, 0.3)) {
      out += ". ";
      c[0] = char(std::toupper(static_cast<unsigned char>(c[0])));
      out += c;
      in_sentence = 1;
    } else {
      out += pick(rng, {" and ", ", then ", " and then ", ", ", " then "}) + c;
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

void InstructionGrammar::walk(const std::vector<int>& path, double start_heading, int style,
                              std::mt19937_64& rng, Clauses& out) const {
  const NavGraph& g = *h_.graph;
  const std::size_t n = path.size() - 1;  // edges
  std::vector<double> head(n);
  for (std::size_t k = 0; k < n; ++k) head[k] = g.heading(path[k], path[k + 1]);
  const double p_landmark = style == 0 ? 0.55 : style == 1 ? 0.15 : 0.85;
  const bool rooms_first = style != 2;
  auto name = [&](int object, int node, bool color) {
    NamedLandmark l{object, node, h_.objectPhrase(object, color)};
    out.named.push_back(l);
    return l.phrase;
  };
  bool left_start = false;
  for (std::size_t k = 0; k < n; ++k) {
    const int v = path[k], next = path[k + 1];
    const Turn t = classifyTurn(wrapAngle(float(head[k] - (k == 0 ? start_heading : head[k - 1]))));
    const bool turning = t != Turn::kStraight;
    // A turn, optionally at a landmark near this node.
    if (turning && (k == 0 || style != 1 || t == Turn::kAround || t == Turn::kLeft || t == Turn::kRight)) {
      std::string c = turnClause(t, rng);
      if (k > 0 && chance(rng, p_landmark * 0.6)) {
        if (int o = landmarkAt(v, 2.0f, out.named))
          c += pick(rng, {" at ", " by ", " next to ", " when you reach "}) + name(o, v, chance(rng, 0.7));
      }
      out.text.push_back(c);
    }
    // Rooms: leaving the start room, passing through, entering the last.
    const std::string ra = h_.roomLabel(v), rb = h_.roomLabel(next);
    const bool change = h_.node_room[std::size_t(v)] != h_.node_room[std::size_t(next)];
    if (change && (rooms_first || chance(rng, 0.5))) {
      std::size_t run_end = k + 1;  // last path index in next's room
      while (run_end < n && h_.node_room[std::size_t(path[run_end + 1])] == h_.node_room[std::size_t(next)]) ++run_end;
      const bool final_room = run_end == n;
      std::string c;
      if (!left_start && !ra.empty() && h_.node_room[std::size_t(v)] == h_.node_room[std::size_t(path[0])]) {
        c = fill(pick(rng, {"exit {r}", "leave {r}", "walk out of {r}", "go out of {r}", "step out of {r}"}), "{r}",
                 room(ra));
        left_start = true;
        if (!rb.empty() && chance(rng, 0.5))
          c += fill(pick(rng, {" into {r}", " and enter {r}", " and go into {r}"}), "{r}", room(rb));
      } else if (!rb.empty()) {
        if (final_room)
          c = fill(pick(rng, {"enter {r}", "walk into {r}", "go into {r}", "step into {r}", "head into {r}"}), "{r}",
                   room(rb));
        else if (rb == "hallway" || rb == "entryway")
          c = fill(pick(rng, {"walk down {r}", "go down {r}", "go through {r}", "follow {r}"}), "{r}", room(rb));
        else
          c = fill(pick(rng, {"go through {r}", "walk through {r}", "cross {r}", "walk across {r}", "pass through {r}"}),
                   "{r}", room(rb));
      }
      if (!c.empty()) out.text.push_back(c);
      continue;
    }
    // Straight stretches: a landmark passed on the way, or a plain move.
    if (k + 1 < n && chance(rng, p_landmark)) {
      if (int o = landmarkAt(next, 2.5f, out.named)) {
        double obj_heading = head[k];
        for (const auto& vo : h_.visible[std::size_t(next)])
          if (vo.object == o) obj_heading = vo.heading;
        const std::string side = sideOf(obj_heading, head[k]);
        const std::string ph = name(o, next, chance(rng, 0.8));
        if ((side == "left" || side == "right") && chance(rng, 0.4))
          out.text.push_back(fill(fill(pick(rng, {"walk past {o} on your {s}", "keep {o} on your {s}",
                                                  "pass {o} on your {s}"}),
                                       "{o}", ph),
                                  "{s}", side));
        else
          out.text.push_back(fill(pick(rng, {"walk past {o}", "go past {o}", "pass {o}", "walk towards {o}",
                                             "head towards {o}", "go by {o}"}),
                                  "{o}", ph));
        continue;
      }
    }
    if (k == 0 && !turning) out.text.push_back(turnClause(Turn::kStraight, rng));
    else if (!turning && style == 0 && chance(rng, 0.35)) out.text.push_back(moveClause(rng));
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
    NamedLandmark l{o, last, h_.objectPhrase(o, style != 1 || chance(rng, 0.5))};
    c.named.push_back(l);
    stop = fill(pick(rng, {"stop next to {o}", "wait by {o}", "stop in front of {o}", "stop near {o}",
                           "wait next to {o}", "stop when you reach {o}", "stand next to {o}"}),
                "{o}", l.phrase);
    if (!r.empty() && chance(rng, style == 1 ? 0.6 : 0.25)) stop += " in " + room(r);
  } else if (!r.empty()) {
    stop = fill(pick(rng, {"stop in {r}", "wait in {r}", "stop once you are in {r}", "stop inside {r}"}), "{r}", room(r));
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
  const std::string r = goal_room >= 0 ? h_.scene->regions[std::size_t(goal_room)].label : "";
  if (reaches && !r.empty())
    c.text.push_back(fill(fill(pick(rng, {"{t} is in {r}", "you will find {t} in {r}", "{r} has {t}",
                                          "{t} should be right there in {r}"}),
                               "{t}", target_phrase),
                          "{r}", room(r)));
  else if (c.text.empty())
    c.text.push_back(pick(rng, {"keep going", "go straight", "continue that way"}));
  else if (chance(rng, 0.4))
    c.text.push_back(pick(rng, {"then ask me again", "and keep going", "then check with me"}));
  return {joinClauses(c.text, rng), c.named};
}

}  // namespace emnav::sim
