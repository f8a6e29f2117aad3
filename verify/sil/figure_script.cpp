#include "verify/sil/figure_script.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "kb/unique_fd.h"

extern char** environ;

namespace flotilla::verify {
namespace {

constexpr int kMatplotlibMissingExit = 3;  // flotilla_figures.py: matplotlib cannot be imported
constexpr const char* kInstall =
    "install python3-matplotlib (apt-get install python3-matplotlib, or scripts/setup)";

std::string env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? v : fallback;
}

// The last non-empty line of `text`.
std::string last_line(const std::string& text) {
  size_t end = text.find_last_not_of("\n\r ");
  if (end == std::string::npos) return "";
  const size_t start = text.rfind('\n', end);
  return text.substr(start == std::string::npos ? 0 : start + 1,
                     end - (start == std::string::npos ? 0 : start + 1) + 1);
}

}  // namespace

std::string figure_script_path() {
  return env_or("FLOTILLA_PLOT_SCRIPT", FLOTILLA_PLOT_SCRIPT_DEFAULT);
}

std::string figure_python_path() {
  return env_or("FLOTILLA_PYTHON", "/usr/bin/python3");
}

std::string figure_base(const std::string& path) {
  for (const char* ext : {".png", ".svg"}) {
    if (path.ends_with(ext)) return path.substr(0, path.size() - std::strlen(ext));
  }
  return path;
}

Status run_figure_script(const std::vector<std::string>& args) {
  const std::string python = figure_python_path(), script = figure_script_path();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(script, ec))
    return Status::error("figure script " + script +
                         " not found (set FLOTILLA_PLOT_SCRIPT to flotilla_figures.py)");
  if (::access(python.c_str(), X_OK) != 0)
    return Status::error("cannot run " + python + ": " + std::strerror(errno) + "; " + kInstall);
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return Status::error(std::string("pipe: ") + std::strerror(errno));
  UniqueFd read_end(fds[0]), write_end(fds[1]);
  std::vector<std::string> words{python, script};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, write_end.get(), 1);  // dup2 clears O_CLOEXEC on 1 and 2
  posix_spawn_file_actions_adddup2(&actions, write_end.get(), 2);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, python.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
    return Status::error("cannot run " + python + ": " + std::strerror(spawned) + "; " + kInstall);
  write_end.reset();
  std::string output;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(read_end.get(), buf, sizeof(buf));
    if (n > 0) {
      output.append(buf, static_cast<size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return Status();
  if (WIFEXITED(status) && WEXITSTATUS(status) == kMatplotlibMissingExit)
    return Status::error("matplotlib is missing for " + python + ": " + kInstall);
  std::string why = last_line(output);
  if (why.starts_with("flotilla figures: ")) why.erase(0, std::strlen("flotilla figures: "));
  return Status::error(
      script + " " + (args.empty() ? std::string() : args.front()) + ": " +
      (why.empty() ? "exited with status " +
                         std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status))
                   : why));
}

}  // namespace flotilla::verify
