// Compares `flotilla attribute`'s whole statsmodels-style summary with statsmodels itself on a real
// campaign's trials.csv (tests/verify_campaign/data/boats-tight-short-300.csv, see data/README.md): the test
// fits the full second-order model in C++, lets pandas + statsmodels build and fit the same model from the
// same file, and compares every summary field and every term's beta, se, z, p and 95 % interval.
#include <cmath>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/verify_stats/python_runner.h"
#include "verify/campaign/attribution.h"
#include "verify/campaign/trial_record.h"

namespace flotilla::verify {
namespace {

constexpr const char* kTrials = FLOTILLA_SOURCE_DIR "/tests/verify_campaign/data/boats-tight-short-300.csv";

constexpr const char* kScript = R"PY(
import numpy as np, pandas as pd, statsmodels.api as sm
data = pd.read_csv("@CSV@")
data = data[data["outcome"] != "error"]
names = list(data.columns[2:list(data.columns).index("outcome")])
z = {n: (data[n] - data[n].mean()) / data[n].std(ddof=1) for n in names}
cols = {"const": np.ones(len(data))}
for n in names:
    cols[n] = z[n]
if @SECOND_ORDER@:
    for n in names:
        cols[n + "^2"] = z[n] ** 2
    for i in range(len(names)):
        for j in range(i + 1, len(names)):
            cols[names[i] + "*" + names[j]] = z[names[i]] * z[names[j]]
X = pd.DataFrame(cols)
y = (data["outcome"] == "failure").astype(float)
fit = sm.Logit(y, X).fit(method="newton", tol=1e-14, maxiter=200, disp=0)
print("nobs", repr(float(fit.nobs)))
print("df_model", repr(float(fit.df_model)))
print("df_resid", repr(float(fit.df_resid)))
print("llf", repr(float(fit.llf)))
print("llnull", repr(float(fit.llnull)))
print("prsquared", repr(float(fit.prsquared)))
print("llr_pvalue", repr(float(fit.llr_pvalue)))
print("converged", repr(float(fit.mle_retvals["converged"])))
ci = fit.conf_int(alpha=0.05)
for name in X.columns:
    print("term", name, repr(float(fit.params[name])), repr(float(fit.bse[name])), repr(float(fit.tvalues[name])),
          repr(float(fit.pvalues[name])), repr(float(ci.loc[name, 0])), repr(float(ci.loc[name, 1])))
)PY";

struct Reference {
  std::map<std::string, double> summary;
  std::map<std::string, std::vector<double>> terms;  // beta, se, z, p, ci_low, ci_high
};

Reference run_statsmodels(bool second_order) {
  std::string script = kScript;
  script.replace(script.find("@CSV@"), 5, kTrials);
  script.replace(script.find("@SECOND_ORDER@"), 14, second_order ? "True" : "False");
  const auto run = testing::run_python(script);
  Reference ref;
  EXPECT_TRUE(run.has_value());
  if (!run) return ref;
  EXPECT_EQ(run->exit_code, 0) << run->out;
  std::istringstream lines(run->out);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string key, name;
    words >> key;
    if (key == "term") {
      words >> name;
      std::vector<double> v(6);
      for (double& x : v) words >> x;
      ref.terms[name] = v;
    } else {
      words >> ref.summary[key];
    }
  }
  return ref;
}

// Relative agreement, or absolute for values near zero (p-values of 1e-20 differ only in noise).
void expect_close(double ours, double theirs, const std::string& what) {
  EXPECT_NEAR(ours, theirs, std::max(1e-6 * std::abs(theirs), 1e-10)) << what;
}

void check_against_statsmodels(bool second_order) {
  if (!testing::statsmodels_available()) GTEST_SKIP() << "/usr/bin/python3 with statsmodels is not available";
  TrialTable table;
  ASSERT_TRUE(read_trials_csv(kTrials, table).ok());
  ASSERT_GE(table.rows.size(), 300u);
  AttributionOptions options;
  options.full = true;
  options.main_effects = !second_order;
  AttributionResult r;
  ASSERT_TRUE(attribute_failures(table, options, r).ok());
  ASSERT_EQ(r.fit.method, FitMethod::kMaximumLikelihood) << "the data must not separate for this comparison";
  const Reference ref = run_statsmodels(second_order);
  ASSERT_EQ(ref.terms.size(), r.fit.names.size());
  expect_close(static_cast<double>(r.rows), ref.summary.at("nobs"), "nobs");
  expect_close(static_cast<double>(r.df_model), ref.summary.at("df_model"), "df_model");
  expect_close(static_cast<double>(r.df_resid), ref.summary.at("df_resid"), "df_resid");
  expect_close(r.fit.log_likelihood, ref.summary.at("llf"), "llf");
  expect_close(r.ll_null, ref.summary.at("llnull"), "llnull");
  expect_close(r.pseudo_r2, ref.summary.at("prsquared"), "prsquared");
  expect_close(r.llr_p_value, ref.summary.at("llr_pvalue"), "llr_pvalue");
  EXPECT_EQ(r.fit.converged, ref.summary.at("converged") == 1.0);
  for (size_t i = 0; i < r.fit.names.size(); ++i) {
    const std::string& name = r.fit.names[i];
    ASSERT_EQ(ref.terms.count(name), 1u) << "statsmodels has no column " << name;
    const auto& t = ref.terms.at(name);
    const auto k = static_cast<Eigen::Index>(i);
    const double beta = r.fit.coefficients(k), se = r.fit.standard_errors(k);
    expect_close(beta, t[0], name + " beta");
    expect_close(se, t[1], name + " se");
    expect_close(r.fit.z_values(k), t[2], name + " z");
    expect_close(r.fit.p_values(k), t[3], name + " p");
    expect_close(beta - kWald95 * se, t[4], name + " ci_low");
    expect_close(beta + kWald95 * se, t[5], name + " ci_high");
  }
  // The CSV carries the same interval, and the text summary names every field.
  EXPECT_NE(attribution_csv(r).find("term,beta,se,z,p,ci_low,ci_high\n"), std::string::npos);
  const std::string text = attribution_text(r);
  for (const char* field : {"No. observations", "Df model", "Df residuals", "Log-likelihood", "LL-null",
                            "Pseudo R-squ.", "LLR p-value", "converged", "[0.025", "0.975]"})
    EXPECT_NE(text.find(field), std::string::npos) << field;
}

// Tests the second-order model (const, main effects, squares, pairwise products) on the campaign.
TEST(StatsmodelsAgreement, AttributeSummaryOnACampaign) {
  check_against_statsmodels(true);
}

// Tests the main-effects model (--main-effects) on the same campaign.
TEST(StatsmodelsAgreement, AttributeMainEffectsSummaryOnACampaign) {
  check_against_statsmodels(false);
}

}  // namespace
}  // namespace flotilla::verify
