// Parsers for the values of video command-line options: radius lists, image sizes, vehicle labels, colours.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "kb/status.h"
#include "verify/video/geometry.h"

namespace flotilla::video {

/// A vehicle identity seeded by hand on the first frame: "vip@412.5,300" names the boat nearest that pixel.
struct VehicleLabel {
  std::string name;  ///< "vip", "photographer", or any other name (a protector)
  Point2 seed_px;    ///< pixel position on the first frame
  /// True unless the name is "vip" or "photographer".
  [[nodiscard]] bool is_protector() const { return name != "vip" && name != "photographer"; }
};

/// Parses "1.5,3,5" into `out` (metres). Fails, naming `option` and the bad item, on an empty list,
/// a non-number, or a radius that is not > 0.
[[nodiscard]] Status parse_radii(std::string_view text, std::string_view option, std::vector<double>& out);

/// Parses "WxH" (e.g. "1920x1080") into `width_px`/`height_px`; each must be 16..8192.
[[nodiscard]] Status parse_size(std::string_view text, std::string_view option, int& width_px,
                                int& height_px);

/// Parses one label "name@x,y" (x, y finite pixels; name made of letters, digits, '_' or '-').
[[nodiscard]] Status parse_label(std::string_view text, VehicleLabel& out);

/// Checks a label set: names unique, exactly one "vip" and one "photographer".
[[nodiscard]] Status check_labels(const std::vector<VehicleLabel>& labels);

/// Parses a finite number, all of `text`; names `option` in the failure message.
[[nodiscard]] Status parse_number(std::string_view text, std::string_view option, double& out);

/// Parses a colour "RRGGBB" (six hex digits, as in HTML without the '#') into `rgb`.
[[nodiscard]] Status parse_rgb_hex(std::string_view text, std::string_view option,
                                   std::array<uint8_t, 3>& rgb);

/// A short name for a radius in column headers: 1.5 -> "1.5m", 3 -> "3m".
[[nodiscard]] std::string radius_label(double radius_m);

}  // namespace flotilla::video
