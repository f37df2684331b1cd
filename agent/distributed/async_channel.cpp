#include "agent/distributed/async_channel.h"

#include "agent/model/torch_errors.h"

#include <spdlog/spdlog.h>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

#include <deque>
#include <map>
#include <thread>

namespace emnav::agent {
namespace {

using Clock = std::chrono::steady_clock;
const std::string kPrefix = "emnav/async/";
// How often a waiting side asks the store again: a round trip on loopback is ~50 us, and a
// learner update takes tens of milliseconds or more.
constexpr std::chrono::milliseconds kPoll{2};

std::string key(const std::string& k) { return kPrefix + k; }
std::string queueKey(int actor, const std::string& what) { return key("traj/" + std::to_string(actor) + "/" + what); }

std::vector<std::uint8_t> bytesOf(const std::string& s) { return {s.begin(), s.end()}; }
std::string stringOf(const std::vector<std::uint8_t>& v) { return {v.begin(), v.end()}; }

c10::intrusive_ptr<c10d::TCPStore> connect(const JobEnvironment& env, bool server, std::chrono::seconds timeout) {
  c10d::TCPStoreOptions o;
  o.port = std::uint16_t(env.master_port);
  o.isServer = server;
  o.waitWorkers = false;  // actors come and go
  o.timeout = timeout;
  return c10::make_intrusive<c10d::TCPStore>(env.master_addr, o);
}

std::string where(const JobEnvironment& env) {
  return "training job (" + std::string(env.rank == 0 ? "learner" : "actor " + std::to_string(env.rank)) + ", " +
         env.master_addr + ":" + std::to_string(env.master_port) + ")";
}

}  // namespace

// ---------------------------------------------------------------------------------------------

struct LearnerChannel::Impl {
  std::string where;
  c10::intrusive_ptr<c10d::TCPStore> store;
  std::vector<std::int64_t> taken;  // by actor rank
  std::deque<std::int64_t> published;
  struct Heard {
    std::int64_t beats = -1;
    Clock::time_point at{};
  };
  std::vector<Heard> heard;

  void noteAlive(int a) {
    const std::int64_t beats = store->add(key("alive/" + std::to_string(a)), 0);
    auto& h = heard[std::size_t(a)];
    if (beats > 0 && beats != h.beats) h.at = Clock::now();
    h.beats = beats;
  }
};

LearnerChannel::LearnerChannel(const JobEnvironment& env, std::chrono::seconds timeout)
    : impl_(std::make_unique<Impl>()), actors_(env.world_size - 1) {
  impl_->where = where(env);
  guarded(impl_->where, [&] {
    impl_->store = connect(env, true, timeout);
    // A learner that restarts finds its store empty (it lived in the old process).
    impl_->store->deleteKey(key("done"));
    return 0;
  });
  impl_->taken.assign(std::size_t(actors_ + 1), 0);
  impl_->heard.assign(std::size_t(actors_ + 1), {});
}

LearnerChannel::~LearnerChannel() = default;

void LearnerChannel::publish(std::int64_t version, const std::string& message) {
  guarded(impl_->where + ": publish", [&] {
    auto& m = *impl_;
    m.store->set(key("params/" + std::to_string(version)), bytesOf(message));
    if (m.published.empty()) m.store->set(key("params/first"), bytesOf(std::to_string(version)));
    m.store->set(key("params/latest"), bytesOf(std::to_string(version)));
    m.published.push_back(version);
    // Three kept: a lock-step actor may still need the one before the newest.
    while (m.published.size() > 3) {
      m.store->deleteKey(key("params/" + std::to_string(m.published.front())));
      m.published.pop_front();
    }
    return 0;
  });
}

std::optional<std::string> LearnerChannel::take(int actor) {
  return guarded(impl_->where + ": read actor " + std::to_string(actor), [&]() -> std::optional<std::string> {
    auto& m = *impl_;
    auto& taken = m.taken[std::size_t(actor)];
    if (m.store->add(queueKey(actor, "count"), 0) <= taken) return std::nullopt;
    const std::string k = queueKey(actor, std::to_string(taken));
    std::string msg = stringOf(m.store->get(k));
    m.store->deleteKey(k);
    ++taken;
    m.store->set(queueKey(actor, "taken"), bytesOf(std::to_string(taken)));
    m.heard[std::size_t(actor)].at = Clock::now();
    return msg;
  });
}

double LearnerChannel::silentFor(int actor) {
  return guarded(impl_->where, [&] {
    impl_->noteAlive(actor);
    const auto& h = impl_->heard[std::size_t(actor)];
    return h.at == Clock::time_point{} ? -1.0 : std::chrono::duration<double>(Clock::now() - h.at).count();
  });
}

void LearnerChannel::finish() {
  guarded(impl_->where + ": finish", [&] {
    auto& m = *impl_;
    m.store->set(key("done"), bytesOf("1"));
    std::vector<int> live;
    for (int a = 1; a <= actors_; ++a) {
      const double s = silentFor(a);
      if (s >= 0 && s < 30) live.push_back(a);
    }
    const auto deadline = Clock::now() + std::chrono::seconds(10);
    for (const int a : live)
      while (!m.store->check({key("bye/" + std::to_string(a))}) && Clock::now() < deadline)
        std::this_thread::sleep_for(kPoll);
    return 0;
  });
}

// ---------------------------------------------------------------------------------------------

struct ActorChannel::Impl {
  JobEnvironment env;
  std::chrono::seconds timeout;
  std::string where;
  c10::intrusive_ptr<c10d::TCPStore> store;
  std::int64_t sequence = 0;  // this actor's next message
  Clock::time_point last_beat{};

  void reconnect() {
    store = connect(env, false, timeout);
    sequence = store->add(queueKey(env.rank, "count"), 0);
  }

  // f(store), reconnecting while the learner is away (it restarts from its checkpoint), up to
  // `timeout` from the first failure.
  template <class F>
  auto withStore(F f) {
    std::optional<Clock::time_point> lost;
    for (;;) {
      try {
        if (!store) reconnect();
        if (lost) spdlog::info("{}: reconnected to the learner", where);
        lost.reset();
        return f(*store);
      } catch (const std::exception& e) {
        const auto now = Clock::now();
        if (!lost) {
          lost = now;
          spdlog::warn("{}: the learner's store is unreachable ({}); reconnecting for up to {} s", where,
                       firstLine(e.what()), timeout.count());
        }
        if (now - *lost > timeout) throw Error(where, "the learner is gone: " + firstLine(e.what()));
        store.reset();
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
      }
    }
  }

  void beat(c10d::TCPStore& s) {
    if (Clock::now() - last_beat < std::chrono::seconds(1)) return;
    s.add(key("alive/" + std::to_string(env.rank)), 1);
    last_beat = Clock::now();
  }
};

ActorChannel::ActorChannel(const JobEnvironment& env, std::chrono::seconds timeout) : impl_(std::make_unique<Impl>()) {
  impl_->env = env;
  impl_->timeout = timeout;
  impl_->where = where(env);
  impl_->withStore([](c10d::TCPStore&) { return 0; });
  spdlog::info("{}: connected to the learner", impl_->where);
}

ActorChannel::~ActorChannel() = default;

std::optional<std::string> ActorChannel::parameters(std::int64_t have, std::int64_t exact) {
  auto& m = *impl_;
  return m.withStore([&](c10d::TCPStore& s) -> std::optional<std::string> {
    for (;;) {
      m.beat(s);
      if (s.check({key("done")})) {
        finished_ = true;
        return std::nullopt;
      }
      std::int64_t v = exact;
      if (v < 0 && s.check({key("params/latest")})) v = std::stoll(stringOf(s.get(key("params/latest"))));
      // Another version than ours is news: a newer one, or an older one from a learner that
      // restarted from its checkpoint. The learner may drop a version between the two reads:
      // then ask again.
      if (v >= 0 && (exact >= 0 || v != have) && s.check({key("params/" + std::to_string(v))})) {
        try {
          return stringOf(s.get(key("params/" + std::to_string(v))));
        } catch (const std::exception&) {
          if (!s.check({key("params/latest")})) throw;
          continue;
        }
      }
      if (exact < 0 && have >= 0) return std::nullopt;
      std::this_thread::sleep_for(kPoll);
    }
  });
}

std::int64_t ActorChannel::firstVersion() {
  auto& m = *impl_;
  return m.withStore([&](c10d::TCPStore& s) -> std::int64_t {
    for (;;) {
      m.beat(s);
      if (s.check({key("done")})) {
        finished_ = true;
        return -1;
      }
      if (s.check({key("params/first")})) return std::stoll(stringOf(s.get(key("params/first"))));
      std::this_thread::sleep_for(kPoll);
    }
  });
}

bool ActorChannel::send(const std::string& message, int max_queue) {
  auto& m = *impl_;
  return m.withStore([&](c10d::TCPStore& s) {
    const std::string taken_key = queueKey(m.env.rank, "taken");
    for (;;) {
      m.beat(s);
      if (s.check({key("done")})) {
        finished_ = true;
        return false;
      }
      const std::int64_t taken = s.check({taken_key}) ? std::stoll(stringOf(s.get(taken_key))) : 0;
      if (m.sequence - taken < max_queue) break;
      std::this_thread::sleep_for(kPoll);
    }
    // The message first, then the count that makes it visible.
    s.set(queueKey(m.env.rank, std::to_string(m.sequence)), bytesOf(message));
    m.sequence = s.add(queueKey(m.env.rank, "count"), 1);
    return true;
  });
}

std::int64_t ActorChannel::nextSequence() {
  return impl_->withStore([&](c10d::TCPStore&) { return impl_->sequence; });
}

void ActorChannel::leave() {
  if (!impl_->store) return;
  try {
    impl_->store->set(key("bye/" + std::to_string(impl_->env.rank)), bytesOf("1"));
  } catch (const std::exception&) {
    // The learner is already gone: nobody waits for the goodbye.
  }
}

}  // namespace emnav::agent
