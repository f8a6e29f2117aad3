flotilla_add_test(verify_stats_test
  SOURCES
    backward_elimination_test.cpp
    counter_rng_test.cpp
    cross_validation_test.cpp
    design_matrix_test.cpp
    gaussian_mixture_test.cpp
    importance_sampling_test.cpp
    input_spec_test.cpp
    intervals_test.cpp
    logistic_regression_test.cpp
    python_runner.cpp
    roc_auc_test.cpp
    special_functions_test.cpp
    statsmodels_agreement_test.cpp
    stopping_rules_test.cpp
    trial_prefix_test.cpp
  LIBS flotilla_stats)
