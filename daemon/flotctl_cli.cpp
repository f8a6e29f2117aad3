#include "daemon/flotctl_cli.h"

#include <algorithm>
#include <istream>
#include <optional>
#include <ostream>
#include <vector>

#include "daemon/flotctl_client.h"
#include "daemon/flotctl_options.h"
#include "daemon/request_mac.h"
#include "daemon/shell_commands.h"
#include "flotilla/version.h"
#include "kb/key_file.h"

namespace flotilla::daemon {
namespace {

// Longest interactive history kept, in lines.
constexpr size_t kMaxHistory = 1000;
// Most list pages followed for one command (a guard against a misbehaving server).
constexpr int kMaxPages = 100000;

constexpr std::string_view kMorePrefix = "more=";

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

// Reads lines from a stream; prints the prompt first when a person is typing them.
class StreamLineSource final : public FlotctlLineSource {
 public:
  StreamLineSource(std::istream& in, std::ostream& out, bool prompt) : in_(in), out_(out), prompt_(prompt) {}
  bool read(std::string& line) override {
    if (prompt_) out_ << kFlotctlPrompt << std::flush;
    return static_cast<bool>(std::getline(in_, line));
  }
  bool interactive() const override { return prompt_; }

 private:
  std::istream& in_;
  std::ostream& out_;
  bool prompt_;
};

// The request loop: interactive, it goes on whatever the replies and ends with 0; in batch mode every request
// runs too, and the exit code is the worst reply's (2 no answer > 1 ERR > 0).
int run_requests(Session& session, FlotctlLineSource& lines, std::ostream& out, std::ostream& err) {
  const bool interactive = lines.interactive();
  std::vector<std::string> history;
  std::string line;
  int worst = kFlotctlOk;
  while (lines.read(line)) {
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
      if (interactive) out << request << "\n";
    }
    if (history.size() == kMaxHistory) history.erase(history.begin());
    history.push_back(request);
    lines.remember(request);
    const int code = session.send(request);
    if (!interactive) worst = std::max(worst, code);
  }
  if (interactive) out << "\n";
  return worst;
}

}  // namespace

std::string flotctl_usage() {
  std::string u =
      "usage: flotctl [-h HOST] [-p PORT] [--key FILE] [--timeout-ms N] [COMMAND...]\n"
      "Sends one shell request to flotillad and prints the reply. With no COMMAND, reads one request\n"
      "per line from stdin: at a terminal with the prompt 'flotilla> ' ('!!' repeats the last request,\n"
      "'history' lists them, 'quit' or EOF ends); from a pipe or a file (batch mode) sends every line.\n"
      "Options end at the first word that is not one (or at '--'); -p41000, --port 41000 and\n"
      "--port=41000 are the same.\n";
  u += flotctl_options_help();
  u += "Exit: 0 reply, 1 ERR reply, 2 no answer or usage error; in batch mode the worst request's\n"
       "(2 if any got no answer, else 1 if any got an ERR), at the prompt 0. Commands:\n";
  for (const auto& c : shell_commands()) {
    u.append("  ").append(c.usage).append("\n      ").append(c.summary);
    if (c.modifies) u.append(" [needs allow_set]");
    u.append("\n");
  }
  return u;
}

int run_flotctl(std::span<const std::string> args, FlotctlLineSource& lines, std::ostream& out,
                std::ostream& err) {
  FlotctlOptions o;
  if (std::string problem = parse_flotctl_options(args, o); !problem.empty()) {
    err << "flotctl: " << problem << "\nTry 'flotctl --help' for more information.\n";
    return kFlotctlNoAnswerOrUsage;
  }
  if (o.help) {
    out << flotctl_usage();
    return kFlotctlOk;
  }
  if (o.version) {
    out << "flotctl " << kVersion << "\n";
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
  return run_requests(session, lines, out, err);
}

int run_flotctl(std::span<const std::string> args, std::istream& in, std::ostream& out, std::ostream& err,
                bool prompt) {
  StreamLineSource lines(in, out, prompt);
  return run_flotctl(args, lines, out, err);
}

}  // namespace flotilla::daemon
