// A mission scenario: the vehicles (role, daemon settings), mission length, outcome parameters and random
// inputs, in the same key=value format as flotillad's config (docs/VERIFY.md lists every key).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/mission_outcome.h"
#include "kb/status.h"

namespace flotilla::verify {

/// One vehicle: its id, role and the daemon keys it sets (before ${input} substitution).
struct VehicleSpec {
  std::string id;
  std::string role = "other";                   ///< vip | photographer | protector | other
  std::map<std::string, std::string> settings;  ///< daemon config keys (defaults.* merged in)
  std::string start_polar;  ///< "REF,BEARING_DEG,DIST_M": start relative to REF's sim.start
};

/// A whole scenario.
struct Scenario {
  std::string path;         ///< where it was read from
  std::string name;         ///< mission.name (default: file name)
  double duration_s = 300;  ///< mission.duration_s, simulated seconds
  double time_scale = 50;   ///< mission.time_scale, simulated seconds per wall second
  bool lockstep = true;     ///< mission.lockstep: one tick gate for the fleet (LockstepGate)
  /// mission.transport: how the fleet gossips on loopback. multicast (one send per exchange, a group of the
  /// mission's own) or unicast (one send per peer, as a fleet without multicast would).
  bool multicast = true;
  std::string domain = "sil";                               ///< mission.domain
  std::vector<VehicleSpec> vehicles;                        ///< in order of first appearance
  std::vector<std::pair<std::string, std::string>> inputs;  ///< input.NAME = spec, in file order
  algorithms::MissionOutcomeParams outcome;  ///< outcome.* (used when a vip and a photographer exist)
  /// mission.protector_count: how many protectors (the first N in file order) a trial launches; may hold
  /// ${input}; empty = all. ${protectors} in any value is the comma-separated ids of those launched.
  std::string protector_count;
  bool derived_inputs =
      false;  ///< mission.derived_inputs: record the paper's derived inputs (derived_inputs.h)
  std::vector<std::string> attribute_inputs;  ///< attribute.inputs: the columns attribution uses (empty: all)
  std::optional<double> paper_failure_rate;   ///< paper.failure_rate: the paper's figure for this condition
  std::optional<double> paper_cv_auc;         ///< paper.cv_auc: the paper's cross-validated AUC (Table II)
  std::string paper_reference;  ///< paper.reference: where in the paper, e.g. "Table I, tight-long"
};

/// The reserved substitution: ${protectors} is the comma-separated ids of a trial's launched protectors.
inline constexpr const char* kProtectorsName = "protectors";

/// Reads `path`, then applies `overrides` ("key=value", e.g. from --set; each one whole setting). Every bad
/// line adds one message "FILE:LINE: key: reason" ("--set: key: reason" for an override) to `errors`; the
/// scenario is usable only if `errors` stays empty.
void load_scenario(const std::string& path, const std::vector<std::string>& overrides, Scenario& out,
                   std::vector<std::string>& errors);

/// Parses scenario text (for tests); `where` names it in messages.
void parse_scenario(const std::string& text, const std::string& where, Scenario& out,
                    std::vector<std::string>& errors);

/// Checks cross-key rules once everything is read: at least one vehicle, known roles, at most one vip and one
/// photographer, start_polar references, every ${NAME} declared as an input.
[[nodiscard]] Status check_scenario(const Scenario& s);

/// Most simulated seconds per wall second (mission.time_scale's upper bound).
inline constexpr double kMaxTimeScale = 1000;

/// In lockstep the pace cannot change a trial's result, so campaigns run as fast as the machine goes: sets
/// time_scale to kMaxTimeScale. Does nothing without lockstep, where the pace matters.
void unpace(Scenario& s);

/// Replaces ${NAME} in `text` with values[NAME]; fails naming the first undefined name.
[[nodiscard]] Status substitute_inputs(const std::string& text,
                                       const std::map<std::string, std::string>& values, std::string& out);

}  // namespace flotilla::verify
