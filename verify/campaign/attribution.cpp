#include "verify/campaign/attribution.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "verify/stats/cross_validation.h"
#include "verify/stats/roc_auc.h"

namespace flotilla::verify {
namespace {

bool finite_number(const std::string& t, double& v) {
  char* end = nullptr;
  v = std::strtod(t.c_str(), &end);
  return !t.empty() && *end == '\0' && std::isfinite(v);
}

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
    for (const TrialRecord* r : used) {
      double v = 0;
      if (!finite_number(r->inputs[i].second, v)) c.categorical = true;
      c.numbers.push_back(v);
      c.labels.push_back(r->inputs[i].second);
    }
    if (c.categorical) c.numbers.clear();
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
  auto design = build_design_matrix(columns);
  if (!design.ok()) return Status::error(design.error());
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
  std::string o = "term,beta,se,z,p\n";
  for (size_t i = 0; i < r.fit.names.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    o += r.fit.names[i] + "," + g(r.fit.coefficients(k)) + "," + g(r.fit.standard_errors(k)) + "," +
         g(r.fit.z_values(k)) + "," + g(r.fit.p_values(k)) + "\n";
  }
  return o;
}

std::string attribution_text(const AttributionResult& r) {
  char line[200];
  std::string o;
  std::snprintf(line, sizeof(line), "%-28s %11s %10s %8s %10s\n", "term", "beta", "se", "z", "p");
  o += line;
  for (size_t i = 0; i < r.fit.names.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    std::snprintf(line, sizeof(line), "%-28s %11.4f %10.4f %8.3f %10.3g%s\n", r.fit.names[i].c_str(),
                  r.fit.coefficients(k), r.fit.standard_errors(k), r.fit.z_values(k), r.fit.p_values(k),
                  r.fit.p_values(k) < 0.05 ? " *" : "");
    o += line;
  }
  std::snprintf(line, sizeof(line), "trials=%zu failures=%zu in_sample_auc=%.4f", r.rows, r.failures,
                r.in_sample_auc);
  o += line;
  o += r.cv_auc ? " cv_auc=" + g(*r.cv_auc) + "\n" : " cv_auc=n/a (" + r.cv_error + ")\n";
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
