#pragma once
// Reads the numeric CSV files ivrl writes (progress.csv): a header of column names, then rows of numbers
// (nan and inf allowed). Every malformed line is an error naming the file, the line and the field.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace ivrl {

/// A numeric CSV table.
struct CsvTable {
  std::vector<std::string> columns;       ///< the header's names, unique
  std::vector<std::vector<double>> rows;  ///< one value per column each
  std::vector<std::size_t> row_ends;      ///< byte offset just past each row's line (incl. its newline)
  std::size_t header_end = 0;             ///< byte offset just past the header line

  /// The index of `name` among the columns, or -1.
  int column(std::string_view name) const;
  /// The last row whose first column is at most `key`, or nullptr when none is (rows in order of the first
  /// column, as progress.csv's env_steps are).
  const std::vector<double>* row_at_or_before(double key) const;
};

/// The most columns a table may have (progress.csv has a few dozen).
inline constexpr std::size_t kMaxCsvColumns = 1024;

/// Parses `text` as a numeric CSV table; `source` names it in errors. Throws Error (exit 2)
/// "source:line: problem" for an empty or duplicate column name, more than kMaxCsvColumns columns, a row with
/// another number of fields, or a field that is not a number.
CsvTable parse_csv_numbers(std::string_view text, const std::string& source);

/// Reads and parses the CSV file at `path` (a regular file of at most `max_bytes`, read_file's limit unless
/// told).
CsvTable read_csv_numbers(const std::string& path, std::size_t max_bytes = std::size_t{256} << 20);

}  // namespace ivrl
