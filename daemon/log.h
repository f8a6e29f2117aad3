// Minimal leveled logging to stderr ("flotillad[boat3] warn: ..."); journald adds the timestamps. When stderr
// is the journal (JOURNAL_STREAM names it, systemd.exec(5)), each line starts with its sd-daemon(3)
// priority, "<3>" error, "<4>" warn, "<6>" info, "<7>" debug, which journald strips and files the line under.
#pragma once

#include <string>
#include <string_view>

namespace flotilla::daemon {

/// Sets the level from "error", "warn", "info" or "debug" (others are ignored: the config validated them).
void set_log_level(std::string_view level);
/// Sets the tag printed in brackets (the agent id).
void set_log_tag(std::string_view tag);

void log_error(const std::string& message);
void log_warn(const std::string& message);
void log_info(const std::string& message);
void log_debug(const std::string& message);

/// Prints `line` as it is (no tag, no level word) at error priority: for messages before the logger is set
/// up ("flotillad: ..." configuration errors). Always printed, whatever the level.
void log_error_line(const std::string& line);

/// True if stderr is the journal: JOURNAL_STREAM is "DEVICE:INODE" of stderr itself (a child that inherits
/// the variable but writes elsewhere gets no prefixes). Checked for every line.
bool stderr_is_journal();

}  // namespace flotilla::daemon
