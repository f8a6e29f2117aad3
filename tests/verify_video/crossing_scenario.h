// Test fixture: a recording with known coverage. The VIP sits at (0,0), the photographer at (12,0); protector
// "cross" moves along x = 6 from y = -8 to y = +8 at constant speed, so the line of sight is blocked at
// radius r while |y| <= r: for r = 4 exactly half of the run. Protector "idle" waits at (3,7) and never
// blocks (r <= 5); an "other" boat cruises far away and must not steal an identity.
#pragma once

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

#include "verify/video/recording.h"

namespace flotilla::video::testing {

/// The crossing scenario over `duration_s` sampled every `tick_s`, "cross" starting `phase_m` further on
/// (with 0 some frames are at exact tangency, where the smallest position error flips the frame).
inline Recording crossing_recording(double duration_s = 16.0, double tick_s = 0.1, double phase_m = 0.0) {
  Recording r;
  r.agents = {AgentTrack{"v1", Role::kVip, {}}, AgentTrack{"ph", Role::kPhotographer, {}},
              AgentTrack{"cross", Role::kProtector, {}}, AgentTrack{"idle", Role::kProtector, {}},
              AgentTrack{"stranger", Role::kOther, {}}};
  const int ticks = static_cast<int>(std::lround(duration_s / tick_s));
  const double speed = 16.0 / duration_s;
  for (int k = 0; k <= ticks; ++k) {
    const double t = k * tick_s;
    auto add = [t](AgentTrack& track, double x, double y, double heading, double v) {
      PoseSample s;
      s.t_s = t;
      s.true_m = s.est_m = {x, y};
      s.true_heading_rad = s.est_heading_rad = heading;
      s.speed_mps = v;
      track.samples.push_back(s);
    };
    add(r.agents[0], 0.0, 0.0, 0.3, 0.0);
    add(r.agents[1], 12.0, 0.0, std::numbers::pi, 0.0);
    add(r.agents[2], 6.0, -8.0 + phase_m + speed * t, std::numbers::pi / 2, speed);
    add(r.agents[3], 3.0, 7.0, 1.0, 0.0);
    add(r.agents[4], -2.0 + 0.5 * t, -9.0, 0.0, 0.5);
  }
  r.start_s = 0.0;
  r.end_s = ticks * tick_s;
  return r;
}

/// Writes `recording` as `dir`/poses.csv in the SIL launcher's format.
inline void write_poses_csv(const std::string& dir, const Recording& recording) {
  std::ofstream out(dir + "/poses.csv");
  out << "t_s,agent,role,true_x_m,true_y_m,true_heading_rad,est_x_m,est_y_m,est_heading_rad,speed_mps\n";
  const size_t n = recording.agents.front().samples.size();
  for (size_t k = 0; k < n; ++k) {
    for (const auto& a : recording.agents) {
      const PoseSample& s = a.samples[k];
      out << s.t_s << ',' << a.agent << ',' << role_name(a.role) << ',' << s.true_m.x << ',' << s.true_m.y
          << ',' << s.true_heading_rad << ',' << s.est_m.x << ',' << s.est_m.y << ',' << s.est_heading_rad
          << ',' << s.speed_mps << '\n';
    }
  }
}

}  // namespace flotilla::video::testing
