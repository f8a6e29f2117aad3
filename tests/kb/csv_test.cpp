// Tests of kb/csv.h: the one CSV quoting rule, and the reader that trials.csv resumes from.
#include "kb/csv.h"

#include <gtest/gtest.h>

namespace flotilla {
namespace {

// Tests that plain cells stay as they are and that commas, quotes, CR and LF are quoted with quotes doubled.
TEST(Csv, QuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(csv_cell("vip+p3"), "vip+p3");
  EXPECT_EQ(csv_cell(""), "");
  EXPECT_EQ(csv_cell("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_cell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_cell("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_cell("cr\r"), "\"cr\r\"");
  EXPECT_EQ(csv_row({"1", "a,b", ""}), "1,\"a,b\",");
}

// Tests that every cell written by csv_cell reads back unchanged, whatever bytes it holds.
TEST(Csv, WrittenCellsReadBack) {
  const std::vector<std::string> cells = {"",     "plain", "a,b", "\"",          "\"\"",
                                          "x\ny", "\r\n",  ",",   "caf\xc3\xa9", std::string("nul\0byte", 8)};
  std::string text;
  for (size_t i = 0; i < cells.size(); ++i) text += (i ? "," : "") + csv_cell(cells[i]);
  text += "\nnext,row\n";
  size_t pos = 0;
  std::vector<std::string> back;
  ASSERT_EQ(read_csv_record(text, pos, back), CsvRecord::kRead);
  EXPECT_EQ(back, cells);
  ASSERT_EQ(read_csv_record(text, pos, back), CsvRecord::kRead);
  EXPECT_EQ(back, (std::vector<std::string>{"next", "row"}));
  EXPECT_EQ(pos, text.size());
}

// Tests that a record without its line end is torn (also inside an open quote, where a newline is data),
// that CRLF ends a record, and that stray quotes are refused.
TEST(Csv, TornCrlfAndStrayQuotes) {
  std::vector<std::string> cells;
  size_t pos = 0;
  EXPECT_EQ(read_csv_record("a,b", pos, cells), CsvRecord::kTorn);
  pos = 0;
  EXPECT_EQ(read_csv_record("a,\"b\nc", pos, cells), CsvRecord::kTorn);
  EXPECT_EQ(pos, 0u);
  pos = 0;
  ASSERT_EQ(read_csv_record("a,b\r\nc\n", pos, cells), CsvRecord::kRead);
  EXPECT_EQ(cells, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(pos, 5u);
  for (const char* bad : {"a\"b\n", "\"a\"b\n", "\"a\" \n"}) {
    pos = 0;
    EXPECT_EQ(read_csv_record(bad, pos, cells), CsvRecord::kBadQuote) << bad;
  }
}

}  // namespace
}  // namespace flotilla
