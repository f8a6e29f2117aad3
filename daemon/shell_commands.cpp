#include "daemon/shell_commands.h"

#include <algorithm>
#include <array>
#include <optional>
#include <variant>
#include <vector>

#include "kb/value_text.h"

namespace flotilla::daemon {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// Splits off the first word of `s` (leading blanks skipped); `s` keeps the trimmed rest.
std::string_view take_word(std::string_view& s) {
  s = trim(s);
  size_t end = 0;
  while (end < s.size() && !is_space(s[end])) ++end;
  std::string_view word = s.substr(0, end);
  s = trim(s.substr(end));
  return word;
}

std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  while (!(s = trim(s)).empty()) out.push_back(take_word(s));
  return out;
}

std::string usage_error(std::string_view name) {
  return shell_error("usage: " + std::string(find_shell_command(name)->usage));
}

std::string key_problem(std::string_view key) {
  std::string_view why = kb::key_error(key);
  if (why.empty()) return {};
  return shell_error("key " + kb::quote_text(key) + ": " + std::string(why));
}

std::string handle_get(ShellContext& ctx, std::string_view args) {
  auto w = words(args);
  if (w.size() != 1) return usage_error("get");
  if (auto bad = key_problem(w[0]); !bad.empty()) return bad;
  auto value = ctx.kb.get(w[0]);
  if (!value) return shell_error("no such key: " + std::string(w[0]));
  return std::string(w[0]) + "=" + kb::format_value(*value) + "\n";
}

std::string more_line(std::string_view prefix, std::string_view last_key) {
  std::string line = "more=list ";
  if (!prefix.empty()) line.append(prefix).append(" ");
  return line.append("after ").append(last_key).append("\n");
}

std::string handle_list(ShellContext& ctx, std::string_view args) {
  auto w = words(args);
  std::string_view prefix;
  std::string_view after;
  bool has_after = false;
  if (w.size() == 1) {
    prefix = w[0];
  } else if (w.size() == 2 && w[0] == "after") {
    after = w[1];
    has_after = true;
  } else if (w.size() == 3 && w[1] == "after") {
    prefix = w[0];
    after = w[2];
    has_after = true;
  } else if (!w.empty()) {
    return usage_error("list");
  }
  const std::vector<kb::Record> records = ctx.kb.records(prefix);
  auto it = records.begin();
  if (has_after) {
    it = std::upper_bound(records.begin(), records.end(), after,
                          [](std::string_view k, const kb::Record& r) { return k < r.key; });
  }
  // Each line is added only if, should a next one not fit, the "more=" line still fits after it.
  std::string reply;
  for (; it != records.end(); ++it) {
    std::string line = it->key + "=" + kb::format_value(it->value) + "\n";
    if (line.size() > kMaxListLineBytes) {
      line =
          it->key + "=<too long for list: " + std::to_string(line.size() - it->key.size() - 2) + " bytes>\n";
    }
    const bool last = std::next(it) == records.end();
    const size_t reserve = last ? 0 : more_line(prefix, it->key).size();
    // A page's first line always fits: kMaxListLineBytes plus the longest more= line is under a datagram.
    if (!reply.empty() && reply.size() + line.size() + reserve > kMaxShellDatagramBytes) {
      return reply + more_line(prefix, std::prev(it)->key);
    }
    reply += line;
  }
  return reply;
}

// Why the shell may not write (set or delete) `key`: malformed, or the daemon writes it itself. Empty if it
// may.
std::string write_problem(ShellContext& ctx, std::string_view key) {
  if (auto bad = key_problem(key); !bad.empty()) return bad;
  if (ctx.hooks.owned_key) {
    if (const std::string why = ctx.hooks.owned_key(key); !why.empty())
      return shell_error("key " + kb::quote_text(key) + ": " + why);
  }
  return {};
}

std::string handle_set(ShellContext& ctx, std::string_view args) {
  std::string_view rest = args;
  std::string_view key = take_word(rest);
  if (key.empty() || rest.empty()) return usage_error("set");
  if (auto bad = write_problem(ctx, key); !bad.empty()) return bad;
  kb::Value value;
  if (Status s = kb::parse_value(rest, value); !s.ok()) return shell_error(s.message());
  // Readers of a key expect the type it has (get_double() of a string is nothing): a write that changes it
  // would look done and then be ignored. (A remote record may still change a type: the fleet's merge rule.)
  if (const std::optional<kb::Value> held = ctx.kb.get(key);
      held && kb::type_of(*held) != kb::type_of(value)) {
    std::string hint;  // integers written to a double key: show the double spelling
    if (const auto* i = std::get_if<int64_t>(&value); i && std::holds_alternative<double>(*held)) {
      hint = " (write " + kb::format_value(kb::Value(static_cast<double>(*i))) + ")";
    } else if (const auto* a = std::get_if<std::vector<int64_t>>(&value);
               a && std::holds_alternative<std::vector<double>>(*held)) {
      hint = " (write " + kb::format_value(kb::Value(std::vector<double>(a->begin(), a->end()))) + ")";
    }
    return shell_error(
        "key " + kb::quote_text(key) + " holds " + std::string(kb::type_name(kb::type_of(*held))) + ", not " +
        std::string(kb::type_name(kb::type_of(value))) + ": set may not change a key's type" + hint);
  }
  const std::string text = kb::format_value(value);
  if (Status s = ctx.kb.set(key, std::move(value)); !s.ok()) return shell_error(s.message());
  // Written: the reply must say so even when the echo cannot fit one datagram (an ERR would say it failed).
  std::string reply = std::string(key) + "=" + text + "\n";
  if (reply.size() > kMaxShellDatagramBytes) {
    reply = std::string(key) + "=<written, too long to echo: " + std::to_string(text.size()) + " bytes>\n";
  }
  return reply;
}

// A deletion is a write of a tombstone (docs/KB.md): it gossips like a set, and a later set of any type
// revives the key. Deleting an absent key writes nothing, so it is an ERR, as get says.
std::string handle_del(ShellContext& ctx, std::string_view args) {
  auto w = words(args);
  if (w.size() != 1) return usage_error("del");
  const std::string_view key = w[0];
  if (auto bad = write_problem(ctx, key); !bad.empty()) return bad;
  if (!ctx.kb.get(key)) return shell_error("no such key: " + std::string(key));
  if (Status s = ctx.kb.erase(key); !s.ok()) return shell_error(s.message());
  return std::string(key) + "=<deleted>\n";
}

std::string handle_stats(ShellContext& ctx, std::string_view args) {
  if (!trim(args).empty()) return usage_error("stats");
  std::string reply = ctx.hooks.stats ? ctx.hooks.stats() : std::string();
  if (!reply.empty() && reply.back() != '\n') reply.push_back('\n');
  if (ctx.shell_counter_lines) reply += ctx.shell_counter_lines();
  return reply;
}

std::string handle_algorithm(ShellContext& ctx, std::string_view args) {
  auto w = words(args);
  if (w.empty()) return usage_error("algorithm");
  const std::string name(w[0]);
  AlgorithmArgs named;
  for (size_t k = 1; k < w.size(); ++k) {
    size_t eq = w[k].find('=');
    if (eq == std::string_view::npos || eq == 0) {
      return shell_error("algorithm: argument " + kb::quote_text(w[k]) + " is not k=v");
    }
    named.emplace_back(std::string(w[k].substr(0, eq)), std::string(w[k].substr(eq + 1)));
  }
  if (!ctx.hooks.switch_algorithm)
    return shell_error("algorithm: switching is not available in this process");
  if (Status s = ctx.hooks.switch_algorithm(name, named); !s.ok()) return shell_error(s.message());
  return "algorithm=" + kb::format_value(kb::Value(name)) + "\n";
}

std::string handle_help(ShellContext&, std::string_view args) {
  if (!trim(args).empty()) return usage_error("help");
  return shell_help_text();
}

// The table. Order is `help` order; names never change meaning (scripts type them).
constexpr std::array kCommands = {
    ShellCommand{"get", "get KEY", "prints KEY=VALUE, or ERR no such key", false, handle_get},
    ShellCommand{"list", "list [PREFIX] [after KEY]",
                 "prints the keys starting with PREFIX as sorted KEY=VALUE lines; a last line "
                 "more=list ... is the command for the next page",
                 false, handle_list},
    ShellCommand{"set", "set KEY VALUE",
                 "writes VALUE (42, 1.5, \"text\", [1,2], [1.5]) and prints KEY=VALUE", true, handle_set},
    ShellCommand{"del", "del KEY",
                 "deletes KEY (gossiped and merged like a write) and prints KEY=<deleted>; a later set may "
                 "give it any type",
                 true, handle_del},
    ShellCommand{"stats", "stats", "prints the daemon's counters and the shell.* counters", false,
                 handle_stats},
    ShellCommand{"algorithm", "algorithm NAME [K=V ...]",
                 "switches this agent's algorithm (the old one stays on error)", true, handle_algorithm},
    ShellCommand{"help", "help", "prints this list", false, handle_help},
};

}  // namespace

std::span<const ShellCommand> shell_commands() {
  return kCommands;
}

const ShellCommand* find_shell_command(std::string_view name) {
  for (const auto& c : kCommands) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

std::string shell_help_text() {
  std::string out;
  for (const auto& c : kCommands) {
    out.append(c.name).append("=").append(c.usage).append(" -- ").append(c.summary);
    if (c.modifies) out.append(" [needs allow_set]");
    out.push_back('\n');
  }
  return out;
}

std::string shell_error(std::string_view reason) {
  std::string out = "ERR ";
  out.append(reason);
  std::replace(out.begin(), out.end(), '\n', ' ');
  std::replace(out.begin(), out.end(), '\r', ' ');
  out.push_back('\n');
  return out;
}

}  // namespace flotilla::daemon
