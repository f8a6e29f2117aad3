#include "verify/sil/derived_inputs.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <optional>

#include <Eigen/Core>

namespace flotilla::verify {
namespace {

std::optional<Eigen::Vector2d> start_of(const ResolvedVehicle& v) {
  auto it = v.settings.find("sim.start");
  if (it == v.settings.end()) return std::nullopt;
  // "x,y" or "x,y,z": the first two numbers.
  const char* text = it->second.c_str();
  char* end = nullptr;
  const double x = std::strtod(text, &end);
  if (end == text || *end != ',') return std::nullopt;
  const char* second = end + 1;
  const double y = std::strtod(second, &end);
  if (end == second || (*end != '\0' && *end != ',') || !std::isfinite(x) || !std::isfinite(y))
    return std::nullopt;
  return Eigen::Vector2d(x, y);
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4f", v);
  return buf;
}

}  // namespace

const std::vector<std::string>& derived_input_names() {
  static const std::vector<std::string> names = {"n_p", "dist0", "dist1", "theta0", "theta1", "side0"};
  return names;
}

Status compute_derived_inputs(const std::vector<ResolvedVehicle>& vehicles,
                              std::vector<std::pair<std::string, std::string>>& out) {
  // Plain vectors and flags: GCC 12 warns about Eigen inside std::optional here.
  Eigen::Vector2d vip_m = Eigen::Vector2d::Zero(), photographer_m = Eigen::Vector2d::Zero();
  bool have_vip = false, have_photographer = false;
  std::vector<Eigen::Vector2d> protectors;
  for (const ResolvedVehicle& v : vehicles) {
    const std::optional<Eigen::Vector2d> p = start_of(v);
    if (v.role == "vip" && p) have_vip = true, vip_m = *p;
    if (v.role == "photographer" && p) have_photographer = true, photographer_m = *p;
    if (v.role == "protector") {
      if (!p) return Status::error("derived inputs: protector " + v.id + " has no sim.start");
      protectors.push_back(*p);
    }
  }
  if (!have_vip || !have_photographer)
    return Status::error("derived inputs: need the vip's and photographer's sim.start");
  const Eigen::Vector2d* vip = &vip_m;
  if (protectors.size() < 2) return Status::error("derived inputs: need at least 2 protectors");
  const Eigen::Vector2d to_photographer = photographer_m - vip_m;
  if (to_photographer.norm() < 1e-6)
    return Status::error("derived inputs: the photographer starts on the vip");
  auto theta_deg = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = p - *vip;
    const double cross = to_photographer.x() * d.y() - to_photographer.y() * d.x();
    return std::abs(std::atan2(cross, to_photographer.dot(d))) * 180.0 / std::numbers::pi;
  };
  const Eigen::Vector2d d0 = protectors[0] - *vip;
  const bool left = to_photographer.x() * d0.y() - to_photographer.y() * d0.x() > 0;
  out = {{"n_p", std::to_string(protectors.size())},       {"dist0", number(d0.norm())},
         {"dist1", number((protectors[1] - *vip).norm())}, {"theta0", number(theta_deg(protectors[0]))},
         {"theta1", number(theta_deg(protectors[1]))},     {"side0", left ? "left" : "right"}};
  return Status();
}

}  // namespace flotilla::verify
