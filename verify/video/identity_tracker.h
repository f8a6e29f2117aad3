// Keeps the identities given by --labels on the first frame through the rest of a video.
//
// Each frame: predict every track with constant velocity; build a cost matrix of tracks x blob slots, where a
// blob of about k single-boat areas offers k slots (touching boats merge into one blob); cost = distance from
// the prediction to the blob's pixels plus a quarter of the distance to its centroid, infinite past the gate;
// solve it with the Hungarian algorithm. A blob shared by k tracks is split by a few k-means (Lloyd) steps on
// its pixels seeded at the predictions. While boats overlap (the blob has fewer area slots than tracks on
// it), a track's prediction is dead-reckoned at the velocity it had before the merge (not taken from the
// split, which lags behind boats that cross inside the blob) for as long as the next step stays on the blob;
// so when the blob splits, the tracks are re-assigned by where constant velocity puts them. Boats merely
// touching side by side keep the split. A track without a blob coasts on its prediction (a dropout); after
// `max_coast_frames` it is marked lost, stops moving and searches with a wider gate. Besides its area slots
// every blob offers one occlusion slot, at a penalty, to a track predicted on it: a boat hidden under another
// stays with the pair instead of coasting away.
//
// Identity fixes (colour markers, see marker_palette.h) override the distances: a track read off a blob takes
// that blob whatever its prediction, lost or not, and in a shared blob sits at its marker; only the tracks
// without a fix are assigned by distance. So identities come back after any merge or dropout.
#pragma once

#include <string>
#include <vector>

#include "kb/status.h"
#include "verify/video/boat_segmenter.h"
#include "verify/video/geometry.h"
#include "verify/video/option_values.h"

namespace flotilla::video {

/// One identity's state after the latest frame.
struct Track {
  std::string name;
  Point2 position_px;
  Point2 velocity_px_per_frame;
  int missed_frames = 0;       ///< consecutive frames without a blob (0 = seen this frame)
  bool merged = false;         ///< shared its blob with another track this frame
  bool lost = false;           ///< missed more than max_coast_frames
  bool merged_before = false;  ///< `merged` of the previous frame
  bool fixed = false;          ///< identified by an IdentityFix this frame
  bool reckoning = false;  ///< merged, and `reckoned_px` (not `position_px`) is the base of the prediction
  Point2 reckoned_px;      ///< dead-reckoned position while merged
};

/// An identity read off the picture, e.g. a colour marker: track `track` is on blob `blob`, at `position_px`.
struct IdentityFix {
  size_t track = 0;
  size_t blob = 0;
  Point2 position_px;
};

/// Tracker settings.
struct TrackerOptions {
  double gate_boat_lengths = 1.5;  ///< a blob farther than this (in boat lengths) from a prediction is not it
  double lost_gate_factor = 3.0;   ///< wider gate for lost tracks
  int max_coast_frames = 20;       ///< dropouts longer than this mark the track lost
  double velocity_gain = 0.5;      ///< weight of the newest velocity measurement
  double occlusion_reach_boat_lengths = 0.25;   ///< occlusion slot: prediction at most this far off the blob
  double occlusion_penalty_boat_lengths = 0.5;  ///< its extra cost, so that real slots go first
};

/// Frame-to-frame identity tracker (see the file comment for the algorithm).
class IdentityTracker {
 public:
  explicit IdentityTracker(TrackerOptions options = {}) : options_(options) {}

  /// Seeds one track per label on the labels frame's `blobs` (frame number `frame`, for messages): each label
  /// takes the blob containing its seed pixel, else the blob with the nearest centroid. Two labels may share
  /// a blob (boats touching). Fails naming the label if no blob lies within 3 blob lengths of it, or if
  /// `blobs` is empty.
  [[nodiscard]] Status start(const std::vector<VehicleLabel>& labels, const std::vector<Blob>& blobs,
                             int frame = 0);

  /// Advances every track by one frame using that frame's `blobs` and the identities read off them: a fix
  /// naming a track or blob out of range is ignored, as are all but the first fix per track.
  void update(const std::vector<Blob>& blobs, const std::vector<IdentityFix>& fixes = {});

  /// The tracks, in label order.
  [[nodiscard]] const std::vector<Track>& tracks() const { return tracks_; }
  /// The running estimate of one boat's blob area, pixels.
  [[nodiscard]] double single_boat_area_px() const { return single_area_px_; }
  /// The running estimate of one boat's length, pixels (median long axis at start, then smoothed).
  [[nodiscard]] double boat_length_px() const { return boat_length_px_; }
  /// Per blob of the last update, how many tracks took it (0 = unused clutter).
  [[nodiscard]] const std::vector<int>& blob_owners() const { return blob_owners_; }

 private:
  void split_shared_blob(const Blob& blob, const std::vector<size_t>& owners, std::vector<Point2>& out) const;

  TrackerOptions options_;
  std::vector<Track> tracks_;
  std::vector<int> blob_owners_;
  double single_area_px_ = 0.0;
  double boat_length_px_ = 0.0;
};

/// Splits `blob`'s pixels between `centres` (the seeds, moved to the parts' centroids) by k-means; with
/// `axes`, a pixel's distance to part k is to the segment centres[k] +- axes[k] (a boat's centre line).
void split_blob(const Blob& blob, std::vector<Point2>& centres, const std::vector<Point2>& axes = {});

/// The centroid of one boat's part of a blob that holds `parts` boats' area: k-means seeded at the boat's
/// predicted position and at the blob's pixels farthest from it.
[[nodiscard]] Point2 own_part_of_blob(const Blob& blob, Point2 predicted_px, int parts);

/// Distance in pixels from `p` to the nearest pixel centre of `blob` (0 if `p` is on one of its pixels).
[[nodiscard]] double distance_to_blob(Point2 p, const Blob& blob);

}  // namespace flotilla::video
