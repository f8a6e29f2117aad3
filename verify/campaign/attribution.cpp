#include "verify/campaign/attribution.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "kb/csv.h"
#include "verify/stats/cross_validation.h"
#include "verify/stats/roc_auc.h"
#include "verify/stats/special_functions.h"

namespace flotilla::verify {
namespace {

bool finite_number(const std::string& t, double& v) {
  char* end = nullptr;
  v = std::strtod(t.c_str(), &end);
  return !t.empty() && *end == '\0' && std::isfinite(v);
}

/// True for a value no input kind writes: empty, or a number that is not finite ("nan", "inf"). A choice
/// label is never empty, and is read as a number only if it is one.
bool corrupt_value(const std::string& t) {
  if (t.empty()) return true;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  return *end == '\0' && !std::isfinite(v);
}

/// A categorical column that holds numbers and more distinct labels than a choice input has: a numeric
/// input with a few values that are not numbers (a file edited or written by other tools).
constexpr size_t kMaxChoiceLabels = 20;

std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

}  // namespace

Status attribute_failures(const TrialTable& table, const AttributionOptions& options,
                          AttributionResult& out) {
  out = AttributionResult{};
  if (options.folds < 2) return Status::error("--folds: must be at least 2");
  if (!(options.threshold > 0 && options.threshold < 1))
    return Status::error("--threshold: " + g(options.threshold) + " not in (0, 1)");
  std::vector<const TrialRecord*> used;
  for (const TrialRecord& r : table.rows) {
    if (r.outcome != TrialOutcome::kError) used.push_back(&r);
  }
  if (used.size() < 2) return Status::error("attribution needs at least 2 trials that are not errors");
  for (const std::string& name : options.inputs) {
    if (std::find(table.input_names.begin(), table.input_names.end(), name) == table.input_names.end()) {
      std::string known;
      for (const std::string& n : table.input_names) known += (known.empty() ? "" : ",") + n;
      return Status::error("--inputs: no input column \"" + name + "\" (the trials have " + known + ")");
    }
  }
  std::vector<InputColumn> columns;
  for (size_t i = 0; i < table.input_names.size(); ++i) {
    if (!options.inputs.empty() &&
        std::find(options.inputs.begin(), options.inputs.end(), table.input_names[i]) == options.inputs.end())
      continue;
    InputColumn c;
    c.name = table.input_names[i];
    const TrialRecord* first_label = nullptr;  // the first row whose value is not a number
    size_t numbers = 0;
    for (const TrialRecord* r : used) {
      const std::string& value = r->inputs[i].second;
      if (corrupt_value(value)) {
        return Status::error("trial " + std::to_string(r->trial) + ": input " + c.name + " is \"" + value +
                             "\", not a finite number");
      }
      double v = 0;
      if (finite_number(value, v)) {
        ++numbers;
      } else if (first_label == nullptr) {
        first_label = r;
      }
      c.numbers.push_back(v);
      c.labels.push_back(value);
    }
    c.categorical = first_label != nullptr;
    if (c.categorical) {
      std::vector<std::string> levels = c.labels;
      std::sort(levels.begin(), levels.end());
      const size_t distinct = static_cast<size_t>(std::unique(levels.begin(), levels.end()) - levels.begin());
      if (numbers > 0 && distinct > std::max(kMaxChoiceLabels, used.size() / 2)) {
        return Status::error("trial " + std::to_string(first_label->trial) + ": input " + c.name + " is \"" +
                             first_label->inputs[i].second + "\", not a number, where " +
                             std::to_string(numbers) + " other trials have numbers");
      }
      c.numbers.clear();
    } else {
      // Squares and products of the standardised values must stay finite (a value near 1e308 would not).
      double sum = 0;
      double sum2 = 0;
      for (double v : c.numbers) {
        sum += v;
        sum2 += v * v;
      }
      if (!std::isfinite(sum) || !std::isfinite(sum2)) {
        const auto widest = std::max_element(c.numbers.begin(), c.numbers.end(),
                                             [](double a, double b) { return std::abs(a) < std::abs(b); });
        const TrialRecord* r = used[static_cast<size_t>(widest - c.numbers.begin())];
        return Status::error("trial " + std::to_string(r->trial) + ": input " + c.name + " is " +
                             r->inputs[i].second + ", too large to fit");
      }
    }
    columns.push_back(std::move(c));
  }
  Eigen::VectorXd y(static_cast<Eigen::Index>(used.size()));
  for (size_t i = 0; i < used.size(); ++i) {
    const bool failed = used[i]->outcome == TrialOutcome::kFailure;
    y(static_cast<Eigen::Index>(i)) = failed ? 1.0 : 0.0;
    out.labels.push_back(failed);
    out.failures += failed;
  }
  out.rows = used.size();
  if (out.failures == 0 || out.failures == out.rows)
    return Status::error("attribution needs both outcomes: " + std::to_string(out.failures) +
                         " failures in " + std::to_string(out.rows) + " trials");
  DesignOptions design_options;
  design_options.squares = design_options.products = !options.main_effects;
  auto design = build_design_matrix(columns, design_options);
  if (!design.ok()) return Status::error(design.error());
  if (const size_t terms = design.value().terms.size(); terms > out.rows && !options.main_effects) {
    const auto& all = design.value().terms;
    const auto mains = std::count_if(all.begin(), all.end(), [](const DesignTerm& t) {
      return t.kind != TermKind::kSquare && t.kind != TermKind::kProduct;
    });
    return Status::error(std::to_string(out.rows) + " trials are too few for the " + std::to_string(terms) +
                         " terms of the second-order model: run more trials, or fit main effects only "
                         "(--main-effects, " +
                         std::to_string(mains) + " terms)");
  }
  if (options.full) {
    auto fit = fit_logistic_regression(design.value(), y);
    if (!fit.ok()) return Status::error(fit.error());
    out.design = design.value();
    out.fit = fit.value();
  } else {
    auto el = backward_eliminate(design.value(), y, options.threshold);
    if (!el.ok()) return Status::error(el.error());
    out.design = el.value().design;
    out.fit = el.value().fit;
    out.removed = el.value().removed;
  }
  out.threshold = options.threshold;
  const double rate = static_cast<double>(out.failures) / static_cast<double>(out.rows);
  out.ll_null = static_cast<double>(out.rows) * (rate * std::log(rate) + (1 - rate) * std::log1p(-rate));
  out.df_model = out.fit.names.size() - 1;
  out.df_resid = out.rows - out.fit.names.size();
  out.pseudo_r2 = 1 - out.fit.log_likelihood / out.ll_null;
  out.llr = 2 * (out.fit.log_likelihood - out.ll_null);
  out.llr_p_value =
      out.df_model > 0 ? chi_square_upper_tail(out.llr, static_cast<double>(out.df_model)) : 1.0;
  const Eigen::VectorXd p = predict_probabilities(out.design.x, out.fit.coefficients);
  std::vector<double> in_sample(p.data(), p.data() + p.size());
  if (auto auc = roc_auc(in_sample, out.labels); auc.ok()) out.in_sample_auc = auc.value();
  out.scores = in_sample;
  auto cv = cross_validated_auc(out.design, y, options.folds, options.seed);
  if (cv.ok()) {
    out.cv_auc = cv.value().auc;
    out.scores = cv.value().out_of_fold_probability;
  } else {
    out.cv_error = cv.error();
  }
  if (out.fit.method == FitMethod::kFirth || out.fit.separation_detected)
    out.distrust.push_back("separation: some terms predict the outcome (almost) perfectly");
  if (out.cv_auc && out.in_sample_auc - *out.cv_auc > kMaxAucOptimism)
    out.distrust.push_back("overfitting: in-sample AUC " + g(out.in_sample_auc) + " vs cross-validated " +
                           g(*out.cv_auc));
  const double events = static_cast<double>(std::min(out.failures, out.rows - out.failures));
  const double terms = static_cast<double>(std::max<size_t>(1, out.fit.names.size() - 1));
  if (events / terms < kMinEventsPerTerm)
    out.distrust.push_back("few events: " + g(events) + " of the rarer outcome for " + g(terms) +
                           " terms (under " + g(kMinEventsPerTerm) + " per term)");
  return Status();
}

std::string attribution_csv(const AttributionResult& r) {
  std::string o = "term,beta,se,z,p,ci_low,ci_high\n";
  for (size_t i = 0; i < r.fit.names.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const double beta = r.fit.coefficients(k), se = r.fit.standard_errors(k);
    o += csv_cell(r.fit.names[i]) + "," + g(beta) + "," + g(se) + "," + g(r.fit.z_values(k)) + "," +
         g(r.fit.p_values(k)) + "," + g(beta - kWald95 * se) + "," + g(beta + kWald95 * se) + "\n";
  }
  return o;
}

std::string attribution_scaling_csv(const AttributionResult& r) {
  std::string o = "input,mean,sd\n";
  for (const Standardization& s : r.design.scaling)
    o += csv_cell(s.input) + "," + g(s.mean) + "," + g(s.standard_deviation) + "\n";
  return o;
}

std::string attribution_text(const AttributionResult& r) {
  char line[240];
  std::string o;
  const char* method = r.fit.method == FitMethod::kFirth ? "Firth penalized ML" : "MLE";
  std::snprintf(line, sizeof(line),
                "Logit of failure: %s, %s after %d iterations\n"
                "No. observations: %-10zu Df model: %-6zu Df residuals: %zu\n"
                "Log-likelihood:   %-10.4f LL-null:  %-10.4f Pseudo R-squ.: %.4f\n"
                "LLR p-value:      %.4g\n",
                method, r.fit.converged ? "converged" : "NOT converged", r.fit.iterations, r.rows, r.df_model,
                r.df_resid, r.fit.log_likelihood, r.ll_null, r.pseudo_r2, r.llr_p_value);
  o += line;
  std::snprintf(line, sizeof(line), "%-28s %11s %10s %8s %10s %10s %10s\n", "term", "beta", "se", "z", "p",
                "[0.025", "0.975]");
  o += line;
  for (size_t i = 0; i < r.fit.names.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const double beta = r.fit.coefficients(k), se = r.fit.standard_errors(k);
    std::snprintf(line, sizeof(line), "%-28s %11.4f %10.4f %8.3f %10.3g %10.4f %10.4f%s\n",
                  r.fit.names[i].c_str(), beta, se, r.fit.z_values(k), r.fit.p_values(k), beta - kWald95 * se,
                  beta + kWald95 * se, r.fit.p_values(k) < r.threshold ? " *" : "");
    o += line;
  }
  o += "* p < " + g(r.threshold) + "\n";
  std::snprintf(line, sizeof(line), "trials=%zu failures=%zu in_sample_auc=%.4f", r.rows, r.failures,
                r.in_sample_auc);
  o += line;
  o += r.cv_auc ? " cv_auc=" + g(*r.cv_auc) + "\n" : " cv_auc=n/a (" + r.cv_error + ")\n";
  for (const Standardization& s : r.design.scaling)
    o += "scaling " + s.input + ": mean=" + g(s.mean) + " sd=" + g(s.standard_deviation) + "\n";
  for (const auto& step : r.removed) o += "removed " + step.term + " (p=" + g(step.p_value) + ")\n";
  for (const auto& d : r.design.dropped_inputs) o += "dropped input " + d + "\n";
  if (r.fit.method == FitMethod::kFirth || r.fit.separation_detected) {
    o += "WARNING: " + (r.fit.warning.empty() ? std::string("separation detected") : r.fit.warning) +
         (r.fit.method == FitMethod::kFirth ? " (Firth penalized estimates shown)" : "") + "\n";
  } else if (!r.fit.warning.empty()) {
    o += "WARNING: " + r.fit.warning + "\n";
  }
  if (r.distrust.empty()) {
    o += "fit: no sign of separation or overfitting\n";
  } else {
    o += "fit: NOT TO BE TRUSTED:";
    for (size_t i = 0; i < r.distrust.size(); ++i) o += (i ? "; " : " ") + r.distrust[i];
    o += "\n";
  }
  return o;
}

}  // namespace flotilla::verify
