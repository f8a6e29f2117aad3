#include "verify/sil/mission_scoring.h"

#include <algorithm>

namespace flotilla::verify {
namespace {

// Position of a track at time t (clamped at the ends), or nullopt for an empty track.
std::optional<Eigen::Vector2d> at(const std::vector<TruthSample>& track, double t) {
  if (track.empty()) return std::nullopt;
  auto after = std::lower_bound(track.begin(), track.end(), t,
                                [](const TruthSample& s, double time) { return s.t_s < time; });
  if (after == track.begin()) return Eigen::Vector2d(after->x_m, after->y_m);
  if (after == track.end()) return Eigen::Vector2d(track.back().x_m, track.back().y_m);
  const TruthSample& b = *after;
  const TruthSample& a = *(after - 1);
  const double span = b.t_s - a.t_s;
  const double w = span > 0 ? (t - a.t_s) / span : 1.0;
  return Eigen::Vector2d(a.x_m + w * (b.x_m - a.x_m), a.y_m + w * (b.y_m - a.y_m));
}

}  // namespace

std::vector<TruthSample> time_ordered(std::vector<TruthSample> track) {
  std::stable_sort(track.begin(), track.end(),
                   [](const TruthSample& a, const TruthSample& b) { return a.t_s < b.t_s; });
  track.erase(std::unique(track.begin(), track.end(),
                          [](const TruthSample& a, const TruthSample& b) { return a.t_s == b.t_s; }),
              track.end());
  return track;
}

std::vector<std::string> scoring_order(const std::map<std::string, std::string>& roles) {
  std::string vip, photographer;
  std::vector<std::string> protectors, others;
  for (const auto& [id, role] : roles) {
    if (role == "vip") vip = id;
    if (role == "photographer") photographer = id;
    if (role == "protector") protectors.push_back(id);
    if (role == "other") others.push_back(id);
  }
  if (vip.empty() || photographer.empty()) return {};
  std::vector<std::string> order = {photographer, vip};
  order.insert(order.end(), protectors.begin(), protectors.end());
  order.insert(order.end(), others.begin(), others.end());
  return order;
}

std::string collided_pair_names(const std::map<std::string, std::string>& roles,
                                const algorithms::MissionOutcome& outcome) {
  const std::vector<std::string> order = scoring_order(roles);
  std::string names;
  for (const auto& [i, j] : outcome.collided_pairs) {
    if (i >= order.size() || j >= order.size()) continue;
    names += (names.empty() ? "" : " ") + order[i] + "+" + order[j];
  }
  return names;
}

std::optional<algorithms::MissionOutcome> score_mission(
    const std::map<std::string, std::string>& roles,
    const std::map<std::string, std::vector<TruthSample>>& truth,
    const algorithms::MissionOutcomeParams& params, double duration_s) {
  const std::vector<std::string> order = scoring_order(roles);
  if (order.empty()) return std::nullopt;
  const std::string& photographer = order[0];
  const std::string& vip = order[1];
  std::vector<std::string> protectors, others;
  for (size_t i = 2; i < order.size(); ++i)
    (roles.at(order[i]) == "protector" ? protectors : others).push_back(order[i]);
  std::map<std::string, std::vector<TruthSample>> tracks;
  for (const auto& [id, samples] : truth) tracks[id] = time_ordered(samples);
  if (tracks[photographer].size() < 2 || tracks[vip].empty()) return std::nullopt;

  auto acc = algorithms::MissionOutcomeAccumulator::create(params);
  if (!acc.ok()) return std::nullopt;
  algorithms::MissionOutcomeAccumulator scorer = std::move(acc).value();
  std::vector<Eigen::Vector2d> p(protectors.size()), o(others.size());
  for (const TruthSample& s : tracks[photographer]) {
    if (s.t_s < 0 || s.t_s > duration_s) continue;
    auto v = at(tracks[vip], s.t_s);
    bool complete = v.has_value();
    for (size_t i = 0; i < protectors.size() && complete; ++i) {
      auto q = at(tracks[protectors[i]], s.t_s);
      complete = q.has_value();
      if (q) p[i] = *q;
    }
    for (size_t i = 0; i < others.size() && complete; ++i) {
      auto q = at(tracks[others[i]], s.t_s);
      complete = q.has_value();
      if (q) o[i] = *q;
    }
    if (!complete) continue;  // a vehicle not heard of yet: score from when everyone is known
    (void)scorer.add_tick(s.t_s, Eigen::Vector2d(s.x_m, s.y_m), *v, p, o);
  }
  if (scorer.outcome().ticks < 2) return std::nullopt;
  return scorer.outcome();
}

}  // namespace flotilla::verify
