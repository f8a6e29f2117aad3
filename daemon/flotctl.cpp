// flotctl: the command-line client of flotillad's UDP shell (see daemon/flotctl_cli.h, docs/SHELL.md).
// At a terminal, host builds edit the request line and keep its history with libedit (FLOTILLA_HAVE_LIBEDIT);
// the static ARM builds, and every pipe or file, read plain lines.
#include <sodium.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "daemon/flotctl_cli.h"

#ifdef FLOTILLA_HAVE_LIBEDIT
#include <editline/readline.h>

namespace {

// Request lines typed at a terminal, through libedit's readline API: arrow keys recall earlier requests.
class EditLineSource final : public flotilla::daemon::FlotctlLineSource {
 public:
  EditLineSource() { rl_readline_name = "flotctl"; }  // for "flotctl:" lines in ~/.editrc
  bool read(std::string& line) override {
    std::unique_ptr<char, decltype(&std::free)> text(::readline(flotilla::daemon::kFlotctlPrompt),
                                                     &std::free);
    if (!text) return false;  // EOF (Ctrl-D)
    line = text.get();
    return true;
  }
  void remember(const std::string& request) override { ::add_history(request.c_str()); }
  bool interactive() const override { return true; }
};

}  // namespace
#endif

int main(int argc, char** argv) {
  if (sodium_init() < 0) {
    std::cerr << "flotctl: libsodium failed to initialise\n";
    return flotilla::daemon::kFlotctlNoAnswerOrUsage;
  }
  std::vector<std::string> args(argv + 1, argv + argc);
  const bool terminal = ::isatty(STDIN_FILENO) == 1;
#ifdef FLOTILLA_HAVE_LIBEDIT
  if (terminal) {
    EditLineSource lines;
    return flotilla::daemon::run_flotctl(args, lines, std::cout, std::cerr);
  }
#endif
  return flotilla::daemon::run_flotctl(args, std::cin, std::cout, std::cerr, /* prompt = */ terminal);
}
