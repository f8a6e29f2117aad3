#include "algorithms/algorithm_args.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace flotilla::algorithms {
namespace {

bool to_double(std::string_view s, double& out) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  if (s.empty()) return false;
  std::string copy(s);
  char* end = nullptr;
  errno = 0;
  out = std::strtod(copy.c_str(), &end);
  return errno == 0 && end == copy.c_str() + copy.size() && std::isfinite(out);
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> parts;
  while (true) {
    size_t at = s.find(sep);
    parts.push_back(s.substr(0, at));
    if (at == std::string_view::npos) break;
    s.remove_prefix(at + 1);
  }
  return parts;
}

Status parse_point(std::string_view text, std::string_view name, Eigen::Vector3d& out) {
  auto parts = split(text, ',');
  if (parts.size() != 2 && parts.size() != 3) {
    return Status::error(std::string(name) + ": \"" + std::string(text) + "\" is not x,y or x,y,z");
  }
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < parts.size(); ++i) {
    if (!to_double(parts[i], p[static_cast<Eigen::Index>(i)])) {
      return Status::error(std::string(name) + ": \"" + std::string(parts[i]) + "\" is not a number");
    }
  }
  out = p;
  return Status();
}

std::string format(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

Status check_known_args(const AlgorithmArgs& args, std::initializer_list<std::string_view> known) {
  for (const auto& [key, value] : args) {
    bool found = false;
    for (std::string_view k : known) found = found || k == key;
    if (!found) {
      std::string list;
      for (std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      return Status::error("unknown argument \"" + key + "\" (expected: " + (list.empty() ? "none" : list) +
                           ")");
    }
  }
  return Status();
}

Status read_double(const AlgorithmArgs& args, std::string_view name, double min, double max, double& out) {
  auto it = args.find(name);
  if (it == args.end()) return Status();
  double v = 0;
  if (!to_double(it->second, v))
    return Status::error(std::string(name) + ": \"" + it->second + "\" is not a number");
  if (v < min || v > max) {
    return Status::error(std::string(name) + ": " + it->second + " must be between " + format(min) + " and " +
                         format(max));
  }
  out = v;
  return Status();
}

Status read_choice(const AlgorithmArgs& args, std::string_view name,
                   std::initializer_list<std::string_view> choices, size_t& index) {
  auto it = args.find(std::string(name));
  if (it == args.end()) return Status();
  std::string allowed;
  size_t i = 0;
  for (std::string_view c : choices) {
    if (c == it->second) {
      index = i;
      return Status();
    }
    allowed += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + std::string(c);
    ++i;
  }
  return Status::error(std::string(name) + ": \"" + it->second + "\" must be " + allowed);
}

Status read_bool(const AlgorithmArgs& args, std::string_view name, bool& out) {
  auto it = args.find(name);
  if (it == args.end()) return Status();
  if (it->second == "true" || it->second == "1") {
    out = true;
  } else if (it->second == "false" || it->second == "0") {
    out = false;
  } else {
    return Status::error(std::string(name) + ": \"" + it->second + "\" must be true or false");
  }
  return Status();
}

Status read_point(const AlgorithmArgs& args, std::string_view name, Eigen::Vector3d& out, bool& present) {
  present = false;
  auto it = args.find(name);
  if (it == args.end()) return Status();
  if (Status s = parse_point(it->second, name, out); !s.ok()) return s;
  present = true;
  return Status();
}

Status read_points(const AlgorithmArgs& args, std::string_view name, std::vector<Eigen::Vector3d>& out) {
  auto it = args.find(name);
  if (it == args.end() || it->second.empty())
    return Status::error(std::string(name) + ": required (x,y;x,y;...)");
  std::vector<Eigen::Vector3d> points;
  for (std::string_view part : split(it->second, ';')) {
    Eigen::Vector3d p;
    if (Status s = parse_point(part, name, p); !s.ok()) return s;
    points.push_back(p);
  }
  out = std::move(points);
  return Status();
}

Status read_list(const AlgorithmArgs& args, std::string_view name, std::vector<std::string>& out) {
  auto it = args.find(name);
  if (it == args.end()) return Status();
  std::vector<std::string> items;
  for (std::string_view part : split(it->second, ',')) {
    while (!part.empty() && part.front() == ' ') part.remove_prefix(1);
    while (!part.empty() && part.back() == ' ') part.remove_suffix(1);
    if (part.empty()) return Status::error(std::string(name) + ": empty item in \"" + it->second + "\"");
    items.emplace_back(part);
  }
  out = std::move(items);
  return Status();
}

}  // namespace flotilla::algorithms
