// Typed reading of algorithm arguments with errors that name the argument.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "algorithms/algorithm.h"

namespace flotilla::algorithms {

/// Fails if `args` holds a key not in `known` (typos must not be silently ignored).
Status check_known_args(const AlgorithmArgs& args, std::initializer_list<std::string_view> known);

/// Reads a number argument if present; fails on a non-number or one outside [min, max].
Status read_double(const AlgorithmArgs& args, std::string_view name, double min, double max, double& out);

/// Reads one of `choices` if present, setting `index` to its position in them; fails naming them all
/// ("must be a, b or c") on anything else.
Status read_choice(const AlgorithmArgs& args, std::string_view name,
                   std::initializer_list<std::string_view> choices, size_t& index);

/// Reads true|false if present.
Status read_bool(const AlgorithmArgs& args, std::string_view name, bool& out);

/// Reads "x,y" or "x,y,z" (metres) if present.
Status read_point(const AlgorithmArgs& args, std::string_view name, Eigen::Vector3d& out, bool& present);

/// Reads points "x,y;x,y;..." (2-D or 3-D each); fails on an empty or malformed list.
Status read_points(const AlgorithmArgs& args, std::string_view name, std::vector<Eigen::Vector3d>& out);

/// Reads a comma-separated list of ids if present.
Status read_list(const AlgorithmArgs& args, std::string_view name, std::vector<std::string>& out);

}  // namespace flotilla::algorithms
