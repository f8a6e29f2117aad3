#include "verify/video/video_cli.h"

#include <charconv>
#include <functional>
#include <map>
#include <optional>

#include "verify/video/coverage_analyzer.h"
#include "verify/video/option_values.h"
#include "verify/video/renderer.h"

namespace flotilla::video {
namespace {

constexpr const char* kRenderUsage =
    "usage: render RECORDING_DIR --out VIDEO(.avi|.mp4) [--px-per-m 20] [--fps 10] [--boat-length-m 1.1]\n"
    "              [--boat-beam-m 0.5] [--noise none|glint|full] [--drift-px 0] [--blur 0] [--size WxH]\n"
    "              [--seed 1] [--radii 1.5,3,5] [--markers none|id] [--hull dark|light|orange|RRGGBB]\n"
    "              [--water RRGGBB] [--shadows off|on] [--vignette 0] [--jpeg-quality 0]\n"
    "Renders RECORDING_DIR/poses.csv as a synthetic overhead video and writes VIDEO.truth.csv.\n"
    "--markers id paints vehicle k of the recording with marker colour k and prints the table for analyze.\n";
constexpr const char* kAnalyzeUsage =
    "usage: analyze VIDEO --labels vip@X,Y photographer@X,Y NAME@X,Y... [--boat-length-m 1.1 | --px-per-m "
    "N]\n"
    "              [--radii 1.5,3,5] [--out DIR] [--samples 4] [--max-frames 0] [--scenario NAME]\n"
    "              [--annotate VIDEO] [--markers default|NAME=COLOUR,...] [--labels-frame 0]\n"
    "Tracks the labelled boats and prints the fraction of frames in which the photographer's line of sight "
    "to\n"
    "the VIP is blocked by a protector's disk, per radius; --out writes coverage.csv, frames.csv, samples.\n"
    "--markers also identifies boats by their deck colour (default: label k has colour k of red, yellow,\n"
    "green, magenta, orange, violet, teal, pink), so identities survive merges and dropouts.\n"
    "--labels-frame N: the labels are positions on frame N; frames before it are not analyzed.\n";

/// A parsed command line: one positional argument and --name value pairs (--labels takes several values).
struct ParsedArgs {
  std::vector<std::string> positional;
  std::map<std::string, std::vector<std::string>> options;
  bool help = false;
};

std::optional<std::string> parse_args(const std::vector<std::string>& args,
                                      const std::vector<std::string>& known, ParsedArgs& out) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      out.help = true;
      continue;
    }
    if (a.rfind("--", 0) != 0) {
      out.positional.push_back(a);
      continue;
    }
    std::string name = a;
    std::vector<std::string> values;
    if (const size_t eq = a.find('='); eq != std::string::npos) {
      name = a.substr(0, eq);
      values.push_back(a.substr(eq + 1));
    }
    if (std::find(known.begin(), known.end(), name) == known.end()) return "unknown option " + name;
    const bool multi = name == "--labels";
    while (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0 && (multi || values.empty())) {
      values.push_back(args[++i]);
    }
    if (values.empty()) return name + ": missing value";
    auto& slot = out.options[name];
    slot.insert(slot.end(), values.begin(), values.end());
  }
  return std::nullopt;
}

Status number_option(const ParsedArgs& p, const std::string& name, double& value) {
  const auto it = p.options.find(name);
  if (it == p.options.end()) return Status();
  return parse_number(it->second.back(), name, value);
}

Status int_option(const ParsedArgs& p, const std::string& name, int& value) {
  double number = value;
  if (auto s = number_option(p, name, number); !s) return s;
  if (number != static_cast<int>(number)) return Status::error(name + ": must be a whole number");
  value = static_cast<int>(number);
  return Status();
}

const std::string* string_option(const ParsedArgs& p, const std::string& name) {
  const auto it = p.options.find(name);
  return it == p.options.end() ? nullptr : &it->second.back();
}

}  // namespace

int run_render(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  ParsedArgs p;
  if (auto e = parse_args(args,
                          {"--out", "--px-per-m", "--fps", "--boat-length-m", "--boat-beam-m", "--noise",
                           "--drift-px", "--blur", "--size", "--seed", "--radii", "--markers", "--hull",
                           "--water", "--shadows", "--vignette", "--jpeg-quality"},
                          p)) {
    err << "error: render: " << *e << "\n" << kRenderUsage;
    return 2;
  }
  if (p.help) {
    out << kRenderUsage;
    return 0;
  }
  const std::string* out_path = string_option(p, "--out");
  if (p.positional.size() != 1 || out_path == nullptr) {
    err << "error: render: need RECORDING_DIR and --out VIDEO\n" << kRenderUsage;
    return 2;
  }
  RenderOptions o;
  double seed = 1;
  Status s = number_option(p, "--px-per-m", o.px_per_m);
  if (s) s = number_option(p, "--fps", o.fps);
  if (s) s = number_option(p, "--boat-length-m", o.boat_length_m);
  if (s) s = number_option(p, "--boat-beam-m", o.boat_beam_m);
  if (s) s = number_option(p, "--drift-px", o.drift_px);
  if (s) s = int_option(p, "--blur", o.blur_px);
  if (s) s = number_option(p, "--seed", seed);
  if (s && (seed < 0 || seed != static_cast<double>(static_cast<uint64_t>(seed)))) {
    s = Status::error("--seed: must be a whole number >= 0");
  }
  o.seed = static_cast<uint64_t>(seed);
  if (const auto* size = string_option(p, "--size"); s && size)
    s = parse_size(*size, "--size", o.width_px, o.height_px);
  if (const auto* radii = string_option(p, "--radii"); s && radii)
    s = parse_radii(*radii, "--radii", o.truth_radii_m);
  if (const auto* noise = string_option(p, "--noise"); s && noise) {
    if (*noise == "none") {
      o.noise = NoiseLevel::kNone;
    } else if (*noise == "glint") {
      o.noise = NoiseLevel::kGlint;
    } else if (*noise == "full") {
      o.noise = NoiseLevel::kFull;
    } else {
      s = Status::error("--noise: '" + *noise + "' must be none, glint or full");
    }
  }
  if (const auto* markers = string_option(p, "--markers"); s && markers) {
    if (*markers == "none") {
      o.markers = MarkerMode::kNone;
    } else if (*markers == "id") {
      o.markers = MarkerMode::kId;
    } else {
      s = Status::error("--markers: '" + *markers + "' must be none or id");
    }
  }
  if (const auto* hull = string_option(p, "--hull"); s && hull) {
    std::array<uint8_t, 3> rgb{};
    if (*hull == "dark") {
      rgb = {0x28, 0x2c, 0x30};
    } else if (*hull == "light") {
      rgb = {0xee, 0xec, 0xe8};
    } else if (*hull == "orange") {
      rgb = {0xdc, 0x5a, 0x28};
    } else {
      s = parse_rgb_hex(*hull, "--hull", rgb);
      if (!s) s = Status::error(s.message() + " or one of dark, light, orange");
    }
    if (s) o.hull = HullPaint::of(cv::Scalar(rgb[2], rgb[1], rgb[0]));
  }
  if (const auto* water = string_option(p, "--water"); s && water) {
    std::array<uint8_t, 3> rgb{};
    s = parse_rgb_hex(*water, "--water", rgb);
    if (s) o.water_bgr = cv::Scalar(rgb[2], rgb[1], rgb[0]);
  }
  if (const auto* shadows = string_option(p, "--shadows"); s && shadows) {
    if (*shadows == "on" || *shadows == "off") {
      o.shadows = *shadows == "on";
    } else {
      s = Status::error("--shadows: '" + *shadows + "' must be on or off");
    }
  }
  if (s) s = number_option(p, "--vignette", o.vignette);
  if (s) s = int_option(p, "--jpeg-quality", o.jpeg_quality);
  if (!s) {
    err << "error: render: " << s.message() << "\n";
    return 2;
  }
  Recording recording;
  if (auto r = read_recording(p.positional[0], recording); !r) {
    err << "error: render: " << r.message() << "\n";
    return 1;
  }
  RenderSummary summary;
  if (auto r = render_video(recording, o, *out_path, summary); !r) {
    err << "error: render: " << r.message() << "\n";
    return 1;
  }
  out << "wrote " << *out_path << " (" << summary.frames << " frames, " << summary.width_px << "x"
      << summary.height_px << ") and " << summary.truth_path << "\n";
  if (!summary.marker_table.empty()) out << "markers: " << summary.marker_table << "\n";
  return 0;
}

int run_analyze(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  ParsedArgs p;
  if (auto e = parse_args(args,
                          {"--labels", "--boat-length-m", "--px-per-m", "--radii", "--out", "--samples",
                           "--max-frames", "--scenario", "--annotate", "--markers", "--labels-frame"},
                          p)) {
    err << "error: analyze: " << *e << "\n" << kAnalyzeUsage;
    return 2;
  }
  if (p.help) {
    out << kAnalyzeUsage;
    return 0;
  }
  if (p.positional.size() != 1) {
    err << "error: analyze: need exactly one VIDEO\n" << kAnalyzeUsage;
    return 2;
  }
  AnalyzeOptions o;
  Status s;
  if (p.options.count("--boat-length-m") && p.options.count("--px-per-m")) {
    s = Status::error("give --boat-length-m or --px-per-m, not both");
  }
  if (s) s = number_option(p, "--boat-length-m", o.boat_length_m);
  if (s) s = number_option(p, "--px-per-m", o.px_per_m);
  if (s && p.options.count("--px-per-m") && !(o.px_per_m > 0.0)) s = Status::error("--px-per-m: must be > 0");
  if (s) s = int_option(p, "--samples", o.samples);
  if (s) s = int_option(p, "--max-frames", o.max_frames);
  if (s) s = int_option(p, "--labels-frame", o.labels_frame);
  if (s && o.labels_frame < 0) s = Status::error("--labels-frame: must be >= 0");
  if (const auto* radii = string_option(p, "--radii"); s && radii)
    s = parse_radii(*radii, "--radii", o.radii_m);
  if (const auto* dir = string_option(p, "--out"); dir) o.out_dir = *dir;
  if (const auto* name = string_option(p, "--scenario"); name) o.scenario = *name;
  if (const auto* video = string_option(p, "--annotate"); video) o.annotated_video = *video;
  if (s && !p.options.count("--labels"))
    s = Status::error("--labels: required (e.g. vip@320,240 photographer@100,80 p1@300,200)");
  if (s) {
    for (const auto& text : p.options["--labels"]) {
      VehicleLabel label;
      if (s = parse_label(text, label); !s) break;
      o.labels.push_back(label);
    }
  }
  if (s) s = check_labels(o.labels);
  if (const auto* markers = string_option(p, "--markers"); s && markers) {
    o.use_markers = true;
    if (*markers != "default") s = parse_marker_table(*markers, o.markers);
  }
  if (!s) {
    err << "error: analyze: " << s.message() << "\n";
    return 2;
  }
  CoverageAnalysis analysis;
  if (auto r = analyze_video(p.positional[0], o, analysis); !r) {
    err << "error: analyze: " << r.message() << "\n";
    return 1;
  }
  out << format_coverage_table({analysis});
  if (!analysis.scale_distrust.empty()) err << "warning: analyze: " << analysis.scale_distrust << "\n";
  if (!o.out_dir.empty()) out << "wrote " << o.out_dir << "/coverage.csv and frames.csv\n";
  return 0;
}

int run_video_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  struct Command {
    const char* name;
    const char* summary;
    std::function<int(const std::vector<std::string>&, std::ostream&, std::ostream&)> run;
  };
  const std::vector<Command> commands = {
      {"render", "synthetic overhead video of a SIL recording, plus its truth", run_render},
      {"analyze", "coverage of the VIP from an overhead video (paper Table III)", run_analyze},
  };
  auto usage = [&](std::ostream& os) {
    os << "usage: flotilla video COMMAND [ARGS] (COMMAND --help for its options)\n";
    for (const auto& c : commands) os << "  " << c.name << "  " << c.summary << "\n";
  };
  if (args.empty()) {
    usage(err);
    return 2;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    usage(out);
    return 0;
  }
  for (const auto& c : commands) {
    if (args[0] == c.name) return c.run({args.begin() + 1, args.end()}, out, err);
  }
  err << "error: unknown command '" << args[0] << "'\n";
  usage(err);
  return 2;
}

}  // namespace flotilla::video
