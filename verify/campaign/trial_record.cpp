#include "verify/campaign/trial_record.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "hal/number_text.h"
#include "kb/csv.h"
#include "verify/campaign/atomic_write.h"

namespace flotilla::verify {
namespace {

const std::vector<std::string> kLeading = {"trial", "seed"};
// The columns after the inputs, in the order written today.
const std::vector<std::string> kTrailing = {"outcome",          "first_failure_s",
                                            "failure",          "exposed_s",
                                            "covered_fraction", "max_los_clearance_m",
                                            "min_separation_m", "longest_exposure_s",
                                            "collisions",       "collision_pairs",
                                            "weight",           "digest",
                                            "wall_s",           "error"};
// Columns that files written by older versions lack (read with their defaults; such files are not resumed).
const std::vector<std::string> kOptional = {"failure", "longest_exposure_s", "collision_pairs", "weight",
                                            "digest"};

std::string num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

// Likelihood ratios keep every bit (the estimate sums them); 1 (crude Monte Carlo) stays "1".
std::string weight_text(double w) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", w);
  return buf;
}

// The whole cell as a number in the writer's forms (%g text, "inf", "-inf", "nan"). from_chars, not strtod:
// strtod stopped at an embedded NUL ("7\0junk" read as 7) and skipped leading spaces.
bool parse_double(const std::string& t, double& v) {
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  return !t.empty() && ec == std::errc() && end == t.data() + t.size();
}

// The whole cell as plain decimal digits within uint64 (strtoull took " -1" as 2^64-1, "+5" as 5 and clamped
// an overflow to 2^64-1: resume would trust such an index).
bool parse_u64(const std::string& t, uint64_t& v) {
  const std::optional<uint64_t> n = hal::parse_unsigned(t);
  if (n) v = *n;
  return n.has_value();
}

Status write_all(int fd, const std::string& text, const std::string& path) {
  size_t done = 0;
  while (done < text.size()) {
    ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return Status::error(path + ": write failed: " + std::strerror(errno));
    done += static_cast<size_t>(n);
  }
  return Status();
}

}  // namespace

const char* to_string(TrialOutcome outcome) {
  switch (outcome) {
    case TrialOutcome::kSuccess:
      return "success";
    case TrialOutcome::kFailure:
      return "failure";
    case TrialOutcome::kError:
      return "error";
  }
  return "error";
}

bool TrialRecord::same_result(const TrialRecord& o) const {
  TrialRecord a = *this, b = o;
  a.wall_s = b.wall_s = 0;
  return format_trial_row(a) == format_trial_row(b);
}

std::string trials_csv_header(const std::vector<std::string>& input_names) {
  std::string h;
  for (const auto& n : kLeading) h += n + ",";
  for (const auto& n : input_names) h += csv_cell(n) + ",";
  for (size_t i = 0; i < kTrailing.size(); ++i) h += kTrailing[i] + (i + 1 < kTrailing.size() ? "," : "");
  return h;
}

std::string format_trial_row(const TrialRecord& r) {
  std::string o = std::to_string(r.trial) + "," + std::to_string(r.seed) + ",";
  for (const auto& [name, value] : r.inputs) o += csv_cell(value) + ",";
  o += std::string(to_string(r.outcome)) + ",";
  o += (r.first_failure_s ? num(*r.first_failure_s) : "") + "," + csv_cell(r.failure) + ",";
  o += num(r.exposed_s) + "," + num(r.covered_fraction) + "," + num(r.max_los_clearance_m) + "," +
       num(r.min_separation_m) + "," + num(r.longest_exposure_s) + "," + std::to_string(r.collisions) + "," +
       csv_cell(r.collision_pairs) + "," + weight_text(r.weight) + "," + csv_cell(r.digest) + "," +
       num(r.wall_s) + "," + csv_cell(r.error);
  return o;
}

Status read_trials_csv(const std::string& path, TrialTable& out) {
  out = TrialTable{};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status();
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  size_t pos = 0, line_no = 0;
  std::vector<std::string> header;
  std::map<std::string, size_t> column;  // output column name -> position
  std::vector<std::string> f;
  while (pos < text.size()) {
    size_t next = pos;
    const CsvRecord read = read_csv_record(text, next, f);
    if (read == CsvRecord::kTorn) {
      out.torn_tail = true;  // a write cut short by a kill: ignored, truncated by the appender
      break;
    }
    ++line_no;
    const std::string where = path + ":" + std::to_string(line_no);
    if (read == CsvRecord::kBadQuote) return Status::error(where + ": a stray double quote");
    if (line_no == 1) {
      // trial, seed, the inputs, then "outcome" and the output columns by name (older files lack some).
      const auto outcome = std::find(f.begin(), f.end(), "outcome");
      if (f.size() < 3 || f[0] != "trial" || f[1] != "seed" || outcome == f.end())
        return Status::error(where + ": not a trials.csv header (expected " + trials_csv_header({}) + ")");
      out.input_names.assign(f.begin() + 2, outcome);
      for (auto it = outcome; it != f.end(); ++it) {
        if (std::find(kTrailing.begin(), kTrailing.end(), *it) == kTrailing.end())
          return Status::error(where + ": unknown column \"" + *it + "\"");
        if (!column.emplace(*it, static_cast<size_t>(it - f.begin())).second)
          return Status::error(where + ": column \"" + *it + "\" twice");
      }
      for (const std::string& c : kTrailing) {
        if (!column.count(c) && std::find(kOptional.begin(), kOptional.end(), c) == kOptional.end())
          return Status::error(where + ": column \"" + c + "\" missing");
      }
      out.current_format = std::equal(outcome, f.end(), kTrailing.begin(), kTrailing.end());
      header = f;
    } else {
      if (f.size() != header.size())
        return Status::error(where + ": " + std::to_string(f.size()) + " columns, the header has " +
                             std::to_string(header.size()));
      TrialRecord r;
      auto bad = [&](const std::string& col, const std::string& v) {
        return Status::error(where + ": " + col + ": \"" + v + "\" is not valid");
      };
      auto cell = [&](const std::string& name) -> const std::string* {
        auto it = column.find(name);
        return it == column.end() ? nullptr : &f[it->second];
      };
      auto read_double = [&](const std::string& name, double& into) {
        const std::string* c = cell(name);
        return c == nullptr || parse_double(*c, into);
      };
      if (!parse_u64(f[0], r.trial)) return bad("trial", f[0]);
      if (!parse_u64(f[1], r.seed)) return bad("seed", f[1]);
      for (size_t i = 0; i < out.input_names.size(); ++i) r.inputs.emplace_back(out.input_names[i], f[2 + i]);
      const std::string& oc = *cell("outcome");
      if (oc == "success") {
        r.outcome = TrialOutcome::kSuccess;
      } else if (oc == "failure") {
        r.outcome = TrialOutcome::kFailure;
      } else if (oc == "error") {
        r.outcome = TrialOutcome::kError;
      } else {
        return bad("outcome", oc);
      }
      if (const std::string& ff = *cell("first_failure_s"); !ff.empty()) {
        double v = 0;
        if (!parse_double(ff, v)) return bad("first_failure_s", ff);
        r.first_failure_s = v;
      }
      const std::pair<const char*, double*> doubles[] = {{"exposed_s", &r.exposed_s},
                                                         {"covered_fraction", &r.covered_fraction},
                                                         {"max_los_clearance_m", &r.max_los_clearance_m},
                                                         {"min_separation_m", &r.min_separation_m},
                                                         {"longest_exposure_s", &r.longest_exposure_s},
                                                         {"weight", &r.weight},
                                                         {"wall_s", &r.wall_s}};
      for (const auto& [name, into] : doubles) {
        if (!read_double(name, *into)) return bad(name, *cell(name));
      }
      if (!(r.weight > 0) || !std::isfinite(r.weight)) return bad("weight", *cell("weight"));
      if (!parse_u64(*cell("collisions"), r.collisions)) return bad("collisions", *cell("collisions"));
      if (const std::string* d = cell("digest")) r.digest = *d;
      if (const std::string* c = cell("collision_pairs")) r.collision_pairs = *c;
      if (const std::string* kind = cell("failure")) {
        if (!kind->empty() && *kind != "picture" && *kind != "collision" && *kind != "picture+collision")
          return bad("failure", *kind);
        r.failure = *kind;
      }
      r.error = *cell("error");
      out.rows.push_back(std::move(r));
      out.lines.push_back(line_no);
    }
    pos = next;
    out.valid_bytes = pos;
  }
  return Status();
}

Status TrialCsvAppender::open(const std::string& path, const std::vector<std::string>& input_names,
                              const TrialTable& existing) {
  path_ = path;
  const bool fresh = existing.input_names.empty() && existing.valid_bytes == 0;
  if (!fresh && !existing.current_format) {
    return Status::error(path +
                         ": written by an older flotilla (other columns; its trials are not "
                         "reproducible by this one): use another --out");
  }
  if (!fresh && existing.input_names != input_names) {
    return Status::error(path + ": its inputs (" + trials_csv_header(existing.input_names) +
                         ") differ from the scenario's (" + trials_csv_header(input_names) + ")");
  }
  fd_.reset(::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644));
  if (!fd_) return Status::error(path + ": cannot open: " + std::strerror(errno));
  if (::ftruncate(fd_.get(), static_cast<off_t>(existing.valid_bytes)) != 0)
    return Status::error(path + ": cannot truncate the torn last line: " + std::strerror(errno));
  if (::lseek(fd_.get(), 0, SEEK_END) < 0) return Status::error(path + ": cannot seek");
  if (fresh) return write_all(fd_.get(), trials_csv_header(input_names) + "\n", path_);
  return Status();
}

Status TrialCsvAppender::append(const TrialRecord& r) {
  if (!fd_) return Status::error(path_ + ": not open");
  return write_all(fd_.get(), format_trial_row(r) + "\n", path_);
}

Status write_trials_csv(const std::string& path, const std::vector<std::string>& input_names,
                        const std::vector<TrialRecord>& rows) {
  std::vector<const TrialRecord*> sorted;
  for (const auto& r : rows) sorted.push_back(&r);
  std::sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->trial < b->trial; });
  std::string text = trials_csv_header(input_names) + "\n";
  for (const TrialRecord* r : sorted) text += format_trial_row(*r) + "\n";
  return write_file_atomically(path, text);
}

}  // namespace flotilla::verify
