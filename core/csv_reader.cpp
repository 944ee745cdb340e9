#include "core/csv_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <system_error>

#include "core/error.h"
#include "core/files.h"
#include "core/text.h"

namespace ivrl {

int CsvTable::column(std::string_view name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

const std::vector<double>* CsvTable::row_at_or_before(double key) const {
  const auto after = std::upper_bound(rows.begin(), rows.end(), key,
                                      [](double k, const std::vector<double>& row) { return k < row[0]; });
  return after == rows.begin() ? nullptr : &*(after - 1);
}

namespace {

// The fields of `line`, but at most `max_fields` + 1 (enough to tell that there are too many).
std::vector<std::string_view> split_fields(std::string_view line, std::size_t max_fields) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (fields.size() <= max_fields) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
  return fields;
}

bool parse_number(std::string_view field, double* value) {
  if (field == "nan" || field == "-nan") {
    *value = std::nan("");
    return true;
  }
  if (field == "inf" || field == "-inf") {
    *value = field[0] == '-' ? -HUGE_VAL : HUGE_VAL;
    return true;
  }
  if (field.empty() || field.size() > 64) return false;
  // Decimal only, whatever the locale: strtod would also take "0x12", " 5" and "+5".
  const char* const end = field.data() + field.size();
  const auto [stop, error] = std::from_chars(field.data(), end, *value, std::chars_format::general);
  return stop == end && error == std::errc() && std::isfinite(*value);
}

}  // namespace

CsvTable parse_csv_numbers(std::string_view text, const std::string& source) {
  CsvTable table;
  std::size_t pos = 0;
  std::size_t line_number = 0;
  while (pos < text.size()) {
    ++line_number;
    const std::size_t newline = text.find('\n', pos);
    const std::size_t end = newline == std::string_view::npos ? text.size() : newline;
    std::string_view line = text.substr(pos, end - pos);
    pos = newline == std::string_view::npos ? text.size() : newline + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // Windows line endings
    const std::vector<std::string_view> fields =
        split_fields(line, line_number == 1 ? kMaxCsvColumns : table.columns.size());
    if (line_number == 1) {
      if (fields.size() > kMaxCsvColumns) {
        throw Error(
            fmt::format("{}:1: the header has more than {} columns; is it a progress.csv?", source, kMaxCsvColumns));
      }
      std::set<std::string_view> seen;
      for (const std::string_view name : fields) {
        if (name.empty() || has_control_characters(name)) {
          throw Error(
              fmt::format("{}:1: the header has an empty or unprintable column name; is it a CSV file?", source));
        }
        if (!seen.insert(name).second) {
          throw Error(
              fmt::format("{}:1: column '{}' appears twice in the header", source, printable(name.substr(0, 64))));
        }
        table.columns.emplace_back(name);
      }
      table.header_end = pos;
      continue;
    }
    if (line.empty() && pos == text.size()) break;  // a final empty line
    if (fields.size() != table.columns.size()) {
      throw Error(fmt::format("{}:{}: {} fields where the header has {}", source, line_number,
                              fields.size() > table.columns.size() ? "more" : std::to_string(fields.size()),
                              table.columns.size()));
    }
    std::vector<double> row(fields.size());
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (!parse_number(fields[i], &row[i])) {
        throw Error(fmt::format("{}:{}: {} = '{}' is not a number", source, line_number,
                                printable(std::string_view(table.columns[i]).substr(0, 64)),
                                printable(fields[i].substr(0, 64))));
      }
    }
    table.rows.push_back(std::move(row));
    table.row_ends.push_back(pos);
  }
  if (table.columns.empty()) throw Error(fmt::format("{}: is empty; it has no header line", source));
  return table;
}

CsvTable read_csv_numbers(const std::string& path, std::size_t max_bytes) {
  return parse_csv_numbers(read_file(path, max_bytes), path);
}

}  // namespace ivrl
