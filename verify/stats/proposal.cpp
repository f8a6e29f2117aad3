#include "verify/stats/proposal.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "verify/stats/special_functions.h"

namespace flotilla::verify {
namespace {

constexpr double kTiny = 1e-15;

// The number of values of a discrete input (int: b - a + 1; choice: labels).
size_t value_count(const InputSpec& s) {
  return s.kind == InputKind::kInt ? static_cast<size_t>(s.b - s.a) + 1 : s.choices.size();
}

bool discrete(const InputSpec& s) {
  return s.kind == InputKind::kInt || s.kind == InputKind::kChoice;
}

// The index of a discrete value, or SIZE_MAX when it is not one of the input's values.
size_t value_index(const InputSpec& s, const InputValue& v) {
  if (s.kind == InputKind::kChoice) {
    const auto it = std::find(s.choices.begin(), s.choices.end(), v.label);
    return it == s.choices.end() ? SIZE_MAX : static_cast<size_t>(it - s.choices.begin());
  }
  const double k = v.number - s.a;
  if (k < 0 || k >= static_cast<double>(value_count(s)) || std::floor(k) != k) return SIZE_MAX;
  return static_cast<size_t>(k);
}

double log_beta_pdf(double u, double alpha, double beta) {
  return (alpha - 1) * std::log(u) + (beta - 1) * std::log1p(-u) - std::lgamma(alpha) - std::lgamma(beta) +
         std::lgamma(alpha + beta);
}

double log_normal_pdf(double x, double mean, double sd) {
  const double z = (x - mean) / sd;
  return -0.5 * z * z - std::log(sd) - 0.9189385332046727;  // log(sqrt(2 pi))
}

// f_i(x) / g_i(x) for one input, with g_i = lambda f_i + (1 - lambda) h_i; NaN outside the support.
double marginal_ratio(const InputSpec& s, const MarginalProposal& m, double lambda, const InputValue& v) {
  switch (s.kind) {
    case InputKind::kUniform: {
      const double u = (v.number - s.a) / (s.b - s.a);
      if (!(u > 0 && u < 1)) return std::nan("");
      return 1.0 / (lambda + (1 - lambda) * std::exp(log_beta_pdf(u, m.alpha, m.beta)));
    }
    case InputKind::kNormal: {
      if (!std::isfinite(v.number)) return std::nan("");
      const double log_h_over_f = log_normal_pdf(v.number, m.mean, m.sd) - log_normal_pdf(v.number, s.a, s.b);
      return 1.0 / (lambda + (1 - lambda) * std::exp(std::min(log_h_over_f, 700.0)));
    }
    case InputKind::kInt:
    case InputKind::kChoice: {
      const size_t k = value_index(s, v);
      if (k == SIZE_MAX) return std::nan("");
      const double n = static_cast<double>(value_count(s));
      return 1.0 / (lambda + (1 - lambda) * n * m.probabilities[k]);
    }
  }
  return std::nan("");
}

std::string number_text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

bool parse_number(const std::string& text, double& out) {
  const char* first = text.data();
  const char* last = first + text.size();
  const auto [end, error] = std::from_chars(first, last, out);
  return !text.empty() && error == std::errc() && end == last && std::isfinite(out);
}

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

bool in_joint(const Proposal& p, size_t i) {
  return std::binary_search(p.joint.inputs.begin(), p.joint.inputs.end(), i);
}

// f_J(x) / g_J(x) of the joint block, g_J = lambda f_J + (1 - lambda) h_J (1 without a block); NaN when a
// value is not finite.
double joint_ratio(const std::vector<InputSpec>& specs, const Proposal& p,
                   const std::vector<InputValue>& values) {
  if (p.joint.inputs.empty()) return 1.0;
  std::vector<double> x;
  double log_f = 0;
  for (size_t i : p.joint.inputs) {
    const double v = values[i].number;
    if (!std::isfinite(v)) return std::nan("");
    x.push_back(v);
    log_f += log_normal_pdf(v, specs[i].a, specs[i].b);
  }
  const double log_h_over_f = gaussian_mixture_log_pdf(p.joint.mixture, x) - log_f;
  return 1.0 / (p.lambda + (1 - p.lambda) * std::exp(std::min(log_h_over_f, 700.0)));
}

// Comma-separated numbers; false on an empty field or one that is not a finite number (named in `bad`).
bool parse_numbers(const std::string& text, std::vector<double>& out, std::string& bad) {
  std::stringstream body(text);
  for (std::string field; std::getline(body, field, ',');) {
    double v = 0;
    if (!parse_number(trim(field), v)) {
      bad = trim(field);
      return false;
    }
    out.push_back(v);
  }
  return true;
}

std::string numbers_text(const std::vector<double>& v) {
  std::string out;
  for (size_t k = 0; k < v.size(); ++k) out += (k ? ", " : "") + number_text(v[k]);
  return out;
}

}  // namespace

Proposal with_joint_normals(const std::vector<InputSpec>& specs, Proposal p) {
  GaussianComponent nominal;
  std::vector<size_t> inputs;
  for (size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].kind == InputKind::kNormal) inputs.push_back(i);
  }
  if (inputs.empty()) return p;
  const size_t d = inputs.size();
  nominal.covariance.assign(d * d, 0.0);
  for (size_t j = 0; j < d; ++j) {
    nominal.mean.push_back(specs[inputs[j]].a);
    nominal.covariance[j * d + j] = specs[inputs[j]].b * specs[inputs[j]].b;
  }
  p.joint.inputs = inputs;
  p.joint.mixture = {nominal};
  return p;
}

Proposal nominal_proposal(const std::vector<InputSpec>& specs, double lambda) {
  Proposal p;
  p.lambda = lambda;
  for (const InputSpec& s : specs) {
    MarginalProposal m;
    if (s.kind == InputKind::kNormal) {
      m.mean = s.a;
      m.sd = s.b;
    }
    if (discrete(s)) m.probabilities.assign(value_count(s), 1.0 / static_cast<double>(value_count(s)));
    p.marginals.push_back(m);
  }
  return p;
}

Outcome<Proposal> check_proposal(const std::vector<InputSpec>& specs, const Proposal& p) {
  using O = Outcome<Proposal>;
  if (!(p.lambda > 0 && p.lambda <= 1))
    return O::failure("lambda: " + number_text(p.lambda) + " not in (0, 1]");
  if (p.marginals.size() != specs.size()) {
    return O::failure("proposal has " + std::to_string(p.marginals.size()) + " inputs, the scenario " +
                      std::to_string(specs.size()));
  }
  for (size_t i = 0; i < specs.size(); ++i) {
    const InputSpec& s = specs[i];
    const MarginalProposal& m = p.marginals[i];
    const std::string where = "input." + s.name + ": ";
    if (s.kind == InputKind::kUniform && !(m.alpha > 0 && m.beta > 0 && std::isfinite(m.alpha + m.beta)))
      return O::failure(where + "beta parameters must be positive and finite");
    if (s.kind == InputKind::kNormal && !(std::isfinite(m.mean) && m.sd > 0 && std::isfinite(m.sd)))
      return O::failure(where + "normal needs a finite mean and a positive sd");
    if (discrete(s)) {
      if (m.probabilities.size() != value_count(s))
        return O::failure(where + std::to_string(m.probabilities.size()) + " probabilities for " +
                          std::to_string(value_count(s)) + " values");
      double sum = 0;
      for (double q : m.probabilities) {
        if (!(q >= 0 && q <= 1))
          return O::failure(where + "probability " + number_text(q) + " not in [0, 1]");
        sum += q;
      }
      if (std::fabs(sum - 1) > 1e-9) return O::failure(where + "probabilities sum to " + number_text(sum));
    }
  }
  for (size_t j = 0; j < p.joint.inputs.size(); ++j) {
    const size_t i = p.joint.inputs[j];
    if (i >= specs.size() || specs[i].kind != InputKind::kNormal || (j > 0 && i <= p.joint.inputs[j - 1]))
      return O::failure("joint.inputs: distinct normal inputs of the scenario, in its order");
  }
  if (!p.joint.inputs.empty() && !gaussian_mixture_valid(p.joint.mixture, p.joint.inputs.size()))
    return O::failure(
        "joint: each component needs a weight in (0, 1] (together 1), a finite mean per input and a "
        "symmetric positive definite covariance");
  return O::success(p);
}

WeightedDraw draw_from_proposal(const std::vector<InputSpec>& specs, const Proposal& p, const CounterRng& rng,
                                std::uint64_t trial) {
  WeightedDraw out;
  out.weight = 1.0;
  // The joint block first: the nominal component (each input's own draw) or a draw of h_J.
  std::vector<InputValue> joint(specs.size());
  if (!p.joint.inputs.empty()) {
    const auto first = static_cast<std::uint32_t>(p.joint.inputs[0]);
    if (p.lambda >= 1 || rng.uniform01(trial, kMixtureDraw + first) < p.lambda) {
      for (size_t i : p.joint.inputs)
        joint[i] = draw_input(specs[i], rng, trial, static_cast<std::uint32_t>(i));
    } else {
      std::vector<double> normals;
      for (size_t i : p.joint.inputs)
        normals.push_back(normal_quantile(rng.uniform01(trial, static_cast<std::uint32_t>(i))));
      const std::vector<double> x =
          gaussian_mixture_draw(p.joint.mixture, rng.uniform01(trial, kJointComponentDraw), normals);
      for (size_t j = 0; j < x.size(); ++j) joint[p.joint.inputs[j]].number = x[j];
    }
  }
  for (size_t i = 0; i < specs.size(); ++i) {
    const InputSpec& s = specs[i];
    const MarginalProposal& m = p.marginals[i];
    const auto index = static_cast<std::uint32_t>(i);
    InputValue v;
    if (in_joint(p, i)) {
      out.values.push_back(joint[i]);
      continue;
    }
    if (p.lambda >= 1 || rng.uniform01(trial, kMixtureDraw + index) < p.lambda) {
      v = draw_input(s, rng, trial, index);  // the nominal component: exactly the scenario's own draw
    } else {
      const double u = rng.uniform01(trial, index);
      switch (s.kind) {
        case InputKind::kUniform: {
          const double x =
              std::clamp(inverse_regularized_incomplete_beta(m.alpha, m.beta, u), kTiny, 1 - kTiny);
          v.number = s.a + (s.b - s.a) * x;
          break;
        }
        case InputKind::kNormal:
          v.number = m.mean + m.sd * normal_quantile(u);
          break;
        case InputKind::kInt:
        case InputKind::kChoice: {
          size_t k = 0;
          double cumulative = m.probabilities[0];
          while (u > cumulative && k + 1 < m.probabilities.size()) cumulative += m.probabilities[++k];
          if (s.kind == InputKind::kChoice) {
            v.categorical = true;
            v.label = s.choices[k];
          } else {
            v.number = s.a + static_cast<double>(k);
          }
          break;
        }
      }
    }
    out.weight *= marginal_ratio(s, m, p.lambda, v);
    out.values.push_back(std::move(v));
  }
  out.weight *= joint_ratio(specs, p, out.values);
  return out;
}

double likelihood_ratio(const std::vector<InputSpec>& specs, const Proposal& p,
                        const std::vector<InputValue>& values) {
  if (values.size() != specs.size()) return std::nan("");
  double w = joint_ratio(specs, p, values);
  for (size_t i = 0; i < specs.size(); ++i) {
    if (!in_joint(p, i)) w *= marginal_ratio(specs[i], p.marginals[i], p.lambda, values[i]);
  }
  return w;
}

Proposal fit_proposal(const std::vector<InputSpec>& specs, const Proposal& previous,
                      const std::vector<CeSample>& elite, double smoothing, JointFit joint) {
  Proposal next = previous;
  double total = 0;
  for (const CeSample& e : elite) total += e.weight;
  if (elite.empty() || !(total > 0)) return next;
  auto blend = [&](double fitted, double old) { return smoothing * fitted + (1 - smoothing) * old; };
  for (size_t i = 0; i < specs.size(); ++i) {
    const InputSpec& s = specs[i];
    MarginalProposal& m = next.marginals[i];
    if (in_joint(next, i)) continue;
    if (discrete(s)) {
      std::vector<double> q(value_count(s), 0.0);
      for (const CeSample& e : elite) {
        const size_t k = value_index(s, e.values[i]);
        if (k != SIZE_MAX) q[k] += e.weight / total;
      }
      for (size_t k = 0; k < q.size(); ++k) m.probabilities[k] = blend(q[k], m.probabilities[k]);
      continue;
    }
    std::set<double> distinct;
    for (const CeSample& e : elite) distinct.insert(e.values[i].number);
    if (distinct.size() < 2) continue;
    // Weighted mean and variance of the input (as a fraction of (a, b) for uniform inputs).
    auto position = [&](const InputValue& v) {
      return s.kind == InputKind::kUniform ? (v.number - s.a) / (s.b - s.a) : v.number;
    };
    double mean = 0, var = 0;
    for (const CeSample& e : elite) mean += e.weight / total * position(e.values[i]);
    for (const CeSample& e : elite) var += e.weight / total * std::pow(position(e.values[i]) - mean, 2);
    if (s.kind == InputKind::kNormal) {
      m.mean = blend(mean, m.mean);
      m.sd = std::max(blend(std::sqrt(var), m.sd), 1e-3 * s.b);
    } else {
      // Beta by moments: mean = alpha / (alpha + beta), var = mean (1 - mean) / (alpha + beta + 1). Elites at
      // both ends (var near mean (1 - mean)) give alpha, beta < 1: the U-shaped Beta that fits them.
      mean = std::clamp(mean, 1e-6, 1 - 1e-6);
      const double k = std::clamp(mean * (1 - mean) / std::max(var, 1e-12) - 1, 0.4, 400.0);
      m.alpha = blend(std::max(0.2, mean * k), m.alpha);
      m.beta = blend(std::max(0.2, (1 - mean) * k), m.beta);
    }
  }
  if (!next.joint.inputs.empty()) {
    std::vector<std::vector<double>> points;
    std::vector<double> weights, floor;
    for (size_t i : next.joint.inputs) floor.push_back(std::pow(1e-3 * specs[i].b, 2));
    for (const CeSample& e : elite) {
      std::vector<double> x;
      for (size_t i : next.joint.inputs) x.push_back(e.values[i].number);
      points.push_back(std::move(x));
      weights.push_back(joint.weighted ? e.weight : 1.0);
    }
    const std::set<std::vector<double>> distinct(points.begin(), points.end());
    if (distinct.size() >= 2) {
      GaussianMixture fitted = fit_gaussian_mixture(points, weights, joint.components, floor);
      if (gaussian_mixture_valid(fitted, floor.size())) next.joint.mixture = std::move(fitted);
    }
  }
  return next;
}

std::string format_proposal(const std::vector<InputSpec>& specs, const Proposal& p) {
  std::ostringstream o;
  o << "lambda = " << number_text(p.lambda) << "\n";
  if (!p.joint.inputs.empty()) {
    o << "joint.inputs = ";
    for (size_t j = 0; j < p.joint.inputs.size(); ++j) o << (j ? ", " : "") << specs[p.joint.inputs[j]].name;
    o << "\n";
    for (size_t k = 0; k < p.joint.mixture.size(); ++k) {
      const GaussianComponent& c = p.joint.mixture[k];
      const std::string key = "joint." + std::to_string(k + 1);
      o << key << ".weight = " << number_text(c.weight) << "\n"
        << key << ".mean = " << numbers_text(c.mean) << "\n"
        << key << ".covariance = " << numbers_text(c.covariance) << "\n";
    }
  }
  for (size_t i = 0; i < specs.size(); ++i) {
    if (in_joint(p, i)) continue;
    const MarginalProposal& m = p.marginals[i];
    o << "input." << specs[i].name << " = ";
    if (specs[i].kind == InputKind::kUniform) {
      o << "beta(" << number_text(m.alpha) << ", " << number_text(m.beta) << ")";
    } else if (specs[i].kind == InputKind::kNormal) {
      o << "normal(" << number_text(m.mean) << ", " << number_text(m.sd) << ")";
    } else {
      o << "categorical(";
      for (size_t k = 0; k < m.probabilities.size(); ++k)
        o << (k ? ", " : "") << number_text(m.probabilities[k]);
      o << ")";
    }
    o << "\n";
  }
  return o.str();
}

Outcome<Proposal> parse_proposal(const std::vector<InputSpec>& specs, const std::string& text,
                                 const std::string& where) {
  using O = Outcome<Proposal>;
  Proposal p = nominal_proposal(specs);
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < specs.size(); ++i) index[specs[i].name] = i;
  std::set<std::string> seen;
  std::map<size_t, GaussianComponent> components;  // joint.K, by K
  std::istringstream in(text);
  std::string line;
  for (size_t n = 1; std::getline(in, line); ++n) {
    const std::string at = where + ":" + std::to_string(n) + ": ";
    line = trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    const size_t eq = line.find('=');
    if (eq == std::string::npos) return O::failure(at + "expected key = value");
    const std::string key = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
    if (!seen.insert(key).second) return O::failure(at + key + ": given twice");
    if (key == "lambda") {
      if (!parse_number(value, p.lambda)) return O::failure(at + "lambda: \"" + value + "\" is not a number");
      continue;
    }
    if (key == "joint.inputs") {
      std::stringstream names(value);
      for (std::string name; std::getline(names, name, ',');) {
        name = trim(name);
        const auto it = index.find(name);
        if (it == index.end())
          return O::failure(at + key + ": \"" + name + "\" is not an input of the scenario");
        if (specs[it->second].kind != InputKind::kNormal)
          return O::failure(at + key + ": " + name + " is not a normal input");
        if (!p.joint.inputs.empty() && it->second <= p.joint.inputs.back())
          return O::failure(at + key + ": list distinct inputs in the scenario's order");
        p.joint.inputs.push_back(it->second);
      }
      if (p.joint.inputs.empty()) return O::failure(at + key + ": no inputs");
      continue;
    }
    if (key.rfind("joint.", 0) == 0) {
      const std::string rest = key.substr(6);
      const size_t dot = rest.find('.');
      const std::string number = rest.substr(0, dot),
                        field = dot == std::string::npos ? "" : rest.substr(dot + 1);
      size_t k = 0;
      const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), k);
      if (number.empty() || error != std::errc() || end != number.data() + number.size() || k < 1 || k > 64 ||
          (field != "weight" && field != "mean" && field != "covariance"))
        return O::failure(at + key + ": expected joint.inputs or joint.K.weight|mean|covariance, K = 1..64");
      std::vector<double> numbers;
      std::string bad;
      if (!parse_numbers(value, numbers, bad))
        return O::failure(at + key + ": \"" + bad + "\" is not a number");
      GaussianComponent& c = components[k];
      if (field == "weight") {
        if (numbers.size() != 1) return O::failure(at + key + ": takes one number");
        c.weight = numbers[0];
      } else if (field == "mean") {
        c.mean = numbers;
      } else {
        c.covariance = numbers;
      }
      continue;
    }
    auto it = key.rfind("input.", 0) == 0 ? index.find(key.substr(6)) : index.end();
    if (it == index.end()) return O::failure(at + key + ": not an input of the scenario");
    const InputSpec& s = specs[it->second];
    const size_t open = value.find('(');
    if (open == std::string::npos || value.back() != ')')
      return O::failure(at + key + ": expected family(...)");
    const std::string family = trim(value.substr(0, open));
    std::vector<double> args;
    std::stringstream body(value.substr(open + 1, value.size() - open - 2));
    for (std::string field; std::getline(body, field, ',');) {
      double v = 0;
      if (!parse_number(trim(field), v))
        return O::failure(at + key + ": \"" + trim(field) + "\" is not a number");
      args.push_back(v);
    }
    const char* expected = s.kind == InputKind::kUniform  ? "beta"
                           : s.kind == InputKind::kNormal ? "normal"
                                                          : "categorical";
    if (family != expected)
      return O::failure(at + key + ": a " + std::string(expected) + "(...) for this input");
    MarginalProposal& m = p.marginals[it->second];
    if (family == "categorical") {
      m.probabilities = args;
    } else if (args.size() != 2) {
      return O::failure(at + key + ": " + family + " takes 2 numbers");
    } else if (family == "beta") {
      m.alpha = args[0];
      m.beta = args[1];
    } else {
      m.mean = args[0];
      m.sd = args[1];
    }
  }
  if (!components.empty() && p.joint.inputs.empty())
    return O::failure(where + ": joint.K lines without joint.inputs");
  const size_t d = p.joint.inputs.size();
  if (d > 0 && components.empty())
    return O::failure(where + ": joint.inputs without its components (joint.1.weight, .mean, .covariance)");
  size_t expected = 1;
  for (const auto& [k, c] : components) {
    const std::string key = "joint." + std::to_string(k);
    if (k != expected++)
      return O::failure(where + ": " + key + ": components are numbered 1, 2, ... without gaps");
    if (!seen.count(key + ".weight") || !seen.count(key + ".mean") || !seen.count(key + ".covariance"))
      return O::failure(where + ": " + key + ": needs .weight, .mean and .covariance");
    if (c.mean.size() != d)
      return O::failure(where + ": " + key + ".mean: " + std::to_string(c.mean.size()) + " numbers for " +
                        std::to_string(d) + " inputs");
    if (c.covariance.size() != d * d)
      return O::failure(where + ": " + key + ".covariance: " + std::to_string(c.covariance.size()) +
                        " numbers; " + std::to_string(d) + " inputs need " + std::to_string(d * d));
    p.joint.mixture.push_back(c);
  }
  for (size_t i = 0; i < specs.size(); ++i) {
    const std::string key = "input." + specs[i].name;
    const bool joint = in_joint(p, i);
    if (joint && seen.count(key)) return O::failure(where + ": " + key + ": also in joint.inputs");
    if (!joint && !seen.count(key)) return O::failure(where + ": " + key + " missing");
  }
  auto checked = check_proposal(specs, p);
  if (!checked.ok()) return O::failure(where + ": " + checked.error());
  return checked;
}

}  // namespace flotilla::verify
