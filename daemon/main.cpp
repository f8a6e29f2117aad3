// flotillad: the onboard autonomy daemon. Usage in print_usage(); exit codes: 0 clean stop, 1 runtime
// failure, 2 bad configuration or usage.
#include <signal.h>

#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/algorithm_factory.h"
#include "daemon/config.h"
#include "daemon/config_help.h"
#include "daemon/daemon.h"
#include "daemon/key_value_text.h"
#include "daemon/log.h"
#include "daemon/startup_check.h"
#include "flotilla/version.h"
#include "kb/key_file.h"

namespace {

using flotilla::daemon::Config;

flotilla::daemon::SignalFlags g_flags;

void on_signal(int sig) {
  if (sig == SIGHUP) {
    g_flags.reload = true;
  } else {
    g_flags.stop = true;
  }
}

void print_usage(FILE* out) {
  std::fputs(
      "usage: flotillad [--config FILE] [--set key=value]...\n"
      "       flotillad --check-config FILE [--set key=value]...\n"
      "       flotillad --generate-key FILE\n"
      "       flotillad --help | --help-config | --help-algorithms | --version\n"
      "Runs one vehicle's MAPE-K loop. Later --set options override the file. An option's value may\n"
      "also be attached: --config=FILE, --set=key=value.\n"
      "--generate-key writes a new random 32-byte fleet key (mode 0600) to FILE, which must not exist;\n"
      "copy it to every vehicle and point transport.key_file at it.\n"
      "Signals: SIGTERM/SIGINT stop after the current tick (snapshot saved), SIGHUP re-reads the file.\n"
      "Exit codes: 0 stopped cleanly (or key written), 1 runtime failure (or key not written),\n"
      "2 bad configuration or usage.\n",
      out);
}

// The long options that take a value (FILE, key=value).
bool takes_value(const std::string& option) {
  return option == "--config" || option == "--check-config" || option == "--set" ||
         option == "--generate-key";
}

}  // namespace

int main(int argc, char** argv) {
  std::string config_path;
  std::vector<std::string> sets;
  bool check_only = false;
  for (int i = 1; i < argc; ++i) {
    // getopt_long style: an option that takes a value also takes it attached, "--config=FILE".
    std::string arg = argv[i];
    std::optional<std::string> attached;
    if (const size_t eq = arg.find('='); eq != std::string::npos && takes_value(arg.substr(0, eq))) {
      attached = arg.substr(eq + 1);
      arg.resize(eq);
    }
    auto next = [&](const char* what) -> std::string {
      if (attached) return *attached;
      if (i + 1 >= argc) {
        std::fprintf(stderr, "flotillad: %s needs a value\n", what);
        std::exit(2);
      }
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      print_usage(stdout);
      return 0;
    } else if (arg == "--version") {
      std::printf("flotillad %s\n", flotilla::kVersion);
      return 0;
    } else if (arg == "--help-config") {
      std::fputs(flotilla::daemon::config_help_text().c_str(), stdout);
      return 0;
    } else if (arg == "--help-algorithms") {
      for (const auto& e : flotilla::algorithms::algorithm_table()) {
        std::printf("%s: %s\n", std::string(e.name).c_str(), std::string(e.summary).c_str());
      }
      return 0;
    } else if (arg == "--generate-key") {
      const std::string path = next("--generate-key");
      if (flotilla::Status s = flotilla::kb::write_new_key_file(path); !s.ok()) {
        std::fprintf(stderr, "flotillad: %s\n", s.message().c_str());
        return 1;
      }
      std::printf("%s: new fleet key written (32 random bytes, mode 0600)\n", path.c_str());
      return 0;
    } else if (arg == "--config" || arg == "-c") {
      config_path = next("--config");
    } else if (arg == "--check-config") {
      config_path = next("--check-config");
      check_only = true;
    } else if (arg == "--set") {
      sets.push_back(next("--set"));
    } else {
      std::fprintf(stderr, "flotillad: unknown option '%s'\n", arg.c_str());
      print_usage(stderr);
      return 2;
    }
  }

  Config config;
  std::vector<std::string> errors;
  if (!config_path.empty()) config.parse_file(config_path, errors);
  for (const std::string& s : sets) config.parse_setting(s, errors);
  // Messages may quote what was read: printable() keeps each one line, without NUL, and of a sane length.
  auto print_errors = [](const std::vector<std::string>& lines) {
    for (const std::string& e : lines)
      flotilla::daemon::log_error_line("flotillad: " + flotilla::daemon::printable(e));
  };
  if (!errors.empty()) {
    print_errors(errors);
    return 2;
  }
  // What the key table cannot check alone (hal settings, algorithm, addresses, key file), for both paths.
  errors = flotilla::daemon::check_startup_config(config);
  print_errors(errors);
  if (!errors.empty()) return 2;
  if (check_only) {
    std::printf("%s: ok\n", config_path.c_str());
    return 0;
  }

  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGHUP, &sa, nullptr);
  signal(SIGPIPE, SIG_IGN);

  std::unique_ptr<flotilla::daemon::Daemon> daemon;
  if (flotilla::Status s = flotilla::daemon::Daemon::create(config, config_path, sets, g_flags, daemon);
      !s.ok()) {
    flotilla::daemon::log_error_line("flotillad: " + s.message());
    return 1;  // the configuration was checked above: this is the machine (a port taken, a full disk)
  }
  return daemon->run();
}
