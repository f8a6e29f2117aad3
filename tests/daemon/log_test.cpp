#include "daemon/log.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

namespace flotilla::daemon {
namespace {

// Runs `body` with stderr sent to a fresh file and JOURNAL_STREAM set to `journal(file's dev, ino)` (unset if
// it returns ""), and returns what was written.
template <typename Journal, typename Body>
std::string captured(Journal journal, Body body) {
  char path[] = "/tmp/flotilla-log-XXXXXX";
  const int fd = ::mkstemp(path);
  EXPECT_GE(fd, 0);
  struct stat st {};
  EXPECT_EQ(::fstat(fd, &st), 0);
  const std::string stream =
      journal(static_cast<unsigned long long>(st.st_dev), static_cast<unsigned long long>(st.st_ino));
  if (stream.empty()) {
    ::unsetenv("JOURNAL_STREAM");
  } else {
    ::setenv("JOURNAL_STREAM", stream.c_str(), 1);
  }
  std::fflush(stderr);
  const int saved = ::dup(2);
  ::dup2(fd, 2);
  body();
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  ::close(fd);
  ::unsetenv("JOURNAL_STREAM");
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ::unlink(path);
  return text;
}

void every_level() {
  set_log_level("debug");
  set_log_tag("boat1");
  log_error("e");
  log_warn("w");
  log_info("i");
  log_debug("d");
  log_error_line("flotillad: x");
  set_log_level("info");
}

// Tests that when JOURNAL_STREAM names stderr every line starts with its journald priority (issue 15,
// defect 21).
TEST(Log, JournalStreamGivesEachLineItsPriority) {
  const std::string text =
      captured([](unsigned long long dev,
                  unsigned long long ino) { return std::to_string(dev) + ":" + std::to_string(ino); },
               every_level);
  EXPECT_EQ(text,
            "<3>flotillad[boat1] error: e\n<4>flotillad[boat1] warn: w\n<6>flotillad[boat1] info: i\n"
            "<7>flotillad[boat1] debug: d\n<3>flotillad: x\n");
}

// Tests that without JOURNAL_STREAM, or when it names another file (inherited, stderr redirected), lines
// carry no priority prefix.
TEST(Log, NoPrefixUnlessStderrIsTheJournal) {
  const std::string plain =
      "flotillad[boat1] error: e\nflotillad[boat1] warn: w\nflotillad[boat1] info: i\n"
      "flotillad[boat1] debug: d\nflotillad: x\n";
  EXPECT_EQ(captured([](unsigned long long, unsigned long long) { return std::string(); }, every_level),
            plain);
  EXPECT_EQ(
      captured([](unsigned long long dev,
                  unsigned long long ino) { return std::to_string(dev) + ":" + std::to_string(ino + 1); },
               every_level),
      plain);
  EXPECT_EQ(
      captured([](unsigned long long, unsigned long long) { return std::string("garbage"); }, every_level),
      plain);
}

}  // namespace
}  // namespace flotilla::daemon
