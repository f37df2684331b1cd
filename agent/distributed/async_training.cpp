#include "agent/distributed/async_training.h"

#include "agent/formats/trajectory_replay.h"
#include "assets/core/error.h"

#include <spdlog/spdlog.h>

#include <thread>

namespace emnav::agent {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::uint64_t fingerprintOf(const std::vector<Episode>& pool) {
  std::vector<std::string> ids;
  ids.reserve(pool.size());
  for (const auto& e : pool) ids.push_back(e.id);
  return poolFingerprint(ids);
}

// An actor is reported silent after this long without a message or a heartbeat.
constexpr double kSilentSeconds = 30;

}  // namespace

AsyncLearner::AsyncLearner(const JobEnvironment& env, const AsyncOptions& options, Trainer& trainer,
                           Trainer::EnvFactory make_env, std::chrono::seconds timeout)
    : options_(options),
      timeout_(timeout),
      trainer_(trainer),
      make_env_(std::move(make_env)),
      channel_(env, timeout),
      fingerprint_(fingerprintOf(trainer.pool())),
      silent_(std::size_t(env.world_size), false) {
  if (options.lockstep && options.publish_every != 1)
    throw Error("--lockstep", "needs --publish-every 1 (one update of staleness)");
  publish();
}

void AsyncLearner::publish() {
  const std::string m = encodeParameters(trainer_.parameterMessage());
  parameter_bytes_ = m.size();
  channel_.publish(trainer_.iteration(), m);
}

// The next batch's messages, by actor rank. Free running: whatever arrives, round robin over
// the actors, until the messages hold a batch; lock-step: the next message of every actor.
std::vector<std::pair<int, std::string>> AsyncLearner::collect() {
  const int A = channel_.actors(), B = trainer_.config().batch_size;
  std::vector<std::pair<int, std::string>> out;
  const auto t0 = Clock::now();
  auto last_report = t0;
  if (options_.lockstep) {
    for (int a = 1; a <= A; ++a) {
      for (;;) {
        if (auto m = channel_.take(a)) {
          out.emplace_back(a, std::move(*m));
          break;
        }
        if (since(t0) > double(timeout_.count()))
          throw Error("training job (learner)", "lock-step: actor " + std::to_string(a) + " sent nothing for " +
                                                    std::to_string(timeout_.count()) + " s");
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    }
    return out;
  }
  // A message holds one shard: B / A episodes, rounded.
  const int shard = std::max(1, B / A);
  int episodes = 0;
  while (episodes < B) {
    bool any = false;
    for (int i = 0; i < A && episodes < B; ++i) {
      const int a = 1 + (next_actor_ - 1 + i) % A;
      if (auto m = channel_.take(a)) {
        if (silent_[std::size_t(a)]) spdlog::info("training job (learner): actor {} is back", a);
        silent_[std::size_t(a)] = false;
        out.emplace_back(a, std::move(*m));
        episodes += shard;
        any = true;
      }
    }
    next_actor_ = 1 + next_actor_ % A;
    if (any) continue;
    if (since(last_report) > 5) {  // a dead actor is noticed without a message
      last_report = Clock::now();
      for (int a = 1; a <= A; ++a) {
        const double s = channel_.silentFor(a);
        if (s > kSilentSeconds && !silent_[std::size_t(a)]) {
          spdlog::warn("training job (learner): actor {} silent for {:.0f} s; training on with the others", a, s);
          silent_[std::size_t(a)] = true;
        }
      }
    }
    if (since(t0) > double(timeout_.count()))
      throw Error("training job (learner)",
                  "no actor sent a trajectory for " + std::to_string(timeout_.count()) + " s");
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return out;
}

IterationStats AsyncLearner::iterate() {
  const auto t0 = Clock::now();
  const auto messages = collect();
  const double waited = since(t0);
  const auto t1 = Clock::now();
  const auto& pool = trainer_.pool();
  std::vector<Trajectory> batch;
  double lag = 0, actor_wait = 0, actor_act = 0;
  for (const auto& [actor, bytes] : messages) {
    const std::string source = "trajectory message from actor " + std::to_string(actor);
    const TrajectoryMessage m = decodeTrajectories(bytes, source);
    if (m.pool_fingerprint != fingerprint_)
      throw Error(source, "the actor trains on another episode pool (other inputs or options than the learner's)");
    if (m.policy_version > trainer_.iteration()) {  // sent before this learner restarted
      spdlog::warn(
          "training job (learner): dropped a batch of actor {} that acted with parameters {}, newer than "
          "the learner's {} (the learner resumed from an earlier checkpoint)",
          actor, m.policy_version, trainer_.iteration());
      continue;
    }
    actor_wait += m.wait_seconds / double(messages.size());
    actor_act += m.act_seconds / double(messages.size());
    bytes_received_ += bytes.size();
    for (const auto& r : m.records) {
      if (r.pool_index >= pool.size())
        throw Error(source, "episode " + std::to_string(r.pool_index) + " of a pool of " + std::to_string(pool.size()));
      if (envs_.size() <= batch.size()) envs_.push_back(make_env_());
      batch.push_back(replay(*envs_[batch.size()], pool[r.pool_index], r, source));
      lag += double(trainer_.iteration() - m.policy_version);
    }
  }
  if (batch.empty()) return iterate();  // every batch was dropped: the next ones
  IterationStats s = trainer_.learnOn(batch, lag / double(batch.size()));
  s.actor_seconds = waited;
  s.actor_wait_seconds = actor_wait;
  s.actor_act_seconds = actor_act;
  episodes_received_ += batch.size();
  if (s.iteration % options_.publish_every == 0) publish();
  s.learner_seconds = since(t1);  // decoding and replaying too, and publishing
  return s;
}

void AsyncLearner::finish() { channel_.finish(); }

void runActor(const JobEnvironment& env, const AsyncOptions& options, Trainer& trainer, std::chrono::seconds timeout) {
  ActorChannel channel(env, timeout);
  const auto& pool = trainer.pool();
  std::unordered_map<std::string, std::uint64_t> index;  // a repeated episode is one episode
  for (std::uint64_t i = 0; i < pool.size(); ++i) index.emplace(pool[i].id, i);
  const std::uint64_t fingerprint = fingerprintOf(pool);
  const std::string source = "parameter message from the learner";
  // The queue's message k is the sampler's batch first + k: a restarted actor (its queue
  // already holds messages) goes on where the one it replaces stopped.
  const std::int64_t first = channel.firstVersion();
  if (channel.finished()) return channel.leave();
  if (const std::int64_t n = first + channel.nextSequence(); n > 0) {
    trainer.seekBatch(n);
    spdlog::info("training job (actor {}): continuing at batch {}", env.rank, n);
  }
  std::int64_t have = -1;
  for (;;) {
    const auto t0 = Clock::now();
    std::optional<std::string> p;
    if (options.lockstep)  // message k acts with version first + k - 1 (the first two with `first`)
      p = channel.parameters(have, channel.firstVersion() + std::max<std::int64_t>(0, channel.nextSequence() - 1));
    else
      p = channel.parameters(have);
    if (channel.finished()) break;
    if (p) {
      const ParameterMessage m = decodeParameters(*p, source);
      if (m.policy_version != have) trainer.setParameters(m, source);
      have = m.policy_version;
    }
    const double wait = since(t0);
    const auto t1 = Clock::now();
    const std::vector<Trajectory> trajectories = trainer.act();
    TrajectoryMessage m;
    m.actor = std::uint32_t(env.rank);
    m.policy_version = have;
    m.sequence = channel.nextSequence();
    m.pool_fingerprint = fingerprint;
    m.act_seconds = float(since(t1));
    m.wait_seconds = float(wait);
    for (const auto& t : trajectories) m.records.push_back(recordOf(t, index.at(t.episode.id)));
    if (!channel.send(encodeTrajectories(m), options.max_queue)) break;
  }
  channel.leave();
}

}  // namespace emnav::agent
