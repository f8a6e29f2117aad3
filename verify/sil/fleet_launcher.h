// Runs one mission: one flotillad process per vehicle on loopback ports allocated without collisions, a
// monitor of their truth pipes, a start handshake (every daemon initialised, then one epoch for tick 0
// through loop.epoch_fd), readiness through the systemd notify protocol, a clean stop after
// mission.duration_s simulated seconds, and no orphans (children die with the launcher: PR_SET_PDEATHSIG).
#pragma once

#include <atomic>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/mission_outcome.h"
#include "verify/sil/scenario.h"
#include "verify/sil/trial_setup.h"

namespace flotilla::verify {

/// How to run.
struct LaunchOptions {
  std::string flotillad;                         ///< path of the flotillad binary
  std::string out_dir;                           ///< per-vehicle folders, logs, configs, recordings
  bool record = true;                            ///< per-tick pose and delta recording (record.dir)
  double wall_timeout_s = 0;                     ///< 0 = 3 x duration / time_scale + 20 s
  const std::atomic<bool>* interrupt = nullptr;  ///< set (e.g. by SIGINT) to stop early
};

/// What happened to one vehicle.
struct VehicleResult {
  std::string id, role;
  int exit_code = -1;    ///< of flotillad (128 + signal if killed)
  bool crashed = false;  ///< exited before it was told to stop, or failed to start
  uint64_t ticks = 0, overruns = 0;
  uint64_t lockstep_incomplete = 0;  ///< ticks that went on without all of the previous tick's gossip
  bool knows_everyone = false;       ///< its KB held every other vehicle's location before the stop
};

/// What happened to the mission.
struct MissionResult {
  bool ok = false;         ///< ran to the end with no crash
  std::string error;       ///< why not
  double sim_seconds = 0;  ///< simulated time reached (min over vehicles)
  double wall_seconds = 0;
  std::vector<VehicleResult> vehicles;
  /// When a vip and a photographer exist and the mission ran to its end (ok); never for a cut-short mission.
  std::optional<algorithms::MissionOutcome> outcome;
  uint64_t ticks = 0, overruns = 0;             ///< summed over vehicles
  std::map<std::string, size_t> truth_samples;  ///< truth samples the monitor received, per vehicle id
  /// truth_digest() of every truth sample received: in lockstep the same binaries, scenario, seed and trial
  /// give the same digest (docs/VERIFY.md, "Deterministic trials").
  std::string digest;
};

/// Checks what run_mission() would find only when a daemon starts: each vehicle's settings as flotillad
/// checks them (daemon/startup_check.h: hal, algorithm, addresses; "vehicle ID: key: reason") and, in
/// lockstep, one loop.hz for the fleet. Empty when all is well.
std::vector<std::string> check_fleet_config(const Scenario& scenario,
                                            const std::vector<ResolvedVehicle>& vehicles);

/// Runs `vehicles` (resolved from `scenario`) to completion. Returns an error only for a launcher problem
/// (cannot write out_dir, cannot bind); vehicle crashes and timeouts are reported in `result`.
[[nodiscard]] Status run_mission(const Scenario& scenario, const std::vector<ResolvedVehicle>& vehicles,
                                 const LaunchOptions& options, MissionResult& result);

}  // namespace flotilla::verify
