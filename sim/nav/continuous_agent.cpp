#include "sim/nav/continuous_agent.h"

#include "assets/core/error.h"

#include <cmath>

namespace emnav::sim {

ContinuousAgent::ContinuousAgent(const PhysicsWorld& world) : world_(world) {}

void ContinuousAgent::reset(const Vec3& p, float heading) {
  auto f = world_.floorBelow(p + Vec3(0, 0, world_.body().max_step), 2.0f + world_.body().max_step);
  auto where = [&] {
    return "(" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) + ")";
  };
  if (!f) throw Error("continuous agent: no walkable floor under " + where());
  if (!world_.fits(*f)) throw Error("continuous agent: the agent does not fit at " + where());
  pos_ = *f;
  heading_ = 0.0f;
  turn(heading);
}

void ContinuousAgent::turn(float radians) {
  const float two_pi = float(2.0 * M_PI);
  heading_ = std::fmod(heading_ + radians, two_pi);
  if (heading_ < 0) heading_ += two_pi;
}

MoveResult ContinuousAgent::moveForward(float metres) {
  MoveResult r;
  Eigen::Vector2f remaining = Eigen::Vector2f(std::sin(heading_), std::cos(heading_)) * metres;
  const float sub = 0.5f * world_.body().sample_step;
  // Each iteration either advances by a sub-step or handles one contact; the bound only
  // guards against oscillation in corners.
  for (int iter = 0; iter < 4000 && remaining.norm() > 1e-4f; ++iter) {
    Eigen::Vector2f stepv = remaining;
    if (stepv.norm() > sub) stepv = stepv.normalized() * sub;
    if (auto f = world_.step(pos_, pos_.x() + stepv.x(), pos_.y() + stepv.y())) {
      pos_ = *f;
      remaining -= stepv;
      r.moved += stepv.norm();
      continue;
    }
    // Blocked: advance to the last free fraction of this sub-step (bisection, ~0.1 mm).
    float lo = 0.0f, hi = 1.0f;
    Vec3 best = pos_;
    for (int k = 0; k < 9; ++k) {
      const float mid = 0.5f * (lo + hi);
      if (auto f = world_.step(pos_, pos_.x() + stepv.x() * mid, pos_.y() + stepv.y() * mid))
        lo = mid, best = *f;
      else
        hi = mid;
    }
    r.moved += (Eigen::Vector2f(best.x(), best.y()) - Eigen::Vector2f(pos_.x(), pos_.y())).norm();
    remaining -= stepv * lo;
    pos_ = best;
    // Slide: remove the component of the remaining motion into the touched surfaces. No
    // surface (a ledge, a step too high) or nothing left to slide: stop.
    const Vec3 n3 = world_.contactNormal(pos_, 0.01f);
    const Eigen::Vector2f n(n3.x(), n3.y());
    const float into = remaining.dot(n);
    if (n.squaredNorm() < 0.25f || into >= 0.0f) {
      r.blocked = true;
      r.collided = n.squaredNorm() >= 0.25f;
      return r;
    }
    r.collided = true;
    remaining -= into * n;
    // Nudge off the surface by a hair so the next sub-step does not start in contact.
    if (auto f = world_.step(pos_, pos_.x() + n.x() * 2e-4f, pos_.y() + n.y() * 2e-4f)) pos_ = *f;
    if (remaining.norm() < 1e-4f) r.blocked = true;
  }
  return r;
}

int ContinuousAgent::snap(const NavGraph& g) const {
  int best = -1;
  float bd = kUnreachable;
  for (int i = 0; i < g.size(); ++i) {
    const Vec3 f = g.node(i).floorPoint();
    if (std::abs(f.z() - pos_.z()) >= 1.0f) continue;
    const float d = std::hypot(f.x() - pos_.x(), f.y() - pos_.y());
    if (d < bd) bd = d, best = i;
  }
  return best;
}

}  // namespace emnav::sim
