#include "daemon/flotctl_cli.h"

#include <charconv>
#include <istream>
#include <optional>
#include <ostream>
#include <vector>

#include "daemon/flotctl_client.h"
#include "daemon/request_mac.h"
#include "daemon/shell_commands.h"
#include "daemon/shell_config.h"
#include "kb/key_file.h"

namespace flotilla::daemon {
namespace {

// Longest interactive history kept, in lines.
constexpr size_t kMaxHistory = 1000;
// Most list pages followed for one command (a guard against a misbehaving server).
constexpr int kMaxPages = 100000;
constexpr int kMaxTimeoutMs = 600'000;

constexpr std::string_view kMorePrefix = "more=";

struct Options {
  std::string host = "127.0.0.1";
  uint16_t port = kDefaultShellPort;
  std::string key_file;
  int timeout_ms = kFlotctlDefaultTimeoutMs;
  std::string command;  // empty: interactive
  bool help = false;
};

bool parse_int(const std::string& text, long long lo, long long hi, long long& out) {
  auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && p == text.data() + text.size() && out >= lo && out <= hi;
}

// Fills `o` from `args`; options end at the first word that is not one (or after "--"). Returns the problem.
std::string parse_options(std::span<const std::string> args, Options& o) {
  size_t k = 0;
  for (; k < args.size(); ++k) {
    const std::string& a = args[k];
    if (a == "--") {
      ++k;
      break;
    }
    if (a == "-h" || a == "--help") {
      o.help = true;
      continue;
    }
    const bool takes_value = a == "-H" || a == "-p" || a == "--key" || a == "--timeout-ms";
    if (!takes_value) {
      if (a.size() > 1 && a[0] == '-') return "unknown option " + a;
      break;
    }
    if (k + 1 == args.size()) return a + " needs a value";
    const std::string& v = args[++k];
    long long n = 0;
    if (a == "-H") {
      o.host = v;
    } else if (a == "--key") {
      o.key_file = v;
    } else if (a == "-p") {
      if (!parse_int(v, 1, 65535, n)) return "-p \"" + v + "\": want a port 1..65535";
      o.port = static_cast<uint16_t>(n);
    } else {
      if (!parse_int(v, 1, kMaxTimeoutMs, n)) {
        return "--timeout-ms \"" + v + "\": want 1.." + std::to_string(kMaxTimeoutMs);
      }
      o.timeout_ms = static_cast<int>(n);
    }
  }
  for (; k < args.size(); ++k) {
    if (!o.command.empty()) o.command.push_back(' ');
    o.command += args[k];
  }
  return {};
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '\n')) {
    s.remove_suffix(1);
  }
  return s;
}

class Session {
 public:
  Session(ShellClient client, std::optional<RequestKey> key, int timeout_ms, std::ostream& out,
          std::ostream& err)
      : client_(std::move(client)), key_(key), timeout_ms_(timeout_ms), out_(out), err_(err) {}

  // Sends `request` (and the list pages after it), prints the replies, returns the exit code.
  int send(std::string request) {
    for (int page = 0; page < kMaxPages; ++page) {
      const std::string wire = key_ ? sign_request(*key_, unix_now_ms(), request) : request;
      std::string reply;
      if (Status s = client_.request(wire, timeout_ms_, reply); !s.ok()) {
        err_ << "flotctl: " << s.message() << "\n";
        return kFlotctlNoAnswerOrUsage;
      }
      if (reply.empty()) return kFlotctlOk;  // e.g. a list with no matching key
      if (reply.back() != '\n') reply.push_back('\n');
      if (reply.starts_with("ERR ")) {
        out_ << reply << std::flush;
        return kFlotctlErrReply;
      }
      // A last line "more=list ..." is the command for the next page (docs/SHELL.md, "list").
      const size_t body_end = reply.size() - 1;  // the final '\n'
      const size_t prev_newline = body_end == 0 ? std::string::npos : reply.rfind('\n', body_end - 1);
      const size_t last_start = prev_newline == std::string::npos ? 0 : prev_newline + 1;
      std::string_view last_line = trim(std::string_view(reply).substr(last_start));
      if (!last_line.starts_with("more=list ")) {
        out_ << reply << std::flush;
        return kFlotctlOk;
      }
      out_ << std::string_view(reply).substr(0, last_start) << std::flush;
      request = std::string(last_line.substr(kMorePrefix.size()));
    }
    err_ << "flotctl: more than " << kMaxPages << " list pages; stopped\n";
    return kFlotctlErrReply;
  }

 private:
  ShellClient client_;
  std::optional<RequestKey> key_;
  int timeout_ms_;
  std::ostream& out_;
  std::ostream& err_;
};

int run_prompt(Session& session, std::istream& in, std::ostream& out, std::ostream& err, bool prompt) {
  std::vector<std::string> history;
  std::string line;
  for (;;) {
    if (prompt) out << "flotilla> " << std::flush;
    if (!std::getline(in, line)) break;
    std::string request(trim(line));
    if (request.empty()) continue;
    if (request == "quit" || request == "exit") break;
    if (request == "history") {
      for (size_t k = 0; k < history.size(); ++k) out << (k + 1) << "  " << history[k] << "\n";
      continue;
    }
    if (request == "!!") {
      if (history.empty()) {
        err << "flotctl: no history yet\n";
        continue;
      }
      request = history.back();
      if (prompt) out << request << "\n";
    }
    if (history.size() == kMaxHistory) history.erase(history.begin());
    history.push_back(request);
    (void)session.send(request);  // the prompt goes on whatever the reply
  }
  if (prompt) out << "\n";
  return kFlotctlOk;
}

}  // namespace

std::string flotctl_usage() {
  std::string u =
      "usage: flotctl [-H host] [-p port] [--key FILE] [--timeout-ms N] [COMMAND...]\n"
      "Sends one shell request to flotillad and prints the reply; with no COMMAND, reads requests from "
      "stdin\n"
      "(prompt 'flotilla> '; '!!' repeats the last one, 'history' lists them, 'quit' or EOF ends).\n"
      "  -H host          numeric IPv4 address of the shell (default 127.0.0.1)\n"
      "  -p port          UDP port of the shell (default 41000)\n"
      "  --key FILE       sign every request with this key (32 raw bytes, mode 0600 or 0400)\n"
      "  --timeout-ms N   wait this long for each reply (default 1000)\n"
      "  -h, --help       print this and exit\n"
      "Exit: 0 reply, 1 ERR reply, 2 no answer or usage error. Commands:\n";
  for (const auto& c : shell_commands()) {
    u.append("  ").append(c.usage).append("\n      ").append(c.summary);
    if (c.modifies) u.append(" [needs allow_set]");
    u.append("\n");
  }
  return u;
}

int run_flotctl(std::span<const std::string> args, std::istream& in, std::ostream& out, std::ostream& err,
                bool prompt) {
  Options o;
  if (std::string problem = parse_options(args, o); !problem.empty()) {
    err << "flotctl: " << problem << "\n" << flotctl_usage();
    return kFlotctlNoAnswerOrUsage;
  }
  if (o.help) {
    out << flotctl_usage();
    return kFlotctlOk;
  }
  std::optional<RequestKey> key;
  if (!o.key_file.empty()) {
    RequestKey k{};
    if (Status s = kb::load_key_file(o.key_file, k); !s.ok()) {
      err << "flotctl: --key: " << s.message() << "\n";
      return kFlotctlNoAnswerOrUsage;
    }
    key = k;
  }
  ShellClient client;
  if (Status s = ShellClient::connect(o.host, o.port, client); !s.ok()) {
    err << "flotctl: " << s.message() << "\n";
    return kFlotctlNoAnswerOrUsage;
  }
  Session session(std::move(client), key, o.timeout_ms, out, err);
  if (!o.command.empty()) return session.send(o.command);
  return run_prompt(session, in, out, err, prompt);
}

}  // namespace flotilla::daemon
