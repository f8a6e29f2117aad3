#include "daemon/algorithm_selector.h"

#include "algorithms/algorithm_factory.h"
#include "daemon/key_value_text.h"
#include "daemon/log.h"
#include "kb/value_text.h"

namespace flotilla::daemon {

AlgorithmSelector::AlgorithmSelector(kb::KnowledgeBase& kb, const std::string& agent_id)
    : kb_(kb),
      agent_key_("agent." + agent_id + ".algorithm"),
      error_(kb.handle(agent_key_ + ".error")),
      active_(kb.handle(agent_key_ + ".active")) {}

void AlgorithmSelector::install(std::unique_ptr<algorithms::Algorithm> algorithm) {
  current_ = std::move(algorithm);
  kb_.set(active_, kb::Value(std::string(current_->name())));
  // Requests already in the KB (e.g. from a snapshot) are history, not new requests.
  if (auto r = kb_.get_record(agent_key_)) seen_agent_ = r->version;
  if (auto r = kb_.get_record("swarm.algorithm")) seen_swarm_ = r->version;
}

algorithms::AlgorithmArgs AlgorithmSelector::args_from_kb(const kb::KnowledgeBase& kb,
                                                          const std::string& prefix) {
  algorithms::AlgorithmArgs args;
  for (const kb::Record& r : kb.records(prefix)) {
    const std::string name = r.key.substr(prefix.size());
    if (const auto* s = std::get_if<std::string>(&r.value)) {
      if (!s->empty()) args.emplace(name, *s);
    } else {
      args.emplace(name, kb::format_value(r.value));
    }
  }
  return args;
}

void AlgorithmSelector::poll() {
  auto agent = kb_.get_record(agent_key_);
  auto swarm = kb_.get_record("swarm.algorithm");
  const bool agent_new = agent && agent->version != seen_agent_;
  const bool swarm_new = swarm && swarm->version != seen_swarm_;
  if (!agent_new && !swarm_new) return;
  if (agent) seen_agent_ = agent->version;
  if (swarm) seen_swarm_ = swarm->version;

  // The agent's own key wins whenever it is set; a new swarm request does not override it.
  const kb::Record& chosen = agent ? *agent : *swarm;
  if (!agent_new && agent) return;  // only the swarm key changed, but this agent has its own choice
  const auto* name = std::get_if<std::string>(&chosen.value);
  std::string reason;
  if (name == nullptr) {
    reason = chosen.key + ": must be a string naming an algorithm";
  } else {
    std::unique_ptr<algorithms::Algorithm> next;
    Status s = algorithms::make_algorithm(*name, args_from_kb(kb_, chosen.key + ".args."), next);
    if (s.ok()) {
      log_info("algorithm: switched from " + std::string(current_->name()) + " to " + printable(*name) +
               " (" + chosen.key + ")");
      current_ = std::move(next);
      kb_.set(active_, kb::Value(*name));
      kb_.set(error_, kb::Value(std::string()));
      if (agent_new) report(chosen.version, true, "");
      return;
    }
    reason = s.message();
  }
  // The fleet (or an operator) asked for something this agent cannot run: say so where people look.
  log_warn("algorithm: switch refused, " + std::string(current_->name()) +
           " keeps running: " + printable(reason));
  kb_.set(error_, kb::Value(reason));
  if (agent_new) report(chosen.version, false, reason);
}

void AlgorithmSelector::report(const kb::Version& request, bool switched, const std::string& reason) {
  {
    std::lock_guard<std::mutex> guard(outcome_mutex_);
    outcome_ = Outcome{request, switched, reason};
  }
  outcome_changed_.notify_all();
}

std::optional<AlgorithmSelector::Outcome> AlgorithmSelector::await(kb::Version request,
                                                                   std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(outcome_mutex_);
  if (!outcome_changed_.wait_for(lock, timeout, [&] { return outcome_ && outcome_->request >= request; }))
    return std::nullopt;
  return outcome_;
}

}  // namespace flotilla::daemon
