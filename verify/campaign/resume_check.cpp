#include "verify/campaign/resume_check.h"

#include <unordered_map>

#include "verify/sil/trial_setup.h"

namespace flotilla::verify {

Status check_resumed_rows(const std::string& csv_path, const TrialTable& table, const Scenario& scenario,
                          uint64_t seed, const Proposal* proposal) {
  std::unordered_map<uint64_t, uint64_t> line_of;  // trial index -> its row's line
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const TrialRecord& r = table.rows[i];
    const uint64_t line = i < table.lines.size() ? table.lines[i] : 0;
    const std::string where = csv_path + ":" + std::to_string(line) + ": trial " + std::to_string(r.trial);
    if (auto [it, fresh] = line_of.emplace(r.trial, line); !fresh)
      return Status::error(where + " is already on line " + std::to_string(it->second) +
                           ": each trial index is one row");
    if (r.seed != seed)
      return Status::error(where + ": seed " + std::to_string(r.seed) + ", the campaign's is " +
                           std::to_string(seed));
    TrialInputs drawn;
    double weight = 1;
    const Status s = proposal != nullptr
                         ? draw_weighted_inputs(scenario, seed, r.trial, *proposal, drawn, weight)
                         : draw_trial_inputs(scenario, seed, r.trial, drawn);
    for (const auto& [name, found] : r.inputs) {
      std::string expected;  // run_trial() writes empty inputs when they cannot be drawn
      bool known = !s.ok();
      if (s.ok()) {
        for (const auto& [n, v] : drawn.values) {
          if (n == name) {
            expected = v.text();
            known = true;
            break;
          }
        }
      }
      if (known && found != expected)
        return Status::error(where + ": input " + name + " is \"" + found + "\", but (seed " +
                             std::to_string(seed) + ", trial " + std::to_string(r.trial) + ") draws \"" +
                             expected + "\"");
    }
  }
  return Status();
}

}  // namespace flotilla::verify
