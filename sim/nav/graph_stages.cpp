#include "sim/nav/graph_stages.h"

#include "assets/core/error.h"
#include "assets/room_types.h"
#include "sim/nav/connectivity.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/ValidStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <optional>
#include <queue>
#include <set>
#include <tuple>

namespace emnav::sim {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// ---------------------------------------------------------------------------------------------
// 1. Standing spots

namespace {

// Indoors by the "building" rule: in a room region that is not outdoor, or enclosed: 12 of
// 16 level rays 1 m above the floor hit something within 50 m.
bool enclosed(const assets::Scene& scene, const PhysicsWorld& world, const Vec3& p) {
  const int region = scene.regionAt(p + Vec3(0, 0, 0.5f));
  if (region >= 0) {
    const assets::RoomType* t = assets::roomTypeOfLabel(scene.regions[std::size_t(region)].label);
    return !(t && t->outdoor);
  }
  int hits = 0;
  const Vec3 eye = p + Vec3(0, 0, 1.0f);
  for (int k = 0; k < 16; ++k) {
    const float a = float(k) * float(M_PI) / 8.0f;
    hits += world.ray(eye, eye + 50.0f * Vec3(std::cos(a), std::sin(a), 0)).has_value();
  }
  return hits >= 12;
}

// The error of a build that finds no indoor spot: the figures, and what to try.
Error noSpotsError(const assets::Scene& scene, const AgentBody& body, const StandingSpots& s) {
  std::string why = std::to_string(s.columns) + " columns: ";
  if (s.upward == 0) {
    why += "no upward surface at all (is the mesh's up axis right? try --up y or --up z)";
  } else {
    why += std::to_string(s.upward) + " upward surfaces, " + std::to_string(s.low_headroom) + " with less than " +
           std::to_string(body.height).substr(0, 4) + " m headroom, " + std::to_string(s.no_fit) +
           " where the agent does not fit";
    if (s.no_fit > s.upward / 2) why += " (a narrower agent: --radius)";
    if (!s.candidates.empty())
      why += ", " + std::to_string(s.candidates.size()) + " standing spots of which none is indoors by the '" +
             s.indoor + "' rule (" + std::to_string(s.with_ceiling) + " under a ceiling; try --indoor " +
             (s.indoor == "ceiling" ? "building" : "any") + ")";
  }
  return Error(scene.source, "no walkable floor found for the agent (radius " + std::to_string(body.radius) +
                                 " m, height " + std::to_string(body.height) + " m): " + why);
}

// A spot where the capsule touches something on one side only is moved off it (1 cm steps,
// at most a cell) and kept where something on the other side is then within 12 cm: the centre
// of a narrow passage (a doorway, between a wardrobe and a table), which a jittered grid hits
// only by chance (a passage of slack s holds a cell's spot with odds s / cell). The push is
// along the contacts' summed normal, then along each face touched alone (at a wall's end the
// capsule touches its end and its face; the end's normal points into the gap). With it, a short
// line of spots along the passage (through the doorway) that straight moves can link to the
// spots on either side. Empty where the capsule fits nowhere near (the gap is narrower than
// the body, or the spot is inside furniture).
class PassageFinder {
 public:
  PassageFinder(const PhysicsWorld& world, float cell, float min_nz) : world_(world), reach_(cell), min_nz_(min_nz) {}

  std::vector<Vec3> operator()(const Vec3& p) const {
    float depth = 0.0f;
    std::vector<PhysicsWorld::Contact> faces;
    const Vec3 n = world_.contactNormal(p, 0.0f, &depth, &faces);
    if (depth > reach_ || n.isZero()) return {};  // inside a wall or a piece of furniture
    std::vector<Vec3> pushes{n};
    for (const auto& f : faces)
      if (f.normal.dot(n) < 0.985f) pushes.push_back(f.normal);
    for (const Vec3& push : pushes) {
      const Vec3 d = Vec3(push.x(), push.y(), 0.0f).normalized();
      if (const auto c = centre(p, d, depth)) return along(*c, Vec3(-d.y(), d.x(), 0.0f));
    }
    return {};
  }

 private:
  // The floor under q: walkable, not furniture, and within 2 cm of `level`.
  std::optional<Vec3> floorAt(const Vec3& q, float level) const {
    auto h = world_.ray(q + Vec3(0, 0, 0.05f), q - Vec3(0, 0, 0.1f));
    if (!h || h->not_floor || h->normal.z() < min_nz_ || std::abs(h->point.z() - level) > 0.02f) return std::nullopt;
    return h->point;
  }
  // From just past the deepest contact (contacts at an angle need a little more) to where the
  // capsule fits, then on to where it touches the other side: the passage's middle.
  std::optional<Vec3> centre(const Vec3& p, const Vec3& push, float depth) const {
    float first = -1.0f;
    for (float t = depth + 0.005f; t <= reach_ + 1e-4f && first < 0; t += 0.01f)
      if (world_.fits(p + push * t)) first = t;
    if (first < 0 || world_.fits(p + push * (first + 0.12f))) return std::nullopt;  // open beyond: no passage
    float last = first;
    while (last < first + 0.11f && world_.fits(p + push * (last + 0.01f))) last += 0.01f;
    const auto c = floorAt(p + push * (0.5f * (first + last)), p.z());
    if (!c || !world_.fits(*c)) return std::nullopt;
    return c;
  }
  // c and up to 4 steps of 0.1 m each way along the passage, each moved back off what it
  // touches (at most 5 cm), so that the line follows a passage entered at an angle.
  std::vector<Vec3> along(const Vec3& c, const Vec3& axis) const {
    std::vector<Vec3> out{c};
    for (float sign : {-1.0f, 1.0f}) {
      Vec3 at = c, dir = axis * sign;
      for (int k = 0; k < 4; ++k) {
        Vec3 q = at + dir * 0.1f;
        if (!world_.fits(q)) {
          float dq = 0.0f;
          const Vec3 nq = world_.contactNormal(q, 0.0f, &dq);
          if (dq > 0.05f || nq.isZero()) break;
          q += Vec3(nq.x(), nq.y(), 0.0f).normalized() * (dq + 0.005f);
        }
        const auto f = floorAt(q, c.z());
        if (!f || !world_.fits(*f)) break;
        out.push_back(*f);
        dir = Vec3(f->x() - at.x(), f->y() - at.y(), 0.0f).normalized();
        at = *f;
      }
    }
    return out;
  }

  const PhysicsWorld& world_;
  float reach_, min_nz_;
};

}  // namespace

const std::vector<std::string>& indoorRules() {
  static const std::vector<std::string> rules = {"auto", "ceiling", "building", "rooms", "any"};
  return rules;
}

StandingSpots findStandingSpots(const assets::Scene& scene, const PhysicsWorld& world, const assets::Aabb& box,
                                float sample_spacing, const std::string& indoor, std::mt19937& rng, bool passages) {
  if (std::find(indoorRules().begin(), indoorRules().end(), indoor) == indoorRules().end())
    throw Error("graph builder: indoor must be auto, ceiling, building, rooms or any, got '" + indoor + "'");
  const AgentBody& body = world.body();
  const float cs = sample_spacing;
  const float min_nz = std::cos(body.max_slope_deg * float(M_PI) / 180.0f);
  std::uniform_real_distribution<float> jitter(0.0f, 1.0f);
  StandingSpots out;
  // The 16 enclosure rays only where the rule can use them ("ceiling" and "any" spots need
  // none; a failed "ceiling" build counts them for its hint).
  const bool weighs_building = indoor == "auto" || indoor == "building";
  const int nx = std::max(1, int(std::ceil((box.max.x() - box.min.x()) / cs)));
  const int ny = std::max(1, int(std::ceil((box.max.y() - box.min.y()) / cs)));
  out.columns = std::size_t(nx) * std::size_t(ny);
  const float top = box.max.z() + 0.5f, bottom = box.min.z() - 0.5f;
  // A candidate where the agent has headroom; false where it has none.
  auto headroom = [&](const Vec3& p, bool& ceiling) {
    auto up = world.ray(p + Vec3(0, 0, 0.02f), p + Vec3(0, 0, 30.0f));
    ceiling = up.has_value();
    return !up || up->point.z() - p.z() >= body.height;
  };
  const PassageFinder finder(world, cs, min_nz);
  auto add = [&](const Vec3& p, bool ceiling) {
    out.candidates.push_back({p, ceiling, ceiling || (weighs_building && enclosed(scene, world, p))});
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const float x = box.min.x() + (float(i) + jitter(rng)) * cs;
      const float y = box.min.y() + (float(j) + jitter(rng)) * cs;
      float z = top;
      for (int layer = 0; layer < 64 && z > bottom; ++layer) {
        auto h = world.ray(Vec3(x, y, z), Vec3(x, y, bottom));
        if (!h) break;
        z = h->point.z() - 0.02f;
        if (h->normal.z() < min_nz) continue;
        if (h->not_floor) {  // people stand beside the bed, not on it, and under the roof
          ++out.not_floor;
          continue;
        }
        ++out.upward;
        const Vec3 p = h->point;
        bool ceiling = false;
        if (!headroom(p, ceiling)) {
          ++out.low_headroom;
          continue;
        }
        if (world.fits(p) || world.fitsOnStair(p)) {
          add(p, ceiling);
          continue;
        }
        ++out.no_fit;
        if (!passages) continue;
        for (const Vec3& q : finder(p)) {
          bool c = false;
          if (headroom(q, c)) add(q, c), ++out.passage;
        }
      }
    }
  for (const auto& c : out.candidates) out.with_ceiling += c.ceiling, out.in_building += c.building;
  out.indoor = indoor != "auto" ? indoor : (2 * out.with_ceiling >= out.in_building ? "ceiling" : "building");
  if (indoor == "auto" && out.indoor == "building")
    out.warning = "only " + std::to_string(out.with_ceiling) + " of " + std::to_string(out.in_building) +
                  " indoor spots have a ceiling above them (a mesh without ceilings?): indoors is what the building "
                  "encloses";
  // "rooms": under a ceiling or in a room of the file, outdoor ones too (a generated house's
  // terrace); not on its roof, which no room reaches up to.
  auto in_room = [&](const Vec3& p) { return scene.regionAt(p + Vec3(0, 0, 0.5f)) >= 0; };
  for (const auto& c : out.candidates)
    if (out.indoor == "any" || (out.indoor == "rooms"     ? c.ceiling || in_room(c.p)
                                : out.indoor == "ceiling" ? c.ceiling
                                                          : c.building))
      out.spots.push_back(c.p);
  if (out.spots.empty()) throw noSpotsError(scene, body, out);
  return out;
}

std::size_t countBuildingSpots(const assets::Scene& scene, const PhysicsWorld& world,
                               const std::vector<SpotCandidate>& candidates) {
  std::size_t n = 0;
  for (const auto& c : candidates) n += c.ceiling || enclosed(scene, world, c.p);
  return n;
}

// ---------------------------------------------------------------------------------------------
// 2. Levels

std::vector<float> findLevels(const std::vector<Vec3>& spots, float cell_area, float min_level_area) {
  std::vector<float> all;
  for (const auto& p : spots) all.push_back(p.z());
  std::sort(all.begin(), all.end());
  // Only heights that half a square metre of floor shares within 1 cm: a ramp's or a stair's
  // spots spread over their rise and would otherwise join the floors at both ends into one.
  const std::size_t dense = std::size_t(std::ceil(0.5f / cell_area));
  std::vector<float> zs;
  for (std::size_t k = 0, lo = 0, hi = 0; k < all.size(); ++k) {
    while (all[lo] < all[k] - 0.01f) ++lo;
    while (hi < all.size() && all[hi] <= all[k] + 0.01f) ++hi;
    if (hi - lo >= dense) zs.push_back(all[k]);
  }
  std::vector<std::pair<float, std::size_t>> clusters;  // median z, spots
  std::size_t s = 0, largest = 0;
  for (std::size_t k = 1; k <= zs.size(); ++k)
    if (k == zs.size() || zs[k] - zs[k - 1] > 0.05f) {
      clusters.push_back({zs[s + (k - s) / 2], k - s});
      largest = std::max(largest, k - s);
      s = k;
    }
  std::vector<float> levels;
  for (const auto& [z, count] : clusters)
    if (float(count) * cell_area >= min_level_area && 4 * count >= largest) levels.push_back(z);
  return levels;
}

int levelOf(const std::vector<float>& levels, float z, float max_step) {
  int best = 0;
  for (int l = 0; l < int(levels.size()); ++l)
    if (levels[std::size_t(l)] <= z + max_step) best = l;
  return best;
}

bool onLevel(const std::vector<float>& levels, float z, float max_step) {
  for (float l : levels)
    if (std::abs(z - l) <= max_step) return true;
  return false;
}

// ---------------------------------------------------------------------------------------------
// 3. Roadmap

namespace {

// Hands out precomputed spots in a fixed order, so PRM's roadmap depends only on the seed.
class SpotSampler : public ob::ValidStateSampler {
 public:
  SpotSampler(const ob::SpaceInformation* si, const std::vector<Vec3>* spots, const std::vector<int>* order,
              std::size_t* next)
      : ob::ValidStateSampler(si), spots_(spots), order_(order), next_(next) {
    name_ = "emnav_spots";
  }
  bool sample(ob::State* s) override {
    if (*next_ >= order_->size()) return false;
    const Vec3& p = (*spots_)[std::size_t((*order_)[(*next_)++])];
    auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    v->values[0] = p.x(), v->values[1] = p.y(), v->values[2] = p.z();
    return true;
  }
  bool sampleNear(ob::State*, const ob::State*, double) override { return false; }

 private:
  const std::vector<Vec3>* spots_;
  const std::vector<int>* order_;
  std::size_t* next_;
};

Vec3 toVec(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return Vec3(float(v->values[0]), float(v->values[1]), float(v->values[2]));
}

class StraightMotion : public ob::MotionValidator {
 public:
  StraightMotion(const ob::SpaceInformationPtr& si, const PhysicsWorld* world, float max_len)
      : ob::MotionValidator(si), world_(world), max_len_(max_len) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    const Vec3 pa = toVec(a), pb = toVec(b);
    // Long links (across storeys, through walls) are left to the node graph; PRM only needs
    // local connections.
    if ((pa - pb).norm() > max_len_) return false;
    return world_->canMoveStraight(pa, pb);
  }
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last) const override {
    const bool ok = checkMotion(a, b);
    if (!ok) {
      si_->copyState(last.first, a);
      last.second = 0.0;
    }
    return ok;
  }

 private:
  const PhysicsWorld* world_;
  float max_len_;
};

}  // namespace

Roadmap buildRoadmap(const std::vector<Vec3>& spots, const PhysicsWorld& world, const assets::Aabb& box,
                     float sample_spacing, unsigned neighbors, std::mt19937& rng) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  bounds.setLow(0, box.min.x() - 1), bounds.setHigh(0, box.max.x() + 1);
  bounds.setLow(1, box.min.y() - 1), bounds.setHigh(1, box.max.y() + 1);
  bounds.setLow(2, box.min.z() - 1), bounds.setHigh(2, box.max.z() + 1);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&](const ob::State* s) {
    const Vec3 p = toVec(s);
    auto f = world.floorBelow(p + Vec3(0, 0, 0.05f), 0.1f);
    return f && (world.fits(p) || world.fitsOnStair(p));
  });
  const float link = std::max(3.0f * sample_spacing, 2.5f * world.body().sample_step);
  si->setMotionValidator(std::make_shared<StraightMotion>(si, &world, link));
  std::vector<int> order(spots.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  std::size_t next = 0;
  si->setValidStateSamplerAllocator([&](const ob::SpaceInformation* s) -> ob::ValidStateSamplerPtr {
    return std::make_shared<SpotSampler>(s, &spots, &order, &next);
  });
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  og::PRM prm(si);
  prm.setProblemDefinition(pdef);
  prm.setMaxNearestNeighbors(neighbors);
  prm.setup();
  prm.growRoadmap(ob::PlannerTerminationCondition([&] { return next >= order.size(); }));
  ob::PlannerData pd(si);
  prm.getPlannerData(pd);
  Roadmap rm;
  const unsigned nv = pd.numVertices();
  rm.p.resize(nv);
  rm.adj.resize(nv);
  for (unsigned v = 0; v < nv; ++v) rm.p[v] = toVec(pd.getVertex(v).getState());
  std::set<std::pair<int, int>> seen;
  for (unsigned v = 0; v < nv; ++v) {
    std::vector<unsigned> out;
    pd.getEdges(v, out);
    for (unsigned w : out) {
      const int a = int(std::min(v, w)), b = int(std::max(v, w));
      if (a == b || !seen.emplace(a, b).second) continue;
      const float len = (rm.p[std::size_t(a)] - rm.p[std::size_t(b)]).norm();
      rm.adj[std::size_t(a)].push_back({b, len});
      rm.adj[std::size_t(b)].push_back({a, len});
    }
  }
  rm.edges = seen.size();
  return rm;
}

double floorAreaOf(const std::vector<Vec3>& points, float cell_area) {
  const float cell = std::sqrt(cell_area);
  std::set<std::tuple<int, int, int>> cells;
  for (const Vec3& p : points)
    cells.emplace(int(std::floor(p.x() / cell)), int(std::floor(p.y() / cell)), int(std::floor(p.z() / 0.1f)));
  return double(cells.size()) * cell_area;
}

std::size_t keepFloorComponents(Roadmap& rm, const std::vector<float>& levels, float cell_area, float min_island_area,
                                float max_step) {
  const int nv = int(rm.p.size());
  rm.comp.assign(std::size_t(nv), -1);
  rm.kept.assign(std::size_t(nv), false);
  std::size_t dropped = 0;
  int ncomp = 0;
  for (int s = 0; s < nv; ++s) {
    if (rm.comp[std::size_t(s)] >= 0) continue;
    std::vector<int> members{s};
    rm.comp[std::size_t(s)] = ncomp;
    for (std::size_t k = 0; k < members.size(); ++k)
      for (const auto& nb : rm.adj[std::size_t(members[k])])
        if (rm.comp[std::size_t(nb.node)] < 0) rm.comp[std::size_t(nb.node)] = ncomp, members.push_back(nb.node);
    int on_level = 0;
    for (int m : members) on_level += onLevel(levels, rm.p[std::size_t(m)].z(), max_step);
    std::vector<Vec3> at;
    for (int m : members) at.push_back(rm.p[std::size_t(m)]);
    const bool keep = floorAreaOf(at, cell_area) >= min_island_area && on_level * 2 >= int(members.size());
    for (int m : members) rm.kept[std::size_t(m)] = keep;
    if (!keep) dropped += members.size();
    ++ncomp;
  }
  return dropped;
}

// ---------------------------------------------------------------------------------------------
// 4. Nodes

namespace {

// Multi-source Dijkstra update: dist[v] = min(dist[v], d(src, v)) over the kept roadmap,
// stopping beyond `limit`.
void relax(const Roadmap& rm, int src, std::vector<float>& dist, float limit) {
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  std::vector<float> local(rm.p.size(), kUnreachable);
  local[std::size_t(src)] = 0.0f;
  pq.push({0.0f, src});
  while (!pq.empty()) {
    auto [d, u] = pq.top();
    pq.pop();
    if (d > local[std::size_t(u)]) continue;
    dist[std::size_t(u)] = std::min(dist[std::size_t(u)], d);
    for (const auto& nb : rm.adj[std::size_t(u)]) {
      const float nd = d + nb.length;
      if (nd < local[std::size_t(nb.node)] && nd <= limit && rm.kept[std::size_t(nb.node)]) {
        local[std::size_t(nb.node)] = nd;
        pq.push({nd, nb.node});
      }
    }
  }
}

// The nodes placed so far and every kept vertex's roadmap distance to the nearest of them.
struct Placement {
  const Roadmap& rm;
  float spacing;
  NodeSelection& sel;
  std::vector<float> dist;
  void add(int v) {
    sel.nodes.push_back(v);
    relax(rm, v, dist, 3.0f * spacing);
  }
};

// Roadmap edges whose ends lie in different rooms cross a doorway (or an open boundary):
// their midpoints clustered per room pair, a node at the vertex nearest each cluster's centre.
void placeDoorNodes(Placement& at) {
  const Roadmap& rm = at.rm;
  const std::vector<int>& room = at.sel.room;
  std::map<std::pair<int, int>, std::vector<std::pair<Vec3, int>>> crossings;
  for (int v = 0; v < int(rm.p.size()); ++v)
    for (const auto& nb : rm.adj[std::size_t(v)]) {
      const int a = room[std::size_t(v)], b = room[std::size_t(nb.node)];
      if (v < nb.node && rm.kept[std::size_t(v)] && a != b && a >= 0 && b >= 0) {
        const auto key = std::minmax(a, b);
        const Vec3 mid = 0.5f * (rm.p[std::size_t(v)] + rm.p[std::size_t(nb.node)]);
        crossings[key].push_back({mid, v});
        crossings[key].push_back({mid, nb.node});
      }
    }
  for (auto& [key, list] : crossings) {
    std::vector<bool> used(list.size(), false);
    for (std::size_t s = 0; s < list.size(); ++s) {
      if (used[s]) continue;
      Vec3 c = Vec3::Zero();
      std::vector<std::size_t> members;
      for (std::size_t k = s; k < list.size(); ++k)
        if (!used[k] && (list[k].first - list[s].first).norm() < 1.0f) used[k] = true, members.push_back(k);
      for (auto k : members) c += list[k].first;
      c /= float(members.size());
      int best = -1;
      float bd = kUnreachable;
      for (auto k : members) {
        const float d = (rm.p[std::size_t(list[k].second)] - c).norm();
        if (d < bd) bd = d, best = list[k].second;
      }
      if (best >= 0 && at.dist[std::size_t(best)] > 0.5f * at.spacing) {
        at.add(best);
        ++at.sel.door_nodes;
      }
    }
  }
}

// A node in every room that has walkable samples but no node: the sample nearest the room's
// centroid.
void placeRoomSeeds(Placement& at, const std::vector<assets::Region>& regions) {
  const Roadmap& rm = at.rm;
  const std::vector<int>& room = at.sel.room;
  for (const auto& r : regions) {
    bool has = false;
    for (int v : at.sel.nodes) has |= room[std::size_t(v)] == r.id;
    if (has) continue;
    Vec3 c(0, 0, r.floor_z);
    for (const auto& q : r.polygon) c.x() += q.x() / float(r.polygon.size()), c.y() += q.y() / float(r.polygon.size());
    int best = -1;
    float bd = kUnreachable;
    for (int v = 0; v < int(rm.p.size()); ++v)
      if (rm.kept[std::size_t(v)] && room[std::size_t(v)] == r.id) {
        const Vec3& p = rm.p[std::size_t(v)];
        const float d = (Eigen::Vector2f(p.x(), p.y()) - Eigen::Vector2f(c.x(), c.y())).norm();
        if (d < bd) bd = d, best = v;
      }
    if (best >= 0) {
      at.add(best);
      ++at.sel.room_seed_nodes;
    }
  }
}

}  // namespace

NodeSelection placeNodes(const Roadmap& rm, const assets::Scene& scene, const NodeRules& rules) {
  const int nv = int(rm.p.size());
  NodeSelection sel;
  sel.room.assign(std::size_t(nv), -1);
  for (int v = 0; v < nv; ++v)
    if (rm.kept[std::size_t(v)]) sel.room[std::size_t(v)] = scene.regionAt(rm.p[std::size_t(v)] + Vec3(0, 0, 0.05f));
  Placement at{rm, rules.spacing, sel, std::vector<float>(std::size_t(nv), kUnreachable)};
  if (rules.door_nodes && !scene.regions.empty()) placeDoorNodes(at);
  placeRoomSeeds(at, scene.regions);
  // Farthest-point selection in roadmap distance; unreached components come first.
  for (;;) {
    int far = -1;
    float fd = -1.0f;
    for (int v = 0; v < nv; ++v)
      if (rm.kept[std::size_t(v)] && at.dist[std::size_t(v)] > fd) fd = at.dist[std::size_t(v)], far = v;
    if (far < 0 || fd < rules.cover_ratio * rules.spacing) break;
    at.add(far);
  }
  return sel;
}

// ---------------------------------------------------------------------------------------------
// 5. Edges

namespace {

// Adds a-b when the agent walks it straight both ways within max_edge.
bool tryEdge(const Roadmap& rm, const std::vector<int>& nodes, NodeEdges& edges, const PhysicsWorld& world,
             float max_edge, int a, int b) {
  const Vec3 &pa = rm.p[std::size_t(nodes[std::size_t(a)])], &pb = rm.p[std::size_t(nodes[std::size_t(b)])];
  if ((pa - pb).norm() > max_edge) return false;
  if (world.canMoveStraight(pa, pb) && world.canMoveStraight(pb, pa)) {
    edges.emplace(std::min(a, b), std::max(a, b));
    return true;
  }
  return false;
}

std::vector<int> nodeComponents(std::size_t n, const NodeEdges& edges) {
  std::vector<int> c(n, -1);
  std::vector<std::vector<int>> adj(n);
  for (auto [a, b] : edges) adj[std::size_t(a)].push_back(b), adj[std::size_t(b)].push_back(a);
  int count = 0;
  for (int s = 0; s < int(n); ++s) {
    if (c[std::size_t(s)] >= 0) continue;
    std::vector<int> st{s};
    c[std::size_t(s)] = count;
    while (!st.empty()) {
      int u = st.back();
      st.pop_back();
      for (int w : adj[std::size_t(u)])
        if (c[std::size_t(w)] < 0) c[std::size_t(w)] = count, st.push_back(w);
    }
    ++count;
  }
  return c;
}

// A node component sharing a roadmap component with another node component (-1: none).
int splitComponent(const Roadmap& rm, const std::vector<int>& nodes, const std::vector<int>& nc) {
  std::map<int, int> first_nc;  // roadmap comp -> node comp seen first
  for (int k = 0; k < int(nodes.size()); ++k) {
    const int rc = rm.comp[std::size_t(nodes[std::size_t(k)])];
    auto it = first_nc.find(rc);
    if (it == first_nc.end())
      first_nc.emplace(rc, nc[std::size_t(k)]);
    else if (it->second != nc[std::size_t(k)])
      return it->second;
  }
  return -1;
}

// The kept roadmap's shortest path from any node of component `src` to the nearest node of
// another component (empty: none).
std::vector<int> pathToOtherComponent(const Roadmap& rm, const std::vector<int>& nodes, const std::vector<int>& node_of,
                                      const std::vector<int>& nc, int src) {
  const std::size_t nv = rm.p.size();
  std::vector<float> d(nv, kUnreachable);
  std::vector<int> prev(nv, -1);
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  for (int k = 0; k < int(nodes.size()); ++k)
    if (nc[std::size_t(k)] == src) d[std::size_t(nodes[std::size_t(k)])] = 0, pq.push({0.0f, nodes[std::size_t(k)]});
  int target = -1;
  while (!pq.empty()) {
    auto [du, u] = pq.top();
    pq.pop();
    if (du > d[std::size_t(u)]) continue;
    if (node_of[std::size_t(u)] >= 0 && nc[std::size_t(node_of[std::size_t(u)])] != src) {
      target = u;
      break;
    }
    for (const auto& nb : rm.adj[std::size_t(u)])
      if (rm.kept[std::size_t(nb.node)] && du + nb.length < d[std::size_t(nb.node)]) {
        d[std::size_t(nb.node)] = du + nb.length;
        prev[std::size_t(nb.node)] = u;
        pq.push({d[std::size_t(nb.node)], nb.node});
      }
  }
  std::vector<int> path;
  if (target < 0) return path;
  for (int u = target; u >= 0; u = prev[std::size_t(u)]) path.push_back(u);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

NodeEdges straightEdges(const Roadmap& rm, const std::vector<int>& nodes, const PhysicsWorld& world, float max_edge) {
  NodeEdges edges;
  for (int a = 0; a < int(nodes.size()); ++a)
    for (int b = a + 1; b < int(nodes.size()); ++b) tryEdge(rm, nodes, edges, world, max_edge, a, b);
  return edges;
}

int joinComponents(const Roadmap& rm, std::vector<int>& nodes, NodeEdges& edges, const PhysicsWorld& world,
                   float max_edge) {
  std::vector<int> node_of(rm.p.size(), -1);
  for (int k = 0; k < int(nodes.size()); ++k) node_of[std::size_t(nodes[std::size_t(k)])] = k;
  int added = 0;
  for (int guard = 0; guard < 1000; ++guard) {
    const std::vector<int> nc = nodeComponents(nodes.size(), edges);
    const int src = splitComponent(rm, nodes, nc);
    if (src < 0) break;
    const std::vector<int> path = pathToOtherComponent(rm, nodes, node_of, nc, src);
    if (path.empty()) break;
    // Greedy: from the current node, the farthest path vertex reachable in a straight move.
    const int before = int(nodes.size());
    std::size_t cur = 0;
    while (cur + 1 < path.size()) {
      const Vec3& from = rm.p[std::size_t(path[cur])];
      std::size_t reach = cur + 1;
      for (std::size_t k = path.size() - 1; k > cur + 1; --k) {
        const Vec3& to = rm.p[std::size_t(path[k])];
        if ((to - from).norm() <= max_edge && world.canMoveStraight(from, to) && world.canMoveStraight(to, from)) {
          reach = k;
          break;
        }
      }
      for (std::size_t k : {cur, reach})
        if (node_of[std::size_t(path[k])] < 0) {
          node_of[std::size_t(path[k])] = int(nodes.size());
          nodes.push_back(path[k]);
          ++added;
        }
      const int a = node_of[std::size_t(path[cur])], b = node_of[std::size_t(path[reach])];
      edges.emplace(std::min(a, b), std::max(a, b));
      cur = reach;
    }
    // Connect the new nodes to their neighbours as well.
    for (int a = before; a < int(nodes.size()); ++a)
      for (int b = 0; b < int(nodes.size()); ++b)
        if (a != b && !edges.count({std::min(a, b), std::max(a, b)})) tryEdge(rm, nodes, edges, world, max_edge, a, b);
  }
  return added;
}

void pruneCollinear(const Roadmap& rm, const std::vector<int>& nodes, NodeEdges& edges, float collinear_deg) {
  if (collinear_deg >= 180.0f) return;
  const float cos_lim = std::cos(collinear_deg * float(M_PI) / 180.0f);
  auto at = [&](int k) -> const Vec3& { return rm.p[std::size_t(nodes[std::size_t(k)])]; };
  std::vector<std::set<int>> adj(nodes.size());
  for (auto [a, b] : edges) adj[std::size_t(a)].insert(b), adj[std::size_t(b)].insert(a);
  std::vector<std::pair<int, int>> order(edges.begin(), edges.end());
  auto len = [&](int a, int b) { return (at(a) - at(b)).norm(); };
  std::stable_sort(order.begin(), order.end(),
                   [&](const auto& x, const auto& y) { return len(x.first, x.second) > len(y.first, y.second); });
  for (auto [u, v] : order) {
    for (int w : adj[std::size_t(u)]) {
      if (w == v || !adj[std::size_t(v)].count(w)) continue;
      const Vec3 a = at(u) - at(w), b = at(v) - at(w);
      if (a.normalized().dot(b.normalized()) <= cos_lim) {
        adj[std::size_t(u)].erase(v), adj[std::size_t(v)].erase(u);
        edges.erase({std::min(u, v), std::max(u, v)});
        break;
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The graph

std::string nodeId(const std::string& scan, const Vec3& p, int index) {
  auto fnv = [](std::uint64_t h, const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    return h;
  };
  const std::string key = scan + "/" + std::to_string(std::lround(p.x() * 1000)) + "/" +
                          std::to_string(std::lround(p.y() * 1000)) + "/" + std::to_string(std::lround(p.z() * 1000)) +
                          "/" + std::to_string(index);
  const std::uint64_t h1 = fnv(1469598103934665603ull, key), h2 = fnv(0x9e3779b97f4a7c15ull, key + "#");
  char buf[33];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(h1),
                static_cast<unsigned long long>(h2));
  return buf;
}

NavGraph assembleGraph(const std::string& scan, const Roadmap& rm, const NodeSelection& sel, const NodeEdges& edges,
                       const std::vector<float>& levels, const AgentBody& body) {
  std::vector<NavNode> out;
  for (int k = 0; k < int(sel.nodes.size()); ++k) {
    const int v = sel.nodes[std::size_t(k)];
    const Vec3 f = rm.p[std::size_t(v)];
    NavNode n;
    n.position = f + Vec3(0, 0, body.camera_height);
    n.id = nodeId(scan, n.position, k);
    n.pose = cameraPose(n.position);
    n.height = body.camera_height;
    n.floor = levelOf(levels, f.z(), body.max_step);
    n.room = sel.room[std::size_t(v)];
    out.push_back(std::move(n));
  }
  return NavGraph(scan, std::move(out), std::vector<std::pair<int, int>>(edges.begin(), edges.end()));
}

}  // namespace emnav::sim
