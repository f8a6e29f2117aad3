// CSV as RFC 4180 writes it: the one rule of every CSV file Flotilla writes (trials.csv, deltas.csv,
// attribution.csv). A cell is quoted when it holds a comma, a double quote, CR or LF, and a quote inside a
// quoted cell is doubled; any other cell is written as is. Readers accept "\n" and "\r\n" line ends.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace flotilla {

/// `text` as one CSV cell.
std::string csv_cell(std::string_view text);

/// The cells joined by commas, each through csv_cell (no line end).
std::string csv_row(std::initializer_list<std::string_view> cells);

/// What read_csv_record found.
enum class CsvRecord {
  kRead,      ///< one whole record, ended by its line end
  kTorn,      ///< the text ends before the record's line end (a write cut short)
  kBadQuote,  ///< a quote inside an unquoted cell, or text after a closing quote
};

/// Reads the record that starts at text[pos] into `cells`; on kRead moves `pos` past its line end.
CsvRecord read_csv_record(std::string_view text, size_t& pos, std::vector<std::string>& cells);

}  // namespace flotilla
