// Fuzzes the progress.csv reader (core/csv_reader.cpp): any bytes either parse into a table whose rows all
// have one value per column and whose offsets lie inside the text, or are an ivrl::Error.

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/csv_reader.h"
#include "core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ivrl::CsvTable table;
  try {
    table = ivrl::parse_csv_numbers(text, "fuzz.csv");
  } catch (const ivrl::Error&) {
    return 0;
  }
  if (table.columns.empty() || table.rows.size() != table.row_ends.size() || table.header_end > text.size()) {
    __builtin_trap();
  }
  std::size_t previous = table.header_end;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    if (table.rows[i].size() != table.columns.size() || table.row_ends[i] <= previous ||
        table.row_ends[i] > text.size()) {
      __builtin_trap();
    }
    previous = table.row_ends[i];
  }
  return 0;
}
