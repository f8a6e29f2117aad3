#include "verify/video/identity_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "algorithms/hungarian.h"

namespace flotilla::video {
namespace {

constexpr double kInfeasible = 1e9;
// The assignment solver (algorithms/hungarian.h, shared with the formations) takes integer costs: pixels
// are counted in thousandths, so kInfeasible is 1e12, within its 1e13 bound.
constexpr double kCostUnitsPerPixel = 1000.0;
constexpr int kMaxSlotsPerBlob = 4;
constexpr int kLloydIterations = 4;
constexpr double kAxisHalfLength = 0.25;         // of the boat length: half a hull's centre line
constexpr double kMinAxisSpeedPxPerFrame = 0.3;  // slower, a boat's heading is not known from its motion

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  return v[mid];
}

double dist(Point2 a, Point2 b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

bool contains(const Blob& blob, Point2 p) {
  const int x = static_cast<int>(std::floor(p.x)) - blob.bbox_px.x;
  const int y = static_cast<int>(std::floor(p.y)) - blob.bbox_px.y;
  return x >= 0 && y >= 0 && x < blob.mask.cols && y < blob.mask.rows && blob.mask.at<uint8_t>(y, x) != 0;
}

}  // namespace

double distance_to_blob(Point2 p, const Blob& blob) {
  if (contains(blob, p)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (int y = 0; y < blob.mask.rows; ++y) {
    const uint8_t* row = blob.mask.ptr<uint8_t>(y);
    for (int x = 0; x < blob.mask.cols; ++x) {
      if (row[x] == 0) continue;
      const double dx = blob.bbox_px.x + x + 0.5 - p.x;
      const double dy = blob.bbox_px.y + y + 0.5 - p.y;
      best = std::min(best, dx * dx + dy * dy);
    }
  }
  return std::sqrt(best);
}

Status IdentityTracker::start(const std::vector<VehicleLabel>& labels, const std::vector<Blob>& blobs,
                              int frame) {
  tracks_.clear();
  const std::string on_frame = frame == 0 ? "the first frame" : "frame " + std::to_string(frame);
  if (blobs.empty()) return Status::error("--labels: no boats found on " + on_frame);
  std::vector<int> owners(blobs.size(), 0);
  std::vector<size_t> chosen;
  for (const auto& label : labels) {
    size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < blobs.size(); ++j) {
      const double d = contains(blobs[j], label.seed_px) ? 0.0 : dist(label.seed_px, blobs[j].centroid_px);
      if (d < best_d) {
        best_d = d;
        best = j;
      }
    }
    if (best_d > 3.0 * blobs[best].long_axis_px) {
      return Status::error("--labels: no boat near " + label.name + "@" + std::to_string(label.seed_px.x) +
                           "," + std::to_string(label.seed_px.y) + " on " + on_frame);
    }
    chosen.push_back(best);
    ++owners[best];
  }
  std::vector<double> areas;
  std::vector<double> lengths;
  for (size_t j = 0; j < blobs.size(); ++j) {
    if (owners[j] == 1 && !blobs[j].touches_border) {
      areas.push_back(blobs[j].area_px);
      lengths.push_back(blobs[j].long_axis_px);
    }
  }
  if (areas.empty()) {  // every labelled boat touches another: share the area out
    for (size_t j = 0; j < blobs.size(); ++j) {
      if (owners[j] > 0) areas.push_back(blobs[j].area_px / owners[j]);
      if (owners[j] > 0) lengths.push_back(blobs[j].long_axis_px / std::sqrt(static_cast<double>(owners[j])));
    }
  }
  single_area_px_ = median(areas);
  boat_length_px_ = median(lengths);
  // Initial positions: a shared blob is split between its labels, seeded at the label pixels.
  for (size_t i = 0; i < labels.size(); ++i) {
    Track t;
    t.name = labels[i].name;
    t.position_px = blobs[chosen[i]].centroid_px;
    t.merged = owners[chosen[i]] > 1;
    tracks_.push_back(t);
  }
  for (size_t j = 0; j < blobs.size(); ++j) {
    if (owners[j] < 2) continue;
    std::vector<size_t> sharing;
    for (size_t i = 0; i < labels.size(); ++i) {
      if (chosen[i] == j) {
        sharing.push_back(i);
        tracks_[i].position_px = labels[i].seed_px;
      }
    }
    std::vector<Point2> split;
    split_shared_blob(blobs[j], sharing, split);
    for (size_t k = 0; k < sharing.size(); ++k) tracks_[sharing[k]].position_px = split[k];
  }
  blob_owners_ = owners;
  return Status();
}

void IdentityTracker::split_shared_blob(const Blob& blob, const std::vector<size_t>& owners,
                                        std::vector<Point2>& out) const {
  out.clear();
  std::vector<Point2> axes;
  for (size_t i : owners) {
    out.push_back(tracks_[i].position_px);
    // A moving boat points along its velocity: its pixels are nearest its centre line, not its centre (two
    // boats passing side by side are split along their length, not across it).
    const Point2 v = tracks_[i].velocity_px_per_frame;
    const double speed = std::hypot(v.x, v.y);
    const double half = speed > kMinAxisSpeedPxPerFrame ? kAxisHalfLength * boat_length_px_ / speed : 0.0;
    axes.push_back({v.x * half, v.y * half});
  }
  split_blob(blob, out, axes);
}

namespace {

/// Distance from `p` to the segment centre +- `axis`.
double dist_to_axis(Point2 p, Point2 centre, Point2 axis) {
  const double a2 = axis.x * axis.x + axis.y * axis.y;
  if (a2 <= 0.0) return dist(p, centre);
  const double t = std::clamp(((p.x - centre.x) * axis.x + (p.y - centre.y) * axis.y) / a2, -1.0, 1.0);
  return dist(p, {centre.x + t * axis.x, centre.y + t * axis.y});
}

}  // namespace

void split_blob(const Blob& blob, std::vector<Point2>& centres, const std::vector<Point2>& axes) {
  const auto axis = [&axes](size_t k) { return k < axes.size() ? axes[k] : Point2{}; };
  std::vector<Point2> sums(centres.size());
  std::vector<double> counts(centres.size());
  for (int iteration = 0; iteration < kLloydIterations; ++iteration) {
    std::fill(sums.begin(), sums.end(), Point2{});
    std::fill(counts.begin(), counts.end(), 0.0);
    for (int y = 0; y < blob.mask.rows; ++y) {
      const uint8_t* row = blob.mask.ptr<uint8_t>(y);
      for (int x = 0; x < blob.mask.cols; ++x) {
        if (row[x] == 0) continue;
        const Point2 p{blob.bbox_px.x + x + 0.5, blob.bbox_px.y + y + 0.5};
        size_t nearest = 0;
        for (size_t k = 1; k < centres.size(); ++k) {
          if (dist_to_axis(p, centres[k], axis(k)) < dist_to_axis(p, centres[nearest], axis(nearest)))
            nearest = k;
        }
        sums[nearest].x += p.x;
        sums[nearest].y += p.y;
        counts[nearest] += 1.0;
      }
    }
    for (size_t k = 0; k < centres.size(); ++k) {
      if (counts[k] > 0.0) centres[k] = {sums[k].x / counts[k], sums[k].y / counts[k]};
    }
  }
}

Point2 own_part_of_blob(const Blob& blob, Point2 predicted_px, int parts) {
  // Seeds: the prediction, then each time the blob pixel farthest from every seed so far.
  std::vector<Point2> centres{predicted_px};
  while (static_cast<int>(centres.size()) < parts) {
    Point2 farthest = centres.front();
    double best = -1.0;
    for (int y = 0; y < blob.mask.rows; ++y) {
      const uint8_t* row = blob.mask.ptr<uint8_t>(y);
      for (int x = 0; x < blob.mask.cols; ++x) {
        if (row[x] == 0) continue;
        const Point2 p{blob.bbox_px.x + x + 0.5, blob.bbox_px.y + y + 0.5};
        double d = std::numeric_limits<double>::infinity();
        for (const Point2& c : centres) d = std::min(d, dist(p, c));
        if (d > best) {
          best = d;
          farthest = p;
        }
      }
    }
    centres.push_back(farthest);
  }
  split_blob(blob, centres);
  return centres.front();
}

void IdentityTracker::update(const std::vector<Blob>& blobs, const std::vector<IdentityFix>& fixes) {
  const size_t n = tracks_.size();
  std::vector<Point2> predicted(n);
  for (size_t i = 0; i < n; ++i) {
    const Track& t = tracks_[i];
    const Point2 base = t.reckoning ? t.reckoned_px : t.position_px;
    predicted[i] = {base.x + t.velocity_px_per_frame.x, base.y + t.velocity_px_per_frame.y};
  }
  // Fixes first: each fixed track owns its blob and takes one of its slots.
  std::vector<std::optional<IdentityFix>> fix(n);
  std::vector<int> fixed_on(blobs.size(), 0);
  for (const IdentityFix& f : fixes) {
    if (f.track >= n || f.blob >= blobs.size() || fix[f.track]) continue;
    fix[f.track] = f;
    ++fixed_on[f.blob];
  }
  // Columns: each blob offers as many slots as boats it can hold (less those fixed on it), plus one occlusion
  // slot.
  std::vector<size_t> slot_blob;
  std::vector<bool> slot_occlusion;
  std::vector<int> area_slots(blobs.size(), 1);
  for (size_t j = 0; j < blobs.size(); ++j) {
    if (single_area_px_ > 0.0 && !blobs[j].touches_border) {
      area_slots[j] =
          std::clamp(static_cast<int>(std::lround(blobs[j].area_px / single_area_px_)), 1, kMaxSlotsPerBlob);
    }
    for (int s = fixed_on[j]; s < area_slots[j]; ++s) {
      slot_blob.push_back(j);
      slot_occlusion.push_back(false);
    }
    slot_blob.push_back(j);
    slot_occlusion.push_back(true);
  }
  std::vector<std::vector<double>> cost(n, std::vector<double>(slot_blob.size(), kInfeasible));
  const double length = std::max(boat_length_px_, 4.0);
  const double gate = options_.gate_boat_lengths * length;
  std::vector<double> blob_distance(blobs.size());
  std::vector<double> pixel_distance(blobs.size());
  for (size_t i = 0; i < n; ++i) {
    if (fix[i]) continue;
    const double track_gate = tracks_[i].lost ? gate * options_.lost_gate_factor : gate;
    for (size_t j = 0; j < blobs.size(); ++j) {
      const double to_centroid = dist(predicted[i], blobs[j].centroid_px);
      pixel_distance[j] = to_centroid > track_gate + blobs[j].long_axis_px
                              ? kInfeasible
                              : distance_to_blob(predicted[i], blobs[j]);
      blob_distance[j] =
          pixel_distance[j] >= kInfeasible ? kInfeasible : pixel_distance[j] + 0.25 * to_centroid;
    }
    for (size_t s = 0; s < slot_blob.size(); ++s) {
      const size_t j = slot_blob[s];
      const double c = blob_distance[j];
      if (c > track_gate) continue;
      if (!slot_occlusion[s]) {
        cost[i][s] = c;
      } else if (pixel_distance[j] <= options_.occlusion_reach_boat_lengths * length) {
        cost[i][s] = c + options_.occlusion_penalty_boat_lengths * length;
      }
    }
  }
  algorithms::AssignmentCosts costs{n, slot_blob.size(), {}};
  costs.cost.reserve(n * slot_blob.size());
  for (const auto& row : cost) {
    for (double c : row) costs.cost.push_back(std::llround(std::min(c, kInfeasible) * kCostUnitsPerPixel));
  }
  const auto solved = algorithms::solve_assignment(costs);
  const std::vector<int> assignment = solved.ok() ? solved.value().col_of_row : std::vector<int>(n, -1);
  std::vector<std::vector<size_t>> owners(blobs.size());
  for (size_t i = 0; i < n; ++i) {
    if (fix[i]) {
      owners[fix[i]->blob].push_back(i);
      continue;
    }
    const int s = assignment[i];
    if (s >= 0 && cost[i][static_cast<size_t>(s)] < kInfeasible)
      owners[slot_blob[static_cast<size_t>(s)]].push_back(i);
  }
  std::vector<Point2> measured(n);
  std::vector<bool> seen(n, false);
  std::vector<bool> shared(n, false);
  std::vector<bool> reckon(n, false);
  blob_owners_.assign(blobs.size(), 0);
  for (size_t j = 0; j < blobs.size(); ++j) {
    blob_owners_[j] = static_cast<int>(owners[j].size());
    if (owners[j].empty()) continue;
    if (owners[j].size() == 1) {
      const size_t i = owners[j][0];
      // A track alone on a blob of several boats' area (an unlabelled boat, or on light hulls a glint,
      // touching it) sits at its marker, or else at its own part of the blob.
      if (area_slots[j] == 1) {
        measured[i] = blobs[j].centroid_px;
      } else {
        measured[i] = fix[i] ? fix[i]->position_px : own_part_of_blob(blobs[j], predicted[i], area_slots[j]);
      }
      seen[i] = true;
      const Blob& b = blobs[j];
      if (!b.touches_border && b.area_px > 0.6 * single_area_px_ && b.area_px < 1.5 * single_area_px_) {
        single_area_px_ = 0.95 * single_area_px_ + 0.05 * b.area_px;
        boat_length_px_ = 0.95 * boat_length_px_ + 0.05 * b.long_axis_px;
      }
      continue;
    }
    // Seed the split at the markers and predictions; fixed tracks keep their marker position.
    std::vector<Point2> saved;
    for (size_t i : owners[j]) {
      saved.push_back(tracks_[i].position_px);
      tracks_[i].position_px = fix[i] ? fix[i]->position_px : predicted[i];
    }
    std::vector<Point2> split;
    split_shared_blob(blobs[j], owners[j], split);
    for (size_t k = 0; k < owners[j].size(); ++k) {
      const size_t i = owners[j][k];
      tracks_[i].position_px = saved[k];
      measured[i] = fix[i] ? fix[i]->position_px : split[k];
      seen[i] = true;
      shared[i] = true;
      // Dead-reckon only boats that overlap (the blob looks like fewer boats than share it: touching side by
      // side, k-means splits them well, and boats that stop there must not sail on), and only while the next
      // step stays on the blob (they did not stop or turn).
      const Point2 v = tracks_[i].velocity_px_per_frame;
      const Point2 next{predicted[i].x + v.x, predicted[i].y + v.y};
      reckon[i] = !fix[i] && area_slots[j] < static_cast<int>(owners[j].size()) &&
                  distance_to_blob(next, blobs[j]) <= options_.occlusion_reach_boat_lengths * length;
    }
  }
  for (size_t i = 0; i < n; ++i) {
    Track& t = tracks_[i];
    const bool fixed_before = t.fixed;
    t.merged_before = t.merged;
    t.merged = shared[i];
    t.fixed = fix[i].has_value();
    t.reckoning = reckon[i];
    t.reckoned_px = predicted[i];
    if (!seen[i]) {
      t.position_px = predicted[i];
      ++t.missed_frames;
      if (t.missed_frames > options_.max_coast_frames) {
        t.lost = true;
        t.velocity_px_per_frame = {0.0, 0.0};
      }
      continue;
    }
    // Velocity from consecutive clean measurements only (a single blob, or a marker); merged splits and
    // re-acquisitions after a dropout are too noisy to steer by.
    const bool clean = !shared[i] || t.fixed;
    const bool clean_before = !t.merged_before || fixed_before;
    if (clean && clean_before && t.missed_frames == 0) {
      const double a = options_.velocity_gain;
      t.velocity_px_per_frame = {(1 - a) * t.velocity_px_per_frame.x + a * (measured[i].x - t.position_px.x),
                                 (1 - a) * t.velocity_px_per_frame.y + a * (measured[i].y - t.position_px.y)};
    }
    t.position_px = measured[i];
    t.missed_frames = 0;
    t.lost = false;
  }
}

}  // namespace flotilla::video
