#include "sim/episodes/dialog_generator.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>

namespace emnav::sim {

namespace {

const std::string& pick(std::mt19937_64& rng, const std::vector<std::string>& options) {
  return options[std::uniform_int_distribution<std::size_t>(0, options.size() - 1)(rng)];
}
bool chance(std::mt19937_64& rng, double p) { return std::uniform_real_distribution<double>(0, 1)(rng) < p; }
int uniform(std::mt19937_64& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

std::string fill(std::string s, const std::string& key, const std::string& value) {
  for (std::size_t p; (p = s.find(key)) != std::string::npos;) s.replace(p, key.size(), value);
  return s;
}

struct Goal {
  int object = 0;
  int room = -1;
  std::vector<int> nodes;
};

// Goal candidates: landmark objects visible from a node of their own room, preferring
// categories that occur in one room only (so "the room with the X" is unambiguous).
std::vector<Goal> goalCandidates(const TaskHouse& h) {
  std::map<std::string, std::set<int>> rooms_of_category;
  for (const auto& o : h.scene->objects)
    if (o.region >= 0) rooms_of_category[h.scene->categories[std::size_t(o.category)]].insert(o.region);
  std::vector<Goal> out;
  for (const auto& o : h.scene->objects) {
    const std::string cat = h.scene->categories[std::size_t(o.category)];
    if (o.region < 0 || !isLandmarkCategory(cat) || rooms_of_category[cat].size() != 1) continue;
    Goal g{o.id, o.region, h.roomNodes(o.region)};
    bool seen = false;
    for (int v : g.nodes)
      for (const auto& vo : h.visible[std::size_t(v)]) seen = seen || vo.object == o.id;
    if (!g.nodes.empty() && seen) out.push_back(std::move(g));
  }
  return out;
}

// A game's start and goal: a goal room with a landmark (drawn from rng), a start among the
// farthest quarter of the nodes that can reach it (drawn from rng), the goal region the start
// can reach and a node of it the landmark is seen from. False when the house has none.
struct GameStart {
  Goal goal;
  int start = -1;
  int target_seen_at = -1;
};
bool chooseGame(const TaskHouse& h, const DialogConfig& cfg, std::mt19937_64& rng, GameStart& out) {
  const NavGraph& g = *h.graph;
  const std::vector<Goal> goals = goalCandidates(h);
  if (goals.empty()) return false;
  const Goal& goals_all_nodes = goals[std::size_t(uniform(rng, 0, int(goals.size()) - 1))];
  auto regionDist = [&](int v) {
    float best = kUnreachable;
    for (int e : goals_all_nodes.nodes) best = std::min(best, g.distance(v, e));
    return best;
  };
  std::vector<std::pair<float, int>> far;
  for (int v = 0; v < g.size(); ++v) {
    const float d = regionDist(v);
    if (d != kUnreachable && d >= cfg.min_start_distance) far.push_back({d, v});
  }
  if (far.empty()) return false;
  std::sort(far.rbegin(), far.rend());
  out.start = far[std::size_t(uniform(rng, 0, std::max(0, int(far.size()) / 4)))].second;
  // The goal region is the room's nodes the start can reach (islands without edges are not
  // nodes of a Matterport-format graph at all).
  out.goal = goals_all_nodes;
  out.goal.nodes.clear();
  for (int v : goals_all_nodes.nodes)
    if (g.distance(out.start, v) != kUnreachable) out.goal.nodes.push_back(v);
  for (int v : out.goal.nodes)
    for (const auto& vo : h.visible[std::size_t(v)])
      if (vo.object == out.goal.object) out.target_seen_at = v;
  return out.target_seen_at >= 0;
}

// The navigator's question at `cur` (words drawn from `words`): open at the first turn, later
// an open one or a yes/no guess about a neighbour, with the oracle's yes or no to open the answer.
struct Question {
  std::string text, yesno;
};
Question navigatorQuestion(const TaskHouse& h, int turn, int cur, double heading, const std::vector<int>& planner,
                           const std::string& target_phrase, std::mt19937_64& words) {
  const NavGraph& g = *h.graph;
  Question q;
  if (turn == 0) {
    q.text = fill(pick(words, {"Hi, where should I go?", "Hello, which way do I go to find {t}?", "Where is {t}?",
                               "Which room should I go to?", "Hi, where do I start?", "Which way to {t}?"}),
                  "{t}", target_phrase);
    return q;
  }
  const auto& nb = g.neighbors(cur);
  const int guess = nb[std::size_t(uniform(words, 0, int(nb.size()) - 1))].node;
  const bool right_guess = planner.size() > 1 && guess == planner[1];
  const std::string gr = h.roomLabel(guess);
  if (chance(words, 0.55)) {
    if (!gr.empty() && h.node_room[std::size_t(guess)] != h.node_room[std::size_t(cur)])
      q.text = fill(pick(words, {"Should I go into the {r}?", "Do I enter the {r}?", "Do I go through the {r}?",
                                 "Should I head to the {r}?", "Is the way through the {r}?"}),
                    "{r}", gr);
    else {
      const std::string side = InstructionGrammar::sideOf(g.heading(cur, guess), heading);
      if (side == "behind you")
        q.text = pick(words, {"Should I go back?", "Should I turn around?", "Do I go back the way I came?"});
      else
        q.text = fill(pick(words, {"Should I go {s}?", "Do I keep going {s}?", "Is it to my {s}?"}), "{s}",
                      side == "ahead" ? std::string("straight") : side);
    }
    q.yesno = right_guess ? pick(words, {"Yes, ", "Yes. ", "Right, ", "Correct, "})
                          : pick(words, {"No, ", "No. ", "Not that way, ", "Nope, "});
  } else {
    q.text = fill(pick(words, {"Where to now?", "Which way now?", "Where should I go next?",
                               "Am I going the right way?", "What next?", "Now where?", "Should I turn left or right?",
                               "Where do I go from here?", "I am lost, which way?", "Is {t} near here?",
                               "Which direction should I take?", "Okay, what now?", "Where do I find {t} from here?"}),
                  "{t}", target_phrase);
  }
  return q;
}

// Where the navigator goes after an answer: the first `follow` planner steps (drawn from rng),
// sometimes wandering 1-3 random steps on; at the last turn, the shortest path to the goal.
std::vector<int> navigatorMoves(const NavGraph& g, int cur, const std::vector<int>& planner, int heeded_edges,
                                bool last_turn, int goal_node, const std::function<bool(int)>& in_goal, double wander,
                                std::mt19937_64& rng) {
  if (last_turn) return g.shortestPath(cur, goal_node);
  std::vector<int> moves = {cur};
  const int follow = heeded_edges > 0 ? uniform(rng, std::max(1, heeded_edges - 1), heeded_edges) : 0;
  for (int k = 1; k <= follow; ++k) moves.push_back(planner[std::size_t(k)]);
  if (!in_goal(moves.back()) && chance(rng, wander)) {
    const int steps = uniform(rng, 1, 3);
    for (int s = 0; s < steps; ++s) {
      const auto& nb = g.neighbors(moves.back());
      int next = nb[std::size_t(uniform(rng, 0, int(nb.size()) - 1))].node;
      if (moves.size() >= 2 && next == moves[moves.size() - 2] && nb.size() > 1)
        next = nb[std::size_t(uniform(rng, 0, int(nb.size()) - 1))].node;
      moves.push_back(next);
    }
  }
  return moves;
}

}  // namespace

bool generateDialog(const TaskHouse& h, const InstructionGrammar& grammar, const DialogConfig& cfg,
                    std::mt19937_64& rng, std::mt19937_64& words, long long game_idx, long long first_inst_idx,
                    GeneratedDialog& out) {
  const NavGraph& g = *h.graph;
  GameStart game;
  if (!chooseGame(h, cfg, rng, game)) return false;
  const Goal& goal = game.goal;
  auto nearestGoal = [&](int v) {
    int best = goal.nodes.front();
    for (int e : goal.nodes)
      if (g.distance(v, e) < g.distance(v, best)) best = e;
    return best;
  };
  auto inGoal = [&](int v) { return h.node_room[std::size_t(v)] == goal.room; };

  const std::string target = h.category(goal.object);
  const std::string target_phrase = "the " + target;
  const std::string goal_label = h.regionLabel(goal.room).empty() ? "room" : h.regionLabel(goal.room);
  std::vector<int> walked = {game.start};  // the navigator's whole path
  double heading = std::uniform_real_distribution<double>(0.0, 2.0 * M_PI)(rng);
  std::vector<DialogTurn> history;
  out = GeneratedDialog{};
  out.target_object = goal.object;

  for (int turn = 0; turn < cfg.max_turns && !inGoal(walked.back()); ++turn) {
    const int cur = walked.back();
    const double cur_heading = heading;
    const int nav_idx = int(walked.size()) - 1;
    const std::vector<int> sp = g.shortestPath(cur, nearestGoal(cur));
    std::vector<int> planner(sp.begin(), sp.begin() + std::min<std::ptrdiff_t>(sp.size(), cfg.planner_steps + 1));
    const Question question = navigatorQuestion(h, turn, cur, heading, planner, target_phrase, words);
    // The oracle describes all of the planner path it was shown (the NDH target and its trusted
    // supervision are that path; steps left unsaid would have to be guessed), unless terse; the
    // navigator takes only the first 1-3 of them before asking again.
    const int heeded_edges = std::min<int>(int(planner.size()) - 1, uniform(rng, 2, 3));  // what the navigator heeds
    const std::vector<int> described =
        cfg.terse_oracle ? std::vector<int>(planner.begin(), planner.begin() + heeded_edges + 1) : planner;
    GeneratedText answer = grammar.partial(described, heading, goal.room, target_phrase, words);
    std::string a = answer.text;
    const std::string& yesno = question.yesno;
    if (!yesno.empty() && !a.empty()) {
      const bool sentence = yesno.back() == ' ' && yesno[yesno.size() - 2] == '.';  // "Yes. Turn ..."
      if (!sentence) a[0] = char(std::tolower(static_cast<unsigned char>(a[0])));
      a = yesno + a;
    }
    if (turn == 0 && chance(words, 0.6)) {
      a = fill(pick(words, {"Go to the {r} with {t}. ", "Find the {r} with {t}. ", "{T} is in the {r}. "}), "{r}",
               goal_label) +
          a;
      a = fill(fill(a, "{T}", "The " + target), "{t}", target_phrase);
      answer.landmarks.push_back({goal.object, game.target_seen_at, target_phrase});
    }
    history.push_back({nav_idx, "navigator", question.text});
    history.push_back({nav_idx, "oracle", a});
    out.landmarks.push_back(answer.landmarks);

    // The navigator follows part of the answer, and sometimes wanders.
    const std::vector<int> moves = navigatorMoves(g, cur, planner, heeded_edges, turn + 1 == cfg.max_turns,
                                                  nearestGoal(cur), inGoal, cfg.wander, rng);
    for (std::size_t k = 1; k < moves.size(); ++k) heading = g.heading(moves[k - 1], moves[k]);

    NdhEntry e;
    e.inst_idx = first_inst_idx + turn;
    e.scan = h.scan;
    e.target = target;
    e.dialog_history = history;
    for (int v : walked) e.nav_history.push_back(g.node(v).id);
    for (int v : planner) e.planner_path.push_back(g.node(v).id);
    for (int v : moves) e.player_path.push_back(g.node(v).id);
    e.start_pano.pano = g.node(cur).id;
    e.start_pano.heading = cur_heading < 0 ? cur_heading + 2 * M_PI : cur_heading;
    e.start_pano.elevation = 0.0;
    for (int v : goal.nodes) e.end_panos.push_back(g.node(v).id);
    e.extra["game_idx"] = game_idx;
    out.instances.push_back(std::move(e));
    walked.insert(walked.end(), moves.begin() + 1, moves.end());
  }
  if (out.instances.empty()) return false;
  for (int v : walked) out.full_player_path.push_back(g.node(v).id);
  return true;
}

}  // namespace emnav::sim
