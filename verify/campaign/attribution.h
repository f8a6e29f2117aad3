// Input attribution of a campaign: a logistic regression of failure on the trials' inputs (with squares and
// pairwise products), reduced by hierarchical backward elimination, scored by in-sample and stratified
// cross-validated ROC AUC. Error trials are left out.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kb/status.h"
#include "verify/campaign/trial_record.h"
#include "verify/stats/backward_elimination.h"
#include "verify/stats/design_matrix.h"
#include "verify/stats/logistic_regression.h"

namespace flotilla::verify {

/// How to attribute.
struct AttributionOptions {
  bool full = false;                ///< keep every term (no backward elimination)
  size_t folds = 5;                 ///< cross-validation folds, >= 2
  uint64_t seed = 1;                ///< fold assignment seed
  double threshold = 0.05;          ///< backward elimination p-value threshold, in (0, 1); also marks `*`
  bool main_effects = false;        ///< main effects only: no squares or pairwise products
  std::vector<std::string> inputs;  ///< the input columns to use (--inputs, attribute.inputs); empty: all
};

/// Below this many events (the rarer outcome) per model term a logistic fit is not to be trusted.
inline constexpr double kMinEventsPerTerm = 10;
/// An in-sample AUC more than this above the cross-validated one means the model fits noise.
inline constexpr double kMaxAucOptimism = 0.05;

/// The fitted model and its scores.
struct AttributionResult {
  DesignMatrix design;                   ///< the final model's columns
  LogisticFit fit;                       ///< the final fit
  std::vector<EliminationStep> removed;  ///< terms eliminated, in order (empty with full)
  size_t rows = 0, failures = 0;         ///< trials used and how many failed
  double in_sample_auc = 0.5;            ///< AUC of the fitted probabilities on the same trials
  std::optional<double> cv_auc;          ///< stratified k-fold AUC; nullopt when it could not be computed
  std::string cv_error;                  ///< why not
  double threshold = 0.05;               ///< the significance level terms are marked at (`*`)
  /// statsmodels Logit summary figures: log-likelihood of the intercept-only model, McFadden's pseudo R^2
  /// (1 - ll / ll_null), the likelihood-ratio statistic 2 (ll - ll_null) and its chi-square p-value with
  /// df_model degrees of freedom; df_resid = rows - terms.
  double ll_null = 0, pseudo_r2 = 0, llr = 0, llr_p_value = 1;
  size_t df_model = 0, df_resid = 0;
  std::vector<double> scores;  ///< per trial: out-of-fold probability (in-sample when no CV)
  std::vector<bool> labels;    ///< per trial: failed
  /// Why the fit is not to be trusted: separation, overfitting (in-sample AUC well above the
  /// cross-validated one), too few events per term. Empty: no reason found.
  std::vector<std::string> distrust;
};

/// Builds the input columns from the rows (numeric when every value is a finite number, else categorical;
/// only options.inputs when given, failing on a name the table lacks), fits, eliminates unless options.full,
/// and scores. Fails when fewer than 2 rows remain, only one outcome class is present, the second-order
/// model has more terms than there are trials (the message offers main_effects), or the fit fails (the
/// message is the fit's, e.g. dependent columns).
[[nodiscard]] Status attribute_failures(const TrialTable& table, const AttributionOptions& options,
                                        AttributionResult& out);

/// The normal quantile of a two-sided 95 % Wald interval (what statsmodels' conf_int() uses).
inline constexpr double kWald95 = 1.959963984540054;

/// attribution.csv: "term,beta,se,z,p,ci_low,ci_high" (95 % Wald interval) then one line per term.
std::string attribution_csv(const AttributionResult& r);

/// attribution_scaling.csv: "input,mean,sd": how each numeric input was standardised before the fit
/// (z = (value - mean) / sd, sd with ddof 1), so that the betas can be read in the inputs' own units.
std::string attribution_scaling_csv(const AttributionResult& r);

/// A statsmodels-style summary: N, model and residual degrees of freedom, method and convergence,
/// log-likelihood, LL-null, pseudo R^2, LLR p-value; the terms with beta, se, z, p and the 95 % interval
/// (`*` when p < threshold); the AUCs; the scaling; and whether the fit is to be trusted.
std::string attribution_text(const AttributionResult& r);

}  // namespace flotilla::verify
