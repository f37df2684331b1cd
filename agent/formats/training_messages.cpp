#include "agent/formats/training_messages.h"

#include "assets/core/check.h"
#include "assets/core/error.h"

#include <zlib.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace emnav::agent {
namespace {

constexpr std::uint32_t kVersion = 1;
// Far above any real message (a batch is tens of episodes of tens of steps; a model is tens of
// millions of floats), low enough that no count can make a decoder allocate gigabytes.
constexpr std::size_t kMaxBytes = std::size_t(1) << 31;
constexpr std::uint32_t kMaxRank = 8;
constexpr std::uint32_t kMaxName = 4096;

std::uint32_t crcOf(std::string_view b) {
  return static_cast<std::uint32_t>(::crc32(0, reinterpret_cast<const Bytef*>(b.data()), static_cast<uInt>(b.size())));
}

class Writer {
 public:
  explicit Writer(const char* magic) { out_.append(magic, 4); }
  template <class T>
  void put(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void putString(const std::string& s) {
    put(std::uint32_t(s.size()));
    out_ += s;
  }
  void putFloats(const std::vector<float>& v) {
    out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
  }
  std::string finish() {
    put(crcOf(out_));
    return std::move(out_);
  }

 private:
  std::string out_;
};

// Reads what the header promises, failing with `source` named when the bytes run out.
class Reader {
 public:
  Reader(std::string_view bytes, const std::string& source, const char* magic, const char* what, bool verify)
      : source_(source) {
    if (bytes.size() > kMaxBytes) fail(std::to_string(bytes.size()) + " bytes is larger than any " + what);
    if (bytes.size() < 12 || std::memcmp(bytes.data(), magic, 4) != 0) fail(std::string("not an emnav ") + what);
    body_ = bytes.substr(0, bytes.size() - 4);
    std::uint32_t stored = 0;
    std::memcpy(&stored, bytes.data() + bytes.size() - 4, 4);
    if (verify && stored != crcOf(body_)) fail("checksum mismatch (the message is damaged)");
    at_ = 4;
    const auto version = get<std::uint32_t>("version");
    if (version != kVersion)
      fail("version " + std::to_string(version) + " (this emnav reads version " + std::to_string(kVersion) + ")");
  }
  template <class T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, body_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  // A count of items of at least `item_bytes` each, checked against the bytes left.
  std::size_t count(const char* what, std::size_t item_bytes) {
    const auto n = get<std::uint32_t>(what);
    if (item_bytes > 0 && n > left() / item_bytes)
      fail(std::string(what) + " " + std::to_string(n) + " is more than the message holds");
    return n;
  }
  std::string getString(const char* what, std::uint32_t max) {
    const auto n = get<std::uint32_t>(what);
    if (n > max) fail(std::string(what) + " of " + std::to_string(n) + " bytes");
    need(n, what);
    std::string s(body_.substr(at_, n));
    at_ += n;
    return s;
  }
  std::vector<float> getFloats(std::size_t n, const char* what) {
    if (n > left() / sizeof(float))
      fail(std::string(what) + ": " + std::to_string(n) + " floats, more than the message holds");
    std::vector<float> v(n);
    if (n > 0) std::memcpy(v.data(), body_.data() + at_, n * sizeof(float));
    at_ += n * sizeof(float);
    return v;
  }
  void end() {
    if (left() != 0) fail(std::to_string(left()) + " bytes after the last entry");
  }
  [[noreturn]] void fail(const std::string& problem) const { throw Error(source_, problem); }

 private:
  std::size_t left() const { return body_.size() - at_; }
  void need(std::size_t n, const char* what) const {
    if (n > left()) fail(std::string("truncated (") + what + ")");
  }
  std::string source_;
  std::string_view body_;
  std::size_t at_ = 0;
};

}  // namespace

std::string encodeTrajectories(const TrajectoryMessage& m) {
  Writer w("EMTJ");
  w.put(kVersion);
  w.put(m.actor);
  w.put(m.policy_version);
  w.put(m.sequence);
  w.put(m.pool_fingerprint);
  w.put(m.act_seconds);
  w.put(m.wait_seconds);
  w.put(std::uint32_t(m.records.size()));
  for (const auto& r : m.records) {
    EMNAV_CHECK(r.behaviour_logp.size() == r.actions.size() && r.rewards.size() == r.actions.size(),
                "encodeTrajectories: a record's lengths differ");
    w.put(r.pool_index);
    w.putString(r.episode_id);
    w.put(std::uint8_t(r.sampled ? 1 : 0));
    w.put(std::uint8_t(r.stopped ? 1 : 0));
    w.put(std::uint32_t(r.actions.size()));
    for (std::size_t t = 0; t < r.actions.size(); ++t) {
      w.put(std::int32_t(r.actions[t]));
      w.put(r.behaviour_logp[t]);
      w.put(r.rewards[t]);
    }
  }
  return w.finish();
}

TrajectoryMessage decodeTrajectories(std::string_view bytes, const std::string& source, bool verify_checksum) {
  Reader in(bytes, source, "EMTJ", "trajectory message", verify_checksum);
  TrajectoryMessage m;
  m.actor = in.get<std::uint32_t>("actor");
  m.policy_version = in.get<std::int64_t>("policy version");
  m.sequence = in.get<std::int64_t>("sequence");
  if (m.policy_version < 0 || m.sequence < 0) in.fail("negative policy version or sequence");
  m.pool_fingerprint = in.get<std::uint64_t>("pool fingerprint");
  m.act_seconds = in.get<float>("act seconds");
  m.wait_seconds = in.get<float>("wait seconds");
  if (!(m.act_seconds >= 0 && m.wait_seconds >= 0 && m.act_seconds < 1e9f && m.wait_seconds < 1e9f))
    in.fail("act or wait seconds out of range");
  const std::size_t n = in.count("records", 18);  // a record's fixed part
  m.records.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto& r = m.records[i];
    const std::string at = "record " + std::to_string(i);
    r.pool_index = in.get<std::uint64_t>("pool index");
    r.episode_id = in.getString("episode id", kMaxName);
    const auto mode = in.get<std::uint8_t>("mode"), stopped = in.get<std::uint8_t>("stopped");
    if (mode > 1) in.fail(at + ": mode " + std::to_string(mode) + " is neither teacher (0) nor sample (1)");
    if (stopped > 1) in.fail(at + ": stopped is " + std::to_string(stopped) + ", not 0 or 1");
    r.sampled = mode == 1, r.stopped = stopped == 1;
    const std::size_t steps = in.count("steps", 12);
    if (steps == 0) in.fail(at + ": no steps");
    r.actions.resize(steps), r.behaviour_logp.resize(steps), r.rewards.resize(steps);
    for (std::size_t t = 0; t < steps; ++t) {
      r.actions[t] = in.get<std::int32_t>("action");
      r.behaviour_logp[t] = in.get<float>("log-probability");
      r.rewards[t] = in.get<float>("reward");
      if (r.actions[t] < 0) in.fail(at + ": action " + std::to_string(r.actions[t]) + " at step " + std::to_string(t));
      // log mu = -inf would make the importance weight infinite: a sampled action had mass.
      if (!std::isfinite(r.rewards[t]) || std::isnan(r.behaviour_logp[t]) || r.behaviour_logp[t] > 1e-4f ||
          (r.sampled && !std::isfinite(r.behaviour_logp[t])))
        in.fail(at + ": step " + std::to_string(t) + " has a reward or log-probability out of range");
    }
  }
  in.end();
  return m;
}

std::string encodeParameters(const ParameterMessage& m) {
  Writer w("EMPM");
  w.put(kVersion);
  w.put(m.policy_version);
  w.put(std::uint32_t(m.tensors.size()));
  for (const auto& t : m.tensors) {
    w.putString(t.name);
    w.put(std::uint32_t(t.shape.size()));
    for (const auto d : t.shape) w.put(d);
    w.putFloats(t.values);
  }
  return w.finish();
}

ParameterMessage decodeParameters(std::string_view bytes, const std::string& source, bool verify_checksum) {
  Reader in(bytes, source, "EMPM", "parameter message", verify_checksum);
  ParameterMessage m;
  m.policy_version = in.get<std::int64_t>("policy version");
  if (m.policy_version < 0) in.fail("negative policy version");
  const std::size_t n = in.count("tensors", 8);
  m.tensors.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto& t = m.tensors[i];
    t.name = in.getString("tensor name", kMaxName);
    const auto rank = in.get<std::uint32_t>("rank");
    if (rank > kMaxRank) in.fail("tensor '" + t.name + "' has rank " + std::to_string(rank));
    std::size_t numel = 1;
    for (std::uint32_t d = 0; d < rank; ++d) {
      const auto dim = in.get<std::int64_t>("dimension");
      if (dim < 0 || std::uint64_t(dim) > kMaxBytes || (dim > 0 && numel > kMaxBytes / std::size_t(dim)))
        in.fail("tensor '" + t.name + "' has dimension " + std::to_string(dim));
      t.shape.push_back(dim);
      numel *= std::size_t(dim);
    }
    t.values = in.getFloats(numel, t.name.c_str());
  }
  in.end();
  return m;
}

std::uint64_t poolFingerprint(const std::vector<std::string>& episode_ids) {
  std::uint64_t h = 1469598103934665603ull;
  for (const auto& id : episode_ids) {
    for (const char c : id) h = (h ^ std::uint8_t(c)) * 1099511628211ull;
    h = (h ^ 0xFFu) * 1099511628211ull;  // separates "ab","c" from "a","bc"
  }
  return h;
}

}  // namespace emnav::agent
