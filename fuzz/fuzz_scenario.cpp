// Feeds arbitrary text to the verification scenario parser (parse_scenario, then check_scenario and every
// input's distribution spec), as `flotilla sil` and `flotilla verify` read a scenario file.
// Invariants: a scenario parsed without errors has its mission numbers within their documented bounds,
// distinct vehicle ids with known roles, and daemon settings that the daemon's own config accepts (unless
// they hold ${input}); an input spec that parses obeys its family's rules and draws values inside its
// support.
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "daemon/config.h"
#include "fuzz/fuzz_input.h"
#include "verify/sil/scenario.h"
#include "verify/stats/input_spec.h"

namespace {

using namespace flotilla;
using namespace flotilla::verify;

bool known_role(const std::string& r) {
  return r == "vip" || r == "photographer" || r == "protector" || r == "other";
}

void check_input(const std::string& name, const std::string& text) {
  const Outcome<InputSpec> spec = parse_input_spec(name, text);
  if (!spec.ok()) {
    FLOTILLA_FUZZ_CHECK(!spec.error().empty());
    return;
  }
  const InputSpec& s = spec.value();
  const CounterRng rng(7);
  for (uint64_t trial = 0; trial < 4; ++trial) {
    const InputValue v = draw_input(s, rng, trial, 0);
    switch (s.kind) {
      case InputKind::kUniform:
        FLOTILLA_FUZZ_CHECK(std::isfinite(s.a) && std::isfinite(s.b) && s.a < s.b);
        FLOTILLA_FUZZ_CHECK(!v.categorical && v.number >= s.a && v.number <= s.b);
        break;
      case InputKind::kNormal:
        FLOTILLA_FUZZ_CHECK(std::isfinite(s.a) && std::isfinite(s.b) && s.b > 0);
        FLOTILLA_FUZZ_CHECK(!v.categorical && !std::isnan(v.number));
        break;
      case InputKind::kInt:
        FLOTILLA_FUZZ_CHECK(std::floor(s.a) == s.a && std::floor(s.b) == s.b && s.a <= s.b);
        FLOTILLA_FUZZ_CHECK(!v.categorical && v.number >= s.a && v.number <= s.b &&
                            std::floor(v.number) == v.number);
        break;
      case InputKind::kChoice: {
        FLOTILLA_FUZZ_CHECK(!s.choices.empty());
        const std::set<std::string> distinct(s.choices.begin(), s.choices.end());
        FLOTILLA_FUZZ_CHECK(distinct.size() == s.choices.size());
        FLOTILLA_FUZZ_CHECK(v.categorical && distinct.count(v.label) == 1);
        break;
      }
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  Scenario s;
  std::vector<std::string> errors;
  parse_scenario(text, "fuzz.conf", s, errors);
  if (!errors.empty()) return 0;
  FLOTILLA_FUZZ_CHECK(s.duration_s >= 1 && s.duration_s <= 86400);
  FLOTILLA_FUZZ_CHECK(s.time_scale >= 0.1 && s.time_scale <= kMaxTimeScale);
  FLOTILLA_FUZZ_CHECK(!s.domain.empty());
  std::set<std::string> ids;
  for (const VehicleSpec& v : s.vehicles) {
    FLOTILLA_FUZZ_CHECK(ids.insert(v.id).second);
    FLOTILLA_FUZZ_CHECK(known_role(v.role));
    daemon::Config id_check;
    FLOTILLA_FUZZ_CHECK(id_check.set("agent.id", v.id).ok());
    for (const auto& [key, value] : v.settings) {
      if (value.find("${") != std::string::npos) continue;
      daemon::Config scratch;
      FLOTILLA_FUZZ_CHECK(scratch.set(key, value).ok());
    }
  }
  (void)check_scenario(s);
  for (const auto& [name, spec] : s.inputs) check_input(name, spec);
  return 0;
}
