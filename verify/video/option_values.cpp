#include "verify/video/option_values.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>

namespace flotilla::video {
namespace {

bool to_double(std::string_view text, double& value) {
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size() && std::isfinite(value);
}

bool to_int(std::string_view text, int& value) {
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

}  // namespace

Status parse_number(std::string_view text, std::string_view option, double& out) {
  if (!to_double(text, out)) {
    return Status::error(std::string(option) + ": '" + std::string(text) + "' is not a number");
  }
  return Status();
}

Status parse_radii(std::string_view text, std::string_view option, std::vector<double>& out) {
  out.clear();
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = text.find(',', start);
    const std::string_view item =
        text.substr(start, comma == std::string_view::npos ? text.npos : comma - start);
    double r = 0.0;
    if (!to_double(item, r) || !(r > 0.0)) {
      return Status::error(std::string(option) + ": radius '" + std::string(item) +
                           "' must be a number > 0 (metres)");
    }
    out.push_back(r);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return Status();
}

Status parse_size(std::string_view text, std::string_view option, int& width_px, int& height_px) {
  const size_t x = text.find('x');
  int w = 0;
  int h = 0;
  if (x == std::string_view::npos || !to_int(text.substr(0, x), w) || !to_int(text.substr(x + 1), h)) {
    return Status::error(std::string(option) + ": '" + std::string(text) +
                         "' must be WIDTHxHEIGHT, e.g. 1920x1080");
  }
  if (w < 16 || h < 16 || w > 8192 || h > 8192) {
    return Status::error(std::string(option) + ": " + std::string(text) +
                         " out of range (16..8192 per side)");
  }
  width_px = w;
  height_px = h;
  return Status();
}

Status parse_label(std::string_view text, VehicleLabel& out) {
  const size_t at = text.find('@');
  const auto bad = [&](const std::string& why) {
    return Status::error("--labels: '" + std::string(text) + "': " + why +
                         " (expected name@x,y, e.g. vip@320,240)");
  };
  if (at == std::string_view::npos) return bad("missing '@'");
  const std::string_view name = text.substr(0, at);
  if (name.empty()) return bad("empty name");
  const bool name_ok = std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
  if (!name_ok) return bad("name may hold only letters, digits, '_' and '-'");
  const std::string_view coords = text.substr(at + 1);
  const size_t comma = coords.find(',');
  double x = 0.0;
  double y = 0.0;
  if (comma == std::string_view::npos || !to_double(coords.substr(0, comma), x) ||
      !to_double(coords.substr(comma + 1), y)) {
    return bad("position must be two numbers x,y in pixels");
  }
  out = VehicleLabel{std::string(name), {x, y}};
  return Status();
}

Status check_labels(const std::vector<VehicleLabel>& labels) {
  std::set<std::string> names;
  int vips = 0;
  int photographers = 0;
  for (const auto& l : labels) {
    if (!names.insert(l.name).second) return Status::error("--labels: name '" + l.name + "' given twice");
    vips += l.name == "vip";
    photographers += l.name == "photographer";
  }
  if (vips != 1 || photographers != 1) {
    return Status::error("--labels: need exactly one 'vip' and one 'photographer' label (got " +
                         std::to_string(vips) + " and " + std::to_string(photographers) + ")");
  }
  return Status();
}

std::string radius_label(double radius_m) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%gm", radius_m);
  return buffer;
}

Status parse_rgb_hex(std::string_view text, std::string_view option, std::array<uint8_t, 3>& rgb) {
  const auto bad = [&] {
    return Status::error(std::string(option) + ": '" + std::string(text) +
                         "' is not a colour RRGGBB (six hex digits, e.g. eeece8)");
  };
  if (text.size() != 6) return bad();
  for (size_t c = 0; c < 3; ++c) {
    unsigned value = 0;
    const char* first = text.data() + 2 * c;
    const auto [end, ec] = std::from_chars(first, first + 2, value, 16);
    if (ec != std::errc() || end != first + 2) return bad();
    rgb[c] = static_cast<uint8_t>(value);
  }
  return Status();
}

}  // namespace flotilla::video
