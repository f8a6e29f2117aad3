// Chooses the running algorithm from knowledge: agent.{id}.algorithm (this agent; wins) or swarm.algorithm
// (everyone), with arguments under the chosen key's ".args." prefix. A bad request is refused with a reason
// in agent.{id}.algorithm.error and the old algorithm keeps running (GAMS would leave the agent with none).
#pragma once

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "algorithms/algorithm.h"
#include "kb/knowledge_base.h"

namespace flotilla::daemon {

class AlgorithmSelector {
 public:
  /// Watches the keys of `agent_id` in `kb`.
  AlgorithmSelector(kb::KnowledgeBase& kb, const std::string& agent_id);

  /// Installs the start algorithm (from the config) and publishes agent.{id}.algorithm.active.
  void install(std::unique_ptr<algorithms::Algorithm> algorithm);

  /// Called at the start of every tick: if a selector key has a new version, builds the requested algorithm
  /// and switches to it, or writes the reason to agent.{id}.algorithm.error and keeps the current one.
  void poll();

  /// The running algorithm (never null after install()).
  algorithms::Algorithm& current() { return *current_; }

  /// Reads the arguments stored under `prefix` (e.g. "swarm.algorithm.args.") as text. An argument whose
  /// value is the empty string is absent (that is how a switch clears the previous one's arguments).
  static algorithms::AlgorithmArgs args_from_kb(const kb::KnowledgeBase& kb, const std::string& prefix);

  /// What poll() did with one version of agent.{id}.algorithm.
  struct Outcome {
    kb::Version request;    ///< the version of agent.{id}.algorithm it acted on
    bool switched = false;  ///< the requested algorithm runs now
    std::string reason;     ///< why not (as written to agent.{id}.algorithm.error)
  };
  /// Waits up to `timeout` until poll() (the loop thread) has acted on agent.{id}.algorithm at version
  /// `request` or a later one, and returns what it did; nullopt on timeout. Thread-safe (the shell thread).
  std::optional<Outcome> await(kb::Version request, std::chrono::milliseconds timeout) const;

 private:
  kb::KnowledgeBase& kb_;
  std::string agent_key_;  // agent.{id}.algorithm
  kb::KnowledgeBase::Handle error_, active_;
  kb::Version seen_agent_, seen_swarm_;
  std::unique_ptr<algorithms::Algorithm> current_;

  void report(const kb::Version& request, bool switched, const std::string& reason);
  mutable std::mutex outcome_mutex_;
  mutable std::condition_variable outcome_changed_;
  std::optional<Outcome> outcome_;  // the last agent.{id}.algorithm request acted on; guarded by the mutex
};

}  // namespace flotilla::daemon
