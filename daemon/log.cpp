#include "daemon/log.h"

#include <sys/stat.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace flotilla::daemon {
namespace {

std::atomic<int> g_level{2};  // 0 error, 1 warn, 2 info, 3 debug
std::mutex g_mutex;
std::string g_tag = "flotillad";

// sd-daemon(3) priorities (syslog's LOG_ERR, LOG_WARNING, LOG_INFO, LOG_DEBUG) by our level.
constexpr const char* kPriority[] = {"<3>", "<4>", "<6>", "<7>"};

bool detect_journal() {
  const char* stream = std::getenv("JOURNAL_STREAM");
  if (stream == nullptr) return false;
  // "DEVICE:INODE", both decimal, nothing else.
  char* end = nullptr;
  const unsigned long long device = std::strtoull(stream, &end, 10);
  if (end == stream || *end != ':') return false;
  const char* second = end + 1;
  const unsigned long long inode = std::strtoull(second, &end, 10);
  if (end == second || *end != '\0') return false;
  struct stat st {};
  if (::fstat(2, &st) != 0) return false;
  return static_cast<unsigned long long>(st.st_dev) == device &&
         static_cast<unsigned long long>(st.st_ino) == inode;
}

const char* prefix(int level) {
  return stderr_is_journal() ? kPriority[level] : "";
}

void emit(int level, const char* name, const std::string& message) {
  if (level > g_level.load(std::memory_order_relaxed)) return;
  std::lock_guard<std::mutex> guard(g_mutex);
  std::fprintf(stderr, "%sflotillad[%s] %s: %s\n", prefix(level), g_tag.c_str(), name, message.c_str());
}

}  // namespace

bool stderr_is_journal() {
  return detect_journal();  // per line (lines are rare): stderr may be redirected after start
}

void set_log_level(std::string_view level) {
  if (level == "error") g_level = 0;
  if (level == "warn") g_level = 1;
  if (level == "info") g_level = 2;
  if (level == "debug") g_level = 3;
}

void set_log_tag(std::string_view tag) {
  std::lock_guard<std::mutex> guard(g_mutex);
  g_tag = tag;
}

void log_error(const std::string& m) {
  emit(0, "error", m);
}
void log_warn(const std::string& m) {
  emit(1, "warn", m);
}
void log_info(const std::string& m) {
  emit(2, "info", m);
}
void log_debug(const std::string& m) {
  emit(3, "debug", m);
}

void log_error_line(const std::string& line) {
  std::lock_guard<std::mutex> guard(g_mutex);
  std::fprintf(stderr, "%s%s\n", prefix(0), line.c_str());
}

}  // namespace flotilla::daemon
