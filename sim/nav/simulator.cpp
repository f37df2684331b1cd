#include "sim/nav/simulator.h"

#include "assets/core/error.h"

#include <algorithm>
#include <cmath>

namespace emnav::sim {

namespace {

constexpr float kTwoPi = float(2.0 * M_PI);
float wrap2pi(float a) {
  a = std::fmod(a, kTwoPi);
  return a < 0 ? a + kTwoPi : a;
}
// A discretized heading as a whole number of 30-degree steps: summing float steps drifts
// (twelve right turns gave 2pi - 5e-7, not 0).
float snapHeading(float a) {
  const int h = int(std::lround(a / render::kViewStep)) % render::kHeadings;
  return float(h < 0 ? h + render::kHeadings : h) * render::kViewStep;
}

}  // namespace

Simulator::Simulator(SimulatorConfig cfg) : cfg_(std::move(cfg)) {
  if (cfg_.batch_size < 1) throw Error("simulator: batch_size must be at least 1");
  half_hfov_ = std::atan(std::tan(cfg_.camera.vfov * 0.5f) * float(cfg_.camera.width) / float(cfg_.camera.height));
  episodes_.resize(std::size_t(cfg_.batch_size));
  states_.resize(std::size_t(cfg_.batch_size));
}

void Simulator::addScan(NavGraphPtr graph, std::shared_ptr<const render::Renderer> renderer) {
  if (!graph) throw Error("simulator: addScan without a graph");
  Scan s;
  s.graph = graph;
  s.renderer = std::move(renderer);
  s.candidates.resize(std::size_t(graph->size()));
  for (int u = 0; u < graph->size(); ++u)
    for (const auto& nb : graph->neighbors(u)) {
      Candidate c;
      c.node = nb.node;
      c.viewpointId = graph->node(nb.node).id;
      c.heading = graph->heading(u, nb.node);
      c.elevation = graph->elevation(u, nb.node);
      c.distance = nb.length;
      // The view whose centre is nearest in (heading, elevation), as EnvDrop's make_candidate.
      float best = kUnreachable;
      for (int v = 0; v < render::kViews; ++v) {
        const float dh = wrapAngle(c.heading - render::viewHeading(v));
        const float de = c.elevation - render::viewElevation(v);
        const float d = dh * dh + de * de;
        if (d < best) best = d, c.pointId = v;
      }
      s.candidates[u].push_back(std::move(c));
    }
  const std::string name = graph->scan();
  scans_[name] = std::move(s);
}

NavGraphPtr Simulator::graph(const std::string& scan) const { return scanOf(scan).graph; }

const Simulator::Scan& Simulator::scanOf(const std::string& id) const {
  auto it = scans_.find(id);
  if (it == scans_.end()) throw Error("simulator: unknown scan '" + id + "'");
  return it->second;
}

void Simulator::newEpisode(const std::vector<std::string>& scanIds, const std::vector<std::string>& viewpointIds,
                           const std::vector<float>& headings, const std::vector<float>& elevations) {
  const std::size_t n = episodes_.size();
  if (scanIds.size() != n || viewpointIds.size() != n || headings.size() != n || elevations.size() != n)
    throw Error("simulator: newEpisode needs " + std::to_string(n) + " scans, viewpoints, headings and elevations");
  for (std::size_t i = 0; i < n; ++i) {
    Episode& e = episodes_[i];
    e.scan = &scanOf(scanIds[i]);
    e.node = e.scan->graph->index(viewpointIds[i]);
    e.heading = wrap2pi(headings[i]);
    e.elevation = std::clamp(elevations[i], cfg_.min_elevation, cfg_.max_elevation);
    if (cfg_.discretized) {
      e.heading = snapHeading(e.heading);
      e.elevation = std::clamp(std::round(e.elevation / render::kViewStep), -1.0f, 1.0f) * render::kViewStep;
    }
    e.step = 0;
    states_[i].scanId = scanIds[i];
  }
  stale_ = true;
}

void Simulator::makeAction(const std::vector<int>& index, const std::vector<float>& heading,
                           const std::vector<float>& elevation) {
  const std::size_t n = episodes_.size();
  if (index.size() != n || heading.size() != n || elevation.size() != n)
    throw Error("simulator: makeAction needs " + std::to_string(n) + " indices, headings and elevations");
  if (stale_) getState();  // navigableLocations must be current for the indices
  for (std::size_t i = 0; i < n; ++i) {
    Episode& e = episodes_[i];
    if (!e.scan) throw Error("simulator: makeAction before newEpisode");
    const auto& nav = states_[i].navigableLocations;
    if (index[i] < 0 || index[i] >= int(nav.size()))
      throw Error("simulator: episode " + std::to_string(i) + ": action index " + std::to_string(index[i]) +
                  " out of range (" + std::to_string(nav.size()) + " navigable locations)");
    e.node = nav[std::size_t(index[i])].node;
    if (cfg_.discretized) {
      e.heading = snapHeading(e.heading + float((heading[i] > 0) - (heading[i] < 0)) * render::kViewStep);
      const float el = e.elevation + float((elevation[i] > 0) - (elevation[i] < 0)) * render::kViewStep;
      e.elevation = std::clamp(el, -render::kViewStep, render::kViewStep);
    } else {
      e.heading = wrap2pi(e.heading + heading[i]);
      e.elevation = std::clamp(e.elevation + elevation[i], cfg_.min_elevation, cfg_.max_elevation);
    }
    ++e.step;
  }
  stale_ = true;
}

void Simulator::populate(int i) {
  const Episode& e = episodes_[std::size_t(i)];
  SimState& s = states_[std::size_t(i)];
  const NavGraph& g = *e.scan->graph;
  const NavNode& here = g.node(e.node);
  s.step = e.step;
  s.heading = e.heading;
  s.elevation = e.elevation;
  s.viewIndex = render::nearestView(e.heading, e.elevation);
  s.location.viewpointId = here.id;
  s.location.node = e.node;
  s.location.point = here.position;
  s.location.rel_heading = s.location.rel_elevation = s.location.rel_distance = 0;
  auto& nav = s.navigableLocations;
  nav.resize(1);
  nav[0] = s.location;
  for (const Candidate& c : e.scan->candidates[std::size_t(e.node)]) {
    const float rh = wrapAngle(c.heading - e.heading);
    if (cfg_.navigable_in_view_only && std::abs(rh) > half_hfov_) continue;
    nav.emplace_back();
    NavigableLocation& l = nav.back();
    l.viewpointId = c.viewpointId;
    l.node = c.node;
    l.point = g.node(c.node).position;
    l.rel_heading = rh;
    l.rel_elevation = c.elevation - e.elevation;
    l.rel_distance = c.distance;
  }
  std::stable_sort(nav.begin() + 1, nav.end(), [](const NavigableLocation& a, const NavigableLocation& b) {
    return a.rel_heading * a.rel_heading + a.rel_elevation * a.rel_elevation <
           b.rel_heading * b.rel_heading + b.rel_elevation * b.rel_elevation;
  });
  if (cfg_.render && e.scan->renderer) renderView(i, s.view);
}

const std::vector<SimState>& Simulator::getState() {
  if (stale_) {
    for (int i = 0; i < int(episodes_.size()); ++i) {
      if (!episodes_[std::size_t(i)].scan) throw Error("simulator: getState before newEpisode");
      populate(i);
    }
    stale_ = false;
  }
  return states_;
}

const std::vector<Candidate>& Simulator::candidates(int i) const {
  const Episode& e = episodes_.at(std::size_t(i));
  if (!e.scan) throw Error("simulator: candidates before newEpisode");
  return e.scan->candidates[std::size_t(e.node)];
}

void Simulator::renderView(int i, render::Frame& out) const {
  const Episode& e = episodes_.at(std::size_t(i));
  if (!e.scan || !e.scan->renderer) throw Error("simulator: no renderer for episode " + std::to_string(i));
  render::CameraPose pose;
  pose.position = e.scan->graph->node(e.node).position;
  pose.heading = e.heading;
  pose.elevation = e.elevation;
  e.scan->renderer->render(pose, cfg_.camera, cfg_.render_options, out);
}

render::Panorama Simulator::panorama(int i, const render::Intrinsics& k, const render::RenderOptions& opt) const {
  const Episode& e = episodes_.at(std::size_t(i));
  if (!e.scan || !e.scan->renderer) throw Error("simulator: no renderer for episode " + std::to_string(i));
  return render::renderPanorama(*e.scan->renderer, e.scan->graph->node(e.node).position, k, opt);
}

}  // namespace emnav::sim
