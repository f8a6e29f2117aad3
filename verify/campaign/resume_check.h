// What a resumed campaign checks in the trials.csv it continues: each trial index once, and each row's
// inputs exactly what (seed, index) draws, so a hand-edited or mixed-up file cannot bias the estimate.
#pragma once

#include <cstdint>
#include <string>

#include "kb/status.h"
#include "verify/campaign/trial_record.h"
#include "verify/sil/scenario.h"
#include "verify/stats/proposal.h"

namespace flotilla::verify {

/// Checks every row of `table` (read from `csv_path`) before a campaign with seed `seed` over `scenario`
/// (drawn from `proposal`, or from the scenario when null) resumes it. Fails with "FILE:LINE: ..." on the
/// first row whose trial index another row already has (naming that row's line), whose seed is not `seed`,
/// or whose inputs differ from what draw_trial_inputs() / draw_weighted_inputs() give for (seed, index)
/// (naming the input, the value found and the value drawn; a row of a trial whose inputs could not be drawn
/// has them empty). Input columns the scenario does not have are left to TrialCsvAppender::open().
[[nodiscard]] Status check_resumed_rows(const std::string& csv_path, const TrialTable& table,
                                        const Scenario& scenario, uint64_t seed, const Proposal* proposal);

}  // namespace flotilla::verify
