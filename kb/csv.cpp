#include "kb/csv.h"

namespace flotilla {

std::string csv_cell(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

std::string csv_row(std::initializer_list<std::string_view> cells) {
  std::string out;
  bool first = true;
  for (std::string_view c : cells) {
    if (!first) out += ',';
    out += csv_cell(c);
    first = false;
  }
  return out;
}

CsvRecord read_csv_record(std::string_view text, size_t& pos, std::vector<std::string>& cells) {
  cells.assign(1, std::string());
  size_t i = pos;
  bool quoted = false;      // inside a quoted cell
  bool was_quoted = false;  // the current cell was quoted and has closed
  while (i < text.size()) {
    const char c = text[i++];
    if (quoted) {
      if (c != '"') {
        cells.back() += c;
      } else if (i < text.size() && text[i] == '"') {
        cells.back() += '"';
        ++i;
      } else {
        quoted = false;
        was_quoted = true;
      }
      continue;
    }
    if (c == ',') {
      cells.emplace_back();
      was_quoted = false;
    } else if (c == '\n' || (c == '\r' && i < text.size() && text[i] == '\n')) {
      pos = c == '\n' ? i : i + 1;
      return CsvRecord::kRead;
    } else if (c == '"' && cells.back().empty() && !was_quoted) {
      quoted = true;
    } else if (c == '"' || was_quoted) {
      return CsvRecord::kBadQuote;
    } else {
      cells.back() += c;
    }
  }
  return CsvRecord::kTorn;
}

}  // namespace flotilla
