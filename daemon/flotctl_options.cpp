#include "daemon/flotctl_options.h"

#include <charconv>
#include <optional>
#include <string_view>

namespace flotilla::daemon {
namespace {

enum class Option { kHost, kPort, kKey, kTimeout, kHelp, kVersion, kHostDeprecated };

struct OptionSpec {
  Option id;
  char short_name;              // '\0': none
  std::string_view long_name;   // "": none
  std::string_view value_name;  // "": the option takes no value
  std::string_view help;
};

// One line per option: the parser and --help both read it.
constexpr OptionSpec kOptions[] = {
    {Option::kHost, 'h', "host", "HOST", "the shell's IPv4 address or host name (default 127.0.0.1)"},
    {Option::kPort, 'p', "port", "PORT", "the shell's UDP port (default 41000)"},
    {Option::kKey, '\0', "key", "FILE", "sign every request with this key (32 raw bytes, mode 0600 or 0400)"},
    {Option::kTimeout, '\0', "timeout-ms", "N",
     "wait this long for each reply (default 1000, at most 600000)"},
    {Option::kHelp, '?', "help", "", "print this and exit"},
    {Option::kVersion, '\0', "version", "", "print flotctl's version and exit"},
    {Option::kHostDeprecated, 'H', "", "HOST", "deprecated spelling of -h"},
};

const OptionSpec* find_short(char name) {
  for (const OptionSpec& o : kOptions) {
    if (o.short_name == name) return &o;
  }
  return nullptr;
}

const OptionSpec* find_long(std::string_view name) {
  for (const OptionSpec& o : kOptions) {
    if (!o.long_name.empty() && o.long_name == name) return &o;
  }
  return nullptr;
}

bool parse_int(const std::string& text, long long lo, long long hi, long long& out) {
  auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && p == text.data() + text.size() && out >= lo && out <= hi;
}

std::string needs_value(const OptionSpec& spec, const std::string& spelling) {
  std::string problem = spelling + " needs a value (" + std::string(spec.value_name) + ")";
  if (spelling == "-h") problem += "; help is --help";  // -h was help before it was the host
  return problem;
}

// Applies `spec`, typed as `spelling`, with its `value` ("" for an option without one).
std::string apply(const OptionSpec& spec, const std::string& spelling, const std::string& value,
                  FlotctlOptions& out) {
  long long n = 0;
  switch (spec.id) {
    case Option::kHost:
    case Option::kHostDeprecated:
      out.host = value;
      break;
    case Option::kPort:
      if (!parse_int(value, 1, 65535, n)) return spelling + " \"" + value + "\": want a port 1..65535";
      out.port = static_cast<uint16_t>(n);
      break;
    case Option::kKey:
      out.key_file = value;
      break;
    case Option::kTimeout:
      if (!parse_int(value, 1, kFlotctlMaxTimeoutMs, n)) {
        return spelling + " \"" + value + "\": want 1.." + std::to_string(kFlotctlMaxTimeoutMs);
      }
      out.timeout_ms = static_cast<int>(n);
      break;
    case Option::kHelp:
      out.help = true;
      break;
    case Option::kVersion:
      out.version = true;
      break;
  }
  return {};
}

// Takes `spec`'s value (the one `attached` to its word, else the next word args[++k]) and applies it.
std::string take(const OptionSpec& spec, const std::string& spelling, std::optional<std::string> attached,
                 std::span<const std::string> args, size_t& k, FlotctlOptions& out) {
  if (spec.value_name.empty()) {
    if (attached) return spelling + " takes no value";
    return apply(spec, spelling, "", out);
  }
  if (!attached) {
    if (k + 1 == args.size()) return needs_value(spec, spelling);
    attached = args[++k];
  }
  if (attached->empty()) return needs_value(spec, spelling);
  return apply(spec, spelling, *attached, out);
}

}  // namespace

std::string parse_flotctl_options(std::span<const std::string> args, FlotctlOptions& out) {
  size_t k = 0;
  for (; k < args.size(); ++k) {
    const std::string& word = args[k];
    if (word == "--") {
      ++k;
      break;
    }
    if (word.size() < 2 || word[0] != '-') break;  // the command's first word (a lone "-" is a word too)
    if (word[1] == '-') {                          // --name or --name=value
      const size_t eq = word.find('=');
      const std::string spelling = word.substr(0, eq);
      const OptionSpec* spec = find_long(std::string_view(spelling).substr(2));
      if (spec == nullptr) return "unknown option " + spelling;
      std::optional<std::string> attached;
      if (eq != std::string::npos) attached = word.substr(eq + 1);
      if (std::string problem = take(*spec, spelling, attached, args, k, out); !problem.empty())
        return problem;
      continue;
    }
    for (size_t c = 1; c < word.size(); ++c) {  // short options: "-p 41000", "-p41000", a cluster "-?"
      const std::string spelling = {'-', word[c]};
      const OptionSpec* spec = find_short(word[c]);
      if (spec == nullptr) return "unknown option " + spelling;
      const bool takes_value = !spec->value_name.empty();
      std::optional<std::string> attached;
      if (takes_value && c + 1 < word.size()) attached = word.substr(c + 1);
      if (std::string problem = take(*spec, spelling, attached, args, k, out); !problem.empty())
        return problem;
      if (takes_value) break;  // the rest of the word, or the next word, was its value
    }
  }
  for (; k < args.size(); ++k) {
    if (!out.command.empty()) out.command.push_back(' ');
    out.command += args[k];
  }
  return {};
}

std::string flotctl_options_help() {
  constexpr size_t kHelpColumn = 20;
  std::string text;
  for (const OptionSpec& o : kOptions) {
    std::string names;
    if (o.short_name != '\0') names = {'-', o.short_name};
    if (!o.long_name.empty()) names.append(names.empty() ? "    --" : ", --").append(o.long_name);
    if (!o.value_name.empty()) names.append(" ").append(o.value_name);
    text.append("  ").append(names);
    text.append(names.size() < kHelpColumn ? kHelpColumn - names.size() : 1, ' ');
    text.append(o.help).append("\n");
  }
  return text;
}

}  // namespace flotilla::daemon
