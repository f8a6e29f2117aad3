#include "verify/sil/outcome_file.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "kb/csv.h"
#include "verify/sil/mission_scoring.h"

namespace flotilla::verify {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

std::string num(const std::optional<double>& v) {
  return v ? num(*v) : std::string();
}

}  // namespace

Status write_outcome_csv(const std::string& dir, const std::map<std::string, std::string>& roles,
                         const algorithms::MissionOutcomeParams& params,
                         const std::optional<algorithms::MissionOutcome>& outcome) {
  const std::string path = dir + "/outcome.csv";
  if (!outcome) {
    std::error_code ec;
    std::filesystem::remove(path, ec);
    return Status();
  }
  const algorithms::MissionOutcome& m = *outcome;
  const std::string kind = algorithms::failure_kind(m);
  const std::string pairs = collided_pair_names(roles, m);
  std::string vehicles;
  if (kind == "picture") {
    const std::vector<std::string> order = scoring_order(roles);  // photographer, VIP, ...
    if (order.size() >= 2) vehicles = order[0] + "+" + order[1];
  } else if (!kind.empty()) {
    vehicles = pairs.substr(0, pairs.find(' '));  // the pair that failed the mission came first
  }
  std::ofstream f(path);
  f << kOutcomeCsvHeader << "\n"
    << (m.failed ? "failure" : "success") << "," << kind << "," << num(m.first_failure_s) << ","
    << csv_cell(vehicles) << "," << num(m.first_exposure_failure_s) << "," << num(m.first_collision_s) << ","
    << csv_cell(pairs) << "," << num(m.longest_exposure_s) << "," << num(m.min_separation_m) << ","
    << num(params.protector_radius_m) << "," << num(params.camera_range_m) << ","
    << num(params.collision_distance_m) << "," << num(params.exposure_s) << "\n";
  if (!f) return Status::error(path + ": cannot write");
  return Status();
}

}  // namespace flotilla::verify
