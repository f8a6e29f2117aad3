#include "daemon/key_value_text.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace flotilla::daemon {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

void parse_key_value_text(std::string_view text, std::string_view where, const KeyValueSink& sink,
                          std::vector<std::string>& errors) {
  size_t line_no = 0;
  while (!text.empty()) {
    ++line_no;
    size_t nl = text.find('\n');
    std::string_view line = trim(text.substr(0, nl));
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
    if (line.empty() || line.front() == '#') continue;
    const std::string location = std::string(where) + ":" + std::to_string(line_no);
    const std::string prefix = location + ": ";
    size_t eq = line.find('=');
    if (eq == std::string_view::npos) {
      errors.push_back(prefix + "expected key=value, got \"" + std::string(line) + "\"");
      continue;
    }
    if (Status s = sink(trim(line.substr(0, eq)), trim(line.substr(eq + 1)), location); !s.ok()) {
      errors.push_back(prefix + s.message());
    }
  }
}

Status read_text_file(const std::string& path, std::string& out) {
  std::ifstream in(path);
  if (!in) return Status::error(path + ": cannot read (" + std::strerror(errno) + ")");
  std::stringstream buf;
  buf << in.rdbuf();
  out = buf.str();
  return Status();
}

}  // namespace flotilla::daemon
