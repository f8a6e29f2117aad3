// NodeMonitor: watches the NodeStatus heartbeats (uavcan.protocol.NodeStatus, id 341) of the nodes a backend
// depends on. A watched node is unusable while it has not been heard for the offline timeout (the DroneCAN
// spec counts a node silent for 3 s as offline), reports health ERROR or CRITICAL, or announces mode OFFLINE.
// Health WARNING is not a problem. Header-only (small, and used by DroneCanPlatform alone).
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

#include "hal/dronecan/node_status.h"

namespace flotilla::hal::dronecan {

/// Last heartbeat of each node id and the set of watched ones. Loop-thread only.
class NodeMonitor {
 public:
  /// @param offline_timeout_us silence after which a watched node counts as offline, microseconds, > 0.
  explicit NodeMonitor(uint64_t offline_timeout_us) : offline_timeout_us_(offline_timeout_us) {}

  /// Starts watching `node_id` (1..127; others are ignored); a node never heard counts its silence from
  /// `now_us`. Watching a node again changes nothing.
  void watch(uint8_t node_id, uint64_t now_us);
  /// True if `node_id` is watched.
  bool watching(uint8_t node_id) const;
  /// Records a NodeStatus from `node_id` (watched or not) received at `now_us`.
  void heard(uint8_t node_id, const NodeStatus& status, uint64_t now_us);
  /// Why watched `node_id` is unusable at `now_us`, e.g. "offline (no NodeStatus for 3.2 s)", "health
  /// ERROR", "health CRITICAL", "mode OFFLINE"; empty if it is fine or not watched.
  std::string problem(uint8_t node_id, uint64_t now_us) const;

 private:
  struct Entry {
    bool watched = false;
    uint64_t since_us = 0;             // silence counts from here until first heard
    std::optional<uint64_t> heard_us;  // last NodeStatus
    NodeStatus last;
  };
  uint64_t offline_timeout_us_;
  std::array<Entry, 128> nodes_{};
};

inline void NodeMonitor::watch(uint8_t node_id, uint64_t now_us) {
  if (node_id < 1 || node_id >= nodes_.size()) return;
  Entry& e = nodes_[node_id];
  if (e.watched) return;
  e.watched = true;
  e.since_us = now_us;
}

inline bool NodeMonitor::watching(uint8_t node_id) const {
  return node_id < nodes_.size() && nodes_[node_id].watched;
}

inline void NodeMonitor::heard(uint8_t node_id, const NodeStatus& status, uint64_t now_us) {
  if (node_id < 1 || node_id >= nodes_.size()) return;
  nodes_[node_id].heard_us = now_us;
  nodes_[node_id].last = status;
}

inline std::string NodeMonitor::problem(uint8_t node_id, uint64_t now_us) const {
  if (!watching(node_id)) return {};
  const Entry& e = nodes_[node_id];
  const uint64_t from_us = e.heard_us.value_or(e.since_us);
  const uint64_t silent_us = now_us > from_us ? now_us - from_us : 0;
  if (silent_us > offline_timeout_us_) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "offline (no NodeStatus for %.1f s)",
                  static_cast<double>(silent_us) * 1e-6);
    return buf;
  }
  if (!e.heard_us) return {};
  if (e.last.health == NodeStatus::kHealthError) return "health ERROR";
  if (e.last.health == NodeStatus::kHealthCritical) return "health CRITICAL";
  if (e.last.mode == NodeStatus::kModeOffline) return "mode OFFLINE";
  return {};
}

}  // namespace flotilla::hal::dronecan
