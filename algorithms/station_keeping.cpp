#include "algorithms/station_keeping.h"

#include <algorithm>

namespace flotilla::algorithms {

bool StationKeeping::should_return(double now_s, const Eigen::Vector2d& own_m,
                                   const Eigen::Vector2d& point_m) {
  if (!average_m_ || !own_m.allFinite() || !average_m_->allFinite()) {
    average_m_ = own_m;
  } else {
    const double dt = std::max(0.0, now_s - last_s_);
    *average_m_ += dt / (dt + std::max(smoothing_s_, 1e-3)) * (own_m - *average_m_);
  }
  last_s_ = now_s;
  const double off = (*average_m_ - point_m).norm();
  if (returning_) {
    if (off <= tolerance_m_) returning_ = false;
  } else if (off > std::max(drift_m_, tolerance_m_)) {
    returning_ = true;
  }
  return returning_;
}

}  // namespace flotilla::algorithms
