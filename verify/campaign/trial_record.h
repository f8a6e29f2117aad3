// One row of a campaign's trials.csv: a trial's inputs and outcome figures, the CSV format, a reader that
// tolerates the torn last line a killed harness leaves, and an appender that flushes every row.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "kb/status.h"
#include "kb/unique_fd.h"

namespace flotilla::verify {

/// How a trial ended.
enum class TrialOutcome {
  kSuccess,  ///< ran to the end, the photographer got no picture and nothing collided
  kFailure,  ///< ran to the end and MissionOutcome.failed
  kError,    ///< the mission did not run to the end or could not be scored; never counted as a success
};

/// "success" | "failure" | "error".
const char* to_string(TrialOutcome outcome);

/// One trial. Columns of trials.csv: trial, seed, every input by name, outcome, first_failure_s (empty when
/// none), failure, exposed_s, covered_fraction, max_los_clearance_m, min_separation_m, longest_exposure_s,
/// collisions, collision_pairs, weight, digest, wall_s, error.
struct TrialRecord {
  uint64_t trial = 0;                                       ///< trial index
  uint64_t seed = 0;                                        ///< campaign seed
  std::vector<std::pair<std::string, std::string>> inputs;  ///< name -> value text, scenario order
  TrialOutcome outcome = TrialOutcome::kError;
  std::optional<double> first_failure_s;  ///< simulated time of the first failure
  std::string failure;                    ///< what failed then: picture|collision|picture+collision, or ""
  double exposed_s = 0;                   ///< simulated seconds the VIP was exposed
  double covered_fraction = 0;            ///< 1 - exposed / total
  double max_los_clearance_m = 0;         ///< best line-of-sight margin of the photographer (> 0: exposed)
  double min_separation_m = 0;            ///< closest approach of two vehicles
  double longest_exposure_s = 0;          ///< longest continuous exposure (a picture needs exposure_s)
  uint64_t collisions = 0;                ///< vehicle pairs that came within the collision distance
  std::string collision_pairs;            ///< which pairs: "a+b c+d" (collided_pair_names())
  double weight = 1;                      ///< likelihood ratio f/g of the inputs (1: drawn from the scenario)
  std::string digest;                     ///< truth_digest() of the mission (empty: none, or an old file)
  double wall_s = 0;                      ///< wall time of the trial (not part of the result)
  uint64_t ticks = 0, overruns = 0;       ///< loop figures summed over vehicles (not in trials.csv)
  std::string error;                      ///< why an error trial failed (any text: kb/csv.h quotes it)

  /// True when everything but wall_s agrees (the same result, possibly from another run).
  bool same_result(const TrialRecord& other) const;
};

/// The header line (no newline) for the given input names.
std::string trials_csv_header(const std::vector<std::string>& input_names);

/// One CSV line for `r` (no newline); inputs in r.inputs order.
std::string format_trial_row(const TrialRecord& r);

/// What read_trials_csv found.
struct TrialTable {
  std::vector<std::string> input_names;  ///< from the header
  std::vector<TrialRecord> rows;         ///< in file order
  std::vector<uint64_t> lines;           ///< the line of each row in the file (1 is the header)
  uint64_t valid_bytes = 0;              ///< length of the file up to the end of the last complete line
  bool torn_tail = false;                ///< the file ended inside a line (ignored)
  bool current_format = true;            ///< the header has today's columns (older files are not resumed)
};

/// Reads trials.csv by column name (older files lack longest_exposure_s, weight or digest: defaults). A
/// missing file gives an empty table (no header). A last line without its newline is a torn write and is
/// ignored; any other malformed line fails naming "FILE:LINE" and the column.
[[nodiscard]] Status read_trials_csv(const std::string& path, TrialTable& out);

/// Appends rows to trials.csv, one write(2) per row, so a SIGKILL loses at most the row being written.
class TrialCsvAppender {
 public:
  /// Opens `path`: creates it with the header when absent; otherwise truncates a torn tail at
  /// `valid_bytes` and checks that the existing header lists the same inputs (in today's format).
  [[nodiscard]] Status open(const std::string& path, const std::vector<std::string>& input_names,
                            const TrialTable& existing);
  /// Appends one row; fails naming the file on a short write.
  [[nodiscard]] Status append(const TrialRecord& r);

 private:
  std::string path_;
  UniqueFd fd_;
};

/// Writes a whole trials.csv (header + rows sorted by trial index), atomically (temp file + rename).
[[nodiscard]] Status write_trials_csv(const std::string& path, const std::vector<std::string>& input_names,
                                      const std::vector<TrialRecord>& rows);

}  // namespace flotilla::verify
