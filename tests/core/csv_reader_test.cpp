#include "core/csv_reader.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace ivrl {
namespace {

std::string parse_error(const std::string& text) {
  try {
    parse_csv_numbers(text, "p.csv");
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), kExitBadInput);
    return e.what();
  }
  return "";
}

TEST(CsvReader, ReadsNumbersNanAndInfWithRowOffsets) {
  const std::string text = "env_steps,score\n1000,2.5\n2000,nan\n3000,-inf\n";
  const CsvTable table = parse_csv_numbers(text, "p.csv");
  ASSERT_EQ(table.columns, (std::vector<std::string>{"env_steps", "score"}));
  ASSERT_EQ(table.rows.size(), 3U);
  EXPECT_EQ(table.rows[0], (std::vector<double>{1000, 2.5}));
  EXPECT_TRUE(std::isnan(table.rows[1][1]));
  EXPECT_EQ(table.rows[2][1], -HUGE_VAL);
  EXPECT_EQ(table.header_end, 16U);
  EXPECT_EQ(table.row_ends, (std::vector<std::size_t>{25, 34, 44}));
  EXPECT_EQ(table.column("score"), 1);
  EXPECT_EQ(table.column("loss"), -1);
  EXPECT_EQ(parse_csv_numbers("a,b\n1,2", "p.csv").rows.size(), 1U);  // no final newline
}

TEST(CsvReader, WindowsLineEndingsReadAsTheSameTable) {
  const CsvTable table = parse_csv_numbers("env_steps,score\r\n1000,2.5\r\n2000,-1e3\r\n", "p.csv");
  ASSERT_EQ(table.columns, (std::vector<std::string>{"env_steps", "score"}));
  ASSERT_EQ(table.rows.size(), 2U);
  EXPECT_EQ(table.rows[1], (std::vector<double>{2000, -1000}));
  EXPECT_EQ(table.header_end, 17U);
  EXPECT_EQ(table.row_ends, (std::vector<std::size_t>{27, 38}));
}

TEST(CsvReader, TheRowAtOrBeforeAKeyIsTheLastWhoseFirstColumnIsNotAbove) {
  const CsvTable table = parse_csv_numbers("env_steps,score\n1000,1\n2000,2\n3000,3\n", "p.csv");
  EXPECT_EQ(table.row_at_or_before(999), nullptr);
  EXPECT_EQ(table.row_at_or_before(1000), &table.rows[0]);
  EXPECT_EQ(table.row_at_or_before(2999.5), &table.rows[1]);
  EXPECT_EQ(table.row_at_or_before(3000), &table.rows[2]);
  EXPECT_EQ(table.row_at_or_before(1e12), &table.rows[2]);
  EXPECT_EQ(parse_csv_numbers("a\n", "p.csv").row_at_or_before(0), nullptr);  // no rows
}

TEST(CsvReader, MalformedFilesNameTheLineAndField) {
  EXPECT_EQ(parse_error(""), "p.csv: is empty; it has no header line");
  EXPECT_EQ(parse_error("a,,b\n"), "p.csv:1: the header has an empty or unprintable column name; is it a CSV file?");
  EXPECT_EQ(parse_error("a,a\n"), "p.csv:1: column 'a' appears twice in the header");
  EXPECT_EQ(parse_error("a,b\n1\n"), "p.csv:2: 1 fields where the header has 2");
  EXPECT_EQ(parse_error("a,b\n1,x\n"), "p.csv:2: b = 'x' is not a number");
  EXPECT_EQ(parse_error("a,b\n1,1e999\n"), "p.csv:2: b = '1e999' is not a number");
  EXPECT_EQ(parse_error("a,b\n1,\x1b\n"), "p.csv:2: b = '\\x1b' is not a number");
  // Only plain decimal numbers: no hexadecimal, no sign or space before the digits.
  EXPECT_EQ(parse_error("a,b\n1,0x12\n"), "p.csv:2: b = '0x12' is not a number");
  EXPECT_EQ(parse_error("a,b\n1,+5\n"), "p.csv:2: b = '+5' is not a number");
  EXPECT_EQ(parse_error("a,b\n1, 5\n"), "p.csv:2: b = ' 5' is not a number");
  EXPECT_EQ(parse_error("a,b\n1,5 \n"), "p.csv:2: b = '5 ' is not a number");
}

// A header of 64k columns made every column lookup a long scan (ivrl-report ran for minutes), and a row of
// 32M commas built 32M fields before the count was compared (1.3 GB).
TEST(CsvReader, TooManyColumnsOrFieldsAreRefusedBeforeTheyAreAllSplit) {
  std::string header = "c0";
  for (std::size_t i = 1; i < kMaxCsvColumns; ++i) header += ",c" + std::to_string(i);
  EXPECT_EQ(parse_csv_numbers(header + "\n", "p.csv").columns.size(), kMaxCsvColumns);
  EXPECT_EQ(parse_error(header + ",one-more\n"),
            "p.csv:1: the header has more than 1024 columns; is it a progress.csv?");
  EXPECT_EQ(parse_error("a,b\n" + std::string(1 << 20, ',') + "\n"), "p.csv:2: more fields where the header has 2");
  const std::string long_name(5000, 'n');
  const std::string message = parse_error(long_name + "\nx\n");
  EXPECT_EQ(message, "p.csv:2: " + long_name.substr(0, 64) + " = 'x' is not a number");
}

}  // namespace
}  // namespace ivrl
