#pragma once
// The importance-sampling proposal over a scenario's random inputs, fitted by the cross-entropy method
// (Rubinstein & Kroese, "The Cross-Entropy Method", 2004; de Boer et al., "A Tutorial on the Cross-Entropy
// Method", 2005). Inputs are independent under the scenario (the nominal density f), and stay independent
// under the proposal g: each input gets a defensive mixture g_i = lambda f_i + (1 - lambda) h_i (Hesterberg,
// "Weighted average importance sampling and defensive mixture distributions", 1995), so that its likelihood
// ratio f_i / g_i never exceeds 1 / lambda. h_i is a scaled Beta for uniform(a,b), a normal for
// normal(mu,sigma), and a categorical over the values for int(a,b) and choice(...).
// Optionally (`--ce-mixture K`) the normal inputs are drawn jointly instead, from a Gaussian mixture h_J
// with one defensive mixture for the block, g_J = lambda f_J + (1 - lambda) h_J: it follows a coupling of
// inputs and a failure region on both sides of their nominal values, which one normal per input cannot.
// Everything else random in a trial (wind, sensor noise, gossip faults) keeps its nominal distribution, so
// the weighted failure indicator f(x)/g(x) 1{fail} is an unbiased estimate of the failure probability.

#include <cstdint>
#include <string>
#include <vector>

#include "verify/stats/counter_rng.h"
#include "verify/stats/gaussian_mixture.h"
#include "verify/stats/input_spec.h"
#include "verify/stats/outcome.h"

namespace flotilla::verify {

/// The tilted part h_i of one input's proposal.
struct MarginalProposal {
  double alpha = 1.0, beta = 1.0;     ///< uniform inputs: Beta(alpha, beta) of (x - a) / (b - a)
  double mean = 0.0, sd = 1.0;        ///< normal inputs: Normal(mean, sd)
  std::vector<double> probabilities;  ///< int and choice inputs: one per value, in value order
};

/// Normal inputs drawn jointly: the tilted part h_J of their block's proposal.
struct JointProposal {
  std::vector<size_t> inputs;  ///< indices of normal input specs, ascending; empty: no joint block
  GaussianMixture mixture;     ///< over those inputs, in their own units
};

/// A proposal for every input of a scenario, in scenario order.
struct Proposal {
  double lambda = 0.1;                      ///< weight of the nominal density in each mixture, (0, 1]
  std::vector<MarginalProposal> marginals;  ///< one per input spec (a joint input's is unused)
  JointProposal joint;
};

/// One trial's inputs drawn from a proposal, and their likelihood ratio f(x) / g(x).
struct WeightedDraw {
  std::vector<InputValue> values;  ///< in scenario order
  double weight = 1.0;             ///< f(x) / g(x), in (0, lambda^-inputs]
};

/// The nominal proposal (every h_i = f_i): weights are all 1.
Proposal nominal_proposal(const std::vector<InputSpec>& specs, double lambda = 0.1);

/// `p` with every normal input of `specs` moved into one joint block, h_J = their nominal densities (one
/// Gaussian, diagonal). Unchanged when the scenario has no normal input.
Proposal with_joint_normals(const std::vector<InputSpec>& specs, Proposal p);

/// Checks a proposal against the specs (one marginal each, parameters finite and positive, probabilities
/// summing to 1 with one per value, lambda in (0, 1]). The message names the input.
Outcome<Proposal> check_proposal(const std::vector<InputSpec>& specs, const Proposal& proposal);

/// Draws trial `trial`'s inputs from `proposal` with counter-based streams of `rng` (input i uses draws i
/// and kMixtureDraw + i), so the same (seed, trial, proposal) always gives the same inputs. With the nominal
/// proposal and lambda 1 this is exactly draw_input().
WeightedDraw draw_from_proposal(const std::vector<InputSpec>& specs, const Proposal& proposal,
                                const CounterRng& rng, std::uint64_t trial);

/// f(x) / g(x) of given input values (e.g. read back from trials.csv); NaN if a value is outside the input's
/// support.
double likelihood_ratio(const std::vector<InputSpec>& specs, const Proposal& proposal,
                        const std::vector<InputValue>& values);

/// Draw index offset of the mixture-component choice of input i (far from the inputs' own indices). A joint
/// block makes its choice with the draw of its first input.
inline constexpr std::uint32_t kMixtureDraw = 0x10000;
/// Draw index of a joint block's choice of Gaussian component.
inline constexpr std::uint32_t kJointComponentDraw = 0x20000;

/// One sample of a cross-entropy iteration: its inputs and likelihood ratio under the proposal it was
/// drawn from.
struct CeSample {
  std::vector<InputValue> values;
  double weight = 1.0;
};

/// How fit_proposal() refits a joint block: `components` Gaussians (fit_gaussian_mixture()), with the elite's
/// likelihood ratios as weights, or unweighted.
struct JointFit {
  size_t components = 1;
  bool weighted = true;
};

/// The cross-entropy update: the weighted maximum-likelihood fit of each h_i to the `elite` samples
/// (weights = their likelihood ratios), by weighted moments for the Beta, weighted mean and standard
/// deviation for the normal, weighted frequencies for the categoricals; then smoothed,
/// v = smoothing * fitted + (1 - smoothing) * previous, so no value's probability collapses to 0. Inputs with
/// fewer than 2 distinct elite values keep their previous h_i. A joint block is refitted as `joint` says,
/// without smoothing (components of two fits do not correspond); with fewer than 2 distinct elite points it
/// keeps its previous h_J.
Proposal fit_proposal(const std::vector<InputSpec>& specs, const Proposal& previous,
                      const std::vector<CeSample>& elite, double smoothing = 0.7, JointFit joint = {});

/// The proposal as text, one `input.NAME = ...` line per input (beta(a, b) | normal(m, s) |
/// categorical(p1, ..., pk)) plus `lambda = L`, with every number to 17 significant digits. A joint block is
/// `joint.inputs = NAME, NAME, ...` and, per component K = 1, 2, ..., `joint.K.weight = W`,
/// `joint.K.mean = M1, M2, ...` and `joint.K.covariance = C11, C12, ...` (row-major), instead of its inputs'
/// `input.NAME` lines.
std::string format_proposal(const std::vector<InputSpec>& specs, const Proposal& proposal);

/// Parses format_proposal()'s text; `where` names the file in messages ("FILE:LINE: ...").
Outcome<Proposal> parse_proposal(const std::vector<InputSpec>& specs, const std::string& text,
                                 const std::string& where);

}  // namespace flotilla::verify
