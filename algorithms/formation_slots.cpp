#include "algorithms/formation_slots.h"

#include <cmath>
#include <string>

namespace flotilla::algorithms {
namespace {

// Slack for floor() at exact capacity boundaries, so that e.g. half/buffer = 3 - 1e-15 still counts 3.
constexpr double kCapacityEpsilon = 1e-9;

GeometryStatus validate(const FormationParams& params, std::size_t count) {
  if (!(params.distance_fraction >= 0.0 && params.distance_fraction < 1.0)) {
    return GeometryStatus::error("formation distance_fraction " +
                                 format_geometry_number(params.distance_fraction) + " must be in [0, 1)");
  }
  if (!(params.buffer_m > 0.0 && params.buffer_m <= kMaxFormationBufferM)) {
    return GeometryStatus::error("formation buffer_m " + format_geometry_number(params.buffer_m) +
                                 " must be in (0, " + format_geometry_number(kMaxFormationBufferM) + "]");
  }
  if (!(params.onion_arc_span_rad > 0.0 && params.onion_arc_span_rad <= std::numbers::pi)) {
    return GeometryStatus::error("formation onion_arc_span_rad " +
                                 format_geometry_number(params.onion_arc_span_rad) + " must be in (0, pi]");
  }
  if (count > kMaxFormationSlots) {
    return GeometryStatus::error("formation slot count " + std::to_string(count) + " must be at most " +
                                 std::to_string(kMaxFormationSlots));
  }
  return GeometryStatus();
}

// Offset (in buffers) of the j-th slot on a layer: 0,-1,+1,-2,... or, staggered, -0.5,+0.5,-1.5,+1.5,...
double layer_offset_buffers(std::size_t j, bool staggered) {
  if (!staggered) return formation_side_index(j);
  const std::size_t pair = j / 2;  // slots 2k and 2k+1 sit k + 0.5 buffers either side
  const double magnitude = static_cast<double>(pair) + 0.5;
  return (j % 2 == 0) ? -magnitude : magnitude;
}

Eigen::Vector2d on_circle(const Eigen::Vector2d& center, double radius_m, double angle_rad) {
  return center + radius_m * Eigen::Vector2d(std::cos(angle_rad), std::sin(angle_rad));
}

}  // namespace

GeometryResult<FormationKind> parse_formation_kind(std::string_view name) {
  if (name == "line") return FormationKind::kLine;
  if (name == "arc") return FormationKind::kArc;
  if (name == "onion") return FormationKind::kOnion;
  return GeometryResult<FormationKind>::failure("formation kind '" + std::string(name) +
                                                "' is not one of line, arc, onion");
}

std::string_view formation_kind_name(FormationKind kind) {
  switch (kind) {
    case FormationKind::kLine:
      return "line";
    case FormationKind::kArc:
      return "arc";
    case FormationKind::kOnion:
      return "onion";
  }
  return "unknown";
}

int formation_side_index(std::size_t i) {
  const int n = static_cast<int>(i);
  return (n % 2 == 0) ? n / 2 : -(n + 1) / 2;
}

std::size_t onion_layer_capacity(double radius_m, bool staggered, const FormationParams& params) {
  if (!(radius_m > 0.0) || !(params.buffer_m > 0.0)) return 0;
  const double half_buffers = radius_m * params.onion_arc_span_rad / 2.0 / params.buffer_m;
  if (!staggered) return 2 * static_cast<std::size_t>(std::floor(half_buffers + kCapacityEpsilon)) + 1;
  return 2 * static_cast<std::size_t>(std::floor(half_buffers + 0.5 + kCapacityEpsilon));
}

GeometryResult<std::vector<OnionSlotPlace>> onion_slot_places(double inner_radius_m,
                                                              const FormationParams& params,
                                                              std::size_t count) {
  using Result = GeometryResult<std::vector<OnionSlotPlace>>;
  if (GeometryStatus status = validate(params, count); !status.ok()) return Result::failure(status.message());
  if (!(inner_radius_m > 0.0) || !std::isfinite(inner_radius_m)) {
    return Result::failure("onion inner radius " + format_geometry_number(inner_radius_m) +
                           " m must be finite and > 0");
  }
  std::vector<OnionSlotPlace> places;
  places.reserve(count);
  // Outer layers always hold at least one slot each (even ones), so this loop ends.
  for (std::size_t n = 0; places.size() < count; ++n) {
    const int layer = formation_side_index(n);
    const double radius_m = inner_radius_m + layer * params.buffer_m;
    const bool staggered = (layer % 2) != 0;
    const std::size_t capacity = onion_layer_capacity(radius_m, staggered, params);
    for (std::size_t j = 0; j < capacity && places.size() < count; ++j) {
      places.push_back(OnionSlotPlace{layer, layer_offset_buffers(j, staggered)});
    }
  }
  return places;
}

GeometryResult<std::vector<Eigen::Vector2d>> compute_slots(FormationKind kind, const FormationParams& params,
                                                           const Eigen::Vector2d& vip_m,
                                                           const Eigen::Vector2d& photographer_m,
                                                           std::size_t count) {
  using Result = GeometryResult<std::vector<Eigen::Vector2d>>;
  if (!vip_m.allFinite()) return Result::failure("formation vip position is not finite");
  if (!photographer_m.allFinite()) return Result::failure("formation photographer position is not finite");
  if (GeometryStatus status = validate(params, count); !status.ok()) return Result::failure(status.message());
  const Eigen::Vector2d to_photographer = photographer_m - vip_m;
  const double separation_m = to_photographer.norm();
  if (!(separation_m >= kMinVipPhotographerSeparationM)) {
    return Result::failure("formation photographer is " + format_geometry_number(separation_m) +
                           " m from the vip, must be at least " +
                           format_geometry_number(kMinVipPhotographerSeparationM) + " m");
  }
  const double bearing_rad = std::atan2(to_photographer.y(), to_photographer.x());
  const Eigen::Vector2d middle_m =
      params.distance_fraction * vip_m + (1.0 - params.distance_fraction) * photographer_m;
  const double radius_m = (1.0 - params.distance_fraction) * separation_m;
  std::vector<Eigen::Vector2d> slots;
  slots.reserve(count);
  switch (kind) {
    case FormationKind::kLine: {
      const Eigen::Vector2d left(-std::sin(bearing_rad), std::cos(bearing_rad));
      for (std::size_t i = 0; i < count; ++i) {
        slots.push_back(middle_m + formation_side_index(i) * params.buffer_m * left);
      }
      break;
    }
    case FormationKind::kArc: {
      for (std::size_t i = 0; i < count; ++i) {
        slots.push_back(
            on_circle(vip_m, radius_m, bearing_rad + formation_side_index(i) * params.buffer_m / radius_m));
      }
      break;
    }
    case FormationKind::kOnion: {
      GeometryResult<std::vector<OnionSlotPlace>> places = onion_slot_places(radius_m, params, count);
      if (!places.ok()) return Result::failure(places.error());
      for (const OnionSlotPlace& place : places.value()) {
        const double layer_radius_m = radius_m + place.layer * params.buffer_m;
        slots.push_back(on_circle(vip_m, layer_radius_m,
                                  bearing_rad + place.offset_buffers * params.buffer_m / layer_radius_m));
      }
      break;
    }
  }
  return slots;
}

}  // namespace flotilla::algorithms
