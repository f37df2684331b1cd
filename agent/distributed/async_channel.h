// The asynchronous actor-learner's transport (issue #20): a TCPStore (c10d) that the learner,
// rank 0, hosts at MASTER_ADDR:MASTER_PORT, used as one queue per actor and a board for the
// parameters. No collective: an actor that dies only stops writing its queue, so the learner
// goes on with the others, and a restarted actor (the same rank) continues its queue. Actors
// reconnect when the learner restarts. Keys, under "emnav/async/":
//   traj/<a>/<n>    actor a's n-th trajectory message; traj/<a>/count  messages it wrote
//   traj/<a>/taken  messages the learner has read (the actor's back-pressure)
//   params/<v>      the parameter message of version v (the last 3 kept); params/latest  v
//   params/first    the version this learner process published first (its resumed iteration)
//   alive/<a>       bumped by actor a about once a second; bye/<a> when it leaves
//   done            the learner has finished
// Bytes are training_messages.h's; this layer does not look inside them.
#pragma once

#include "agent/formats/job_environment.h"

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace emnav::agent {

class LearnerChannel {
 public:
  // Starts the store (emnav::Error when the port is taken).
  LearnerChannel(const JobEnvironment& env, std::chrono::seconds timeout);
  ~LearnerChannel();
  LearnerChannel(const LearnerChannel&) = delete;
  LearnerChannel& operator=(const LearnerChannel&) = delete;

  int actors() const { return actors_; }  // ranks 1..actors()
  void publish(std::int64_t version, const std::string& message);
  // Actor a's next message, if one is waiting.
  std::optional<std::string> take(int actor);
  // Seconds since actor a was last heard from (its heartbeat or a message); < 0: never.
  double silentFor(int actor);
  // Tells the actors to stop, and waits (up to 10 s) for those heard from in the last 30 s
  // to leave, so that none finds the store gone.
  void finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int actors_ = 0;
};

class ActorChannel {
 public:
  // Connects to the learner's store, waiting for it up to `timeout`.
  ActorChannel(const JobEnvironment& env, std::chrono::seconds timeout);
  ~ActorChannel();
  ActorChannel(const ActorChannel&) = delete;
  ActorChannel& operator=(const ActorChannel&) = delete;

  // The parameter message of version `exact`, or (exact < 0) the newest if it is not `have`
  // (have < 0: waits for one; an older one comes from a learner that restarted). Waits; nullopt when there is nothing
  // newer (have >= 0) or the learner has finished (then finished() is true).
  std::optional<std::string> parameters(std::int64_t have, std::int64_t exact = -1);
  // The version the learner published first (waits for it; -1 when the learner has finished).
  std::int64_t firstVersion();
  // Appends to this actor's queue, first waiting while max_queue messages wait unread; false
  // (nothing sent) when the learner has finished.
  bool send(const std::string& message, int max_queue);
  // The number of this actor's queue's next message.
  std::int64_t nextSequence();
  bool finished() const { return finished_; }
  // Says goodbye (the learner waits for it at its end).
  void leave();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  bool finished_ = false;
};

}  // namespace emnav::agent
