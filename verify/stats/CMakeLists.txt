# flotilla_stats: the statistics of the verification harness (intervals, stopping rules, counter-based RNG,
# input specs, logistic regression with input attribution, ROC AUC and cross-validation). Eigen only.
add_library(flotilla_stats STATIC
  backward_elimination.cpp
  counter_rng.cpp
  cross_entropy.cpp
  cross_validation.cpp
  design_matrix.cpp
  gaussian_mixture.cpp
  importance_tally.cpp
  input_spec.cpp
  intervals.cpp
  logistic_regression.cpp
  proposal.cpp
  roc_auc.cpp
  special_functions.cpp
  stopping_rules.cpp
  trial_prefix.cpp
)
target_include_directories(flotilla_stats PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flotilla_stats PUBLIC Eigen3::Eigen PRIVATE flotilla_warnings)
