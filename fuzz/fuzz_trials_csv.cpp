// Feeds arbitrary files to the trials.csv reader that `flotilla verify --resume` trusts (read_trials_csv; the
// bytes go through a file in /dev/shm, as the reader takes a path).
// Invariants: valid_bytes ends at a line end within the file, and a torn tail is reported exactly when bytes
// follow it; the trial and seed cells of an accepted row are plain decimal digits (no sign, space or
// overflow: resume trusts them as indices); the rows written back with today's header re-read to the same
// rows (the writer and the reader agree), and formatting is a fixpoint after one round.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "fuzz/fuzz_input.h"
#include "verify/campaign/trial_record.h"

namespace {

using namespace flotilla::verify;

std::string temp_path() {
  return "/dev/shm/fuzz_trials_csv." + std::to_string(::getpid());
}

void write_file(const std::string& path, const std::string& text) {
  FILE* f = std::fopen(path.c_str(), "wb");
  FLOTILLA_FUZZ_CHECK(f != nullptr);
  FLOTILLA_FUZZ_CHECK(std::fwrite(text.data(), 1, text.size(), f) == text.size());
  std::fclose(f);
}

bool plain_digits(const std::string& cell, uint64_t value) {
  if (cell.empty()) return false;
  for (const char c : cell) {
    if (c < '0' || c > '9') return false;
  }
  // Leading zeros are harmless; the digits must name the value (no wrap on overflow).
  const size_t nz = cell.find_first_not_of('0');
  return (nz == std::string::npos ? std::string("0") : cell.substr(nz)) == std::to_string(value);
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> f;
  size_t b = 0;
  for (;;) {
    const size_t c = line.find(',', b);
    f.push_back(line.substr(b, c == std::string::npos ? std::string::npos : c - b));
    if (c == std::string::npos) return f;
    b = c + 1;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = temp_path();
  const std::string text(reinterpret_cast<const char*>(data), size);
  write_file(path, text);
  TrialTable table;
  const flotilla::Status s = read_trials_csv(path, table);
  ::unlink(path.c_str());  // no file is left behind in /dev/shm, whatever the outcome
  if (!s.ok()) {
    FLOTILLA_FUZZ_CHECK(!s.message().empty());
    return 0;
  }
  FLOTILLA_FUZZ_CHECK(table.valid_bytes <= text.size());
  FLOTILLA_FUZZ_CHECK(table.valid_bytes == 0 || text[table.valid_bytes - 1] == '\n');
  FLOTILLA_FUZZ_CHECK(table.torn_tail == (table.valid_bytes < text.size()));

  // Row i is line i + 2 of the file: check the index cells as written.
  size_t pos = text.find('\n') + 1;
  for (const TrialRecord& r : table.rows) {
    const size_t nl = text.find('\n', pos);
    const std::vector<std::string> f = cells(text.substr(pos, nl - pos));
    FLOTILLA_FUZZ_CHECK(plain_digits(f[0], r.trial));
    FLOTILLA_FUZZ_CHECK(plain_digits(f[1], r.seed));
    pos = nl + 1;
  }

  std::string again = trials_csv_header(table.input_names) + "\n";
  for (const TrialRecord& r : table.rows) again += format_trial_row(r) + "\n";
  write_file(path, again);
  TrialTable reread;
  const bool reread_ok = read_trials_csv(path, reread).ok();
  ::unlink(path.c_str());
  FLOTILLA_FUZZ_CHECK(reread_ok);
  FLOTILLA_FUZZ_CHECK(reread.current_format && !reread.torn_tail);
  FLOTILLA_FUZZ_CHECK(reread.input_names == table.input_names);
  FLOTILLA_FUZZ_CHECK(reread.rows.size() == table.rows.size());
  for (size_t i = 0; i < table.rows.size(); ++i) {
    FLOTILLA_FUZZ_CHECK(format_trial_row(reread.rows[i]) == format_trial_row(table.rows[i]));
  }
  return 0;
}
