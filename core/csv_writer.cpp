#include "core/csv_writer.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "core/error.h"
#include "core/files.h"

namespace ivrl {

namespace {
std::string header_line(const std::vector<std::string>& columns) {
  std::string line;
  for (const std::string& column : columns) {
    if (column.find_first_of(",\"\n") != std::string::npos) {
      throw std::invalid_argument("CSV column name '" + column + "' contains a separator");
    }
    line += (line.empty() ? "" : ",") + column;
  }
  return line;
}

std::string first_line_of(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}
}  // namespace

CsvWriter::CsvWriter(std::string path, std::vector<std::string> columns)
    : path_(std::move(path)), columns_(std::move(columns)) {
  const std::string header = header_line(columns_);
  file_ = open_for_appending(path_, /*binary=*/false);  // first: never a link, so the header read is this file's
  const std::string existing = first_line_of(path_);
  if (!existing.empty() && existing != header) {
    std::fclose(file_);
    file_ = nullptr;
    throw IoError(
        fmt::format("{}: has columns '{}' but this run writes '{}'; use a new run directory", path_, existing, header));
  }
  if (existing.empty()) write_text(header + "\n");
}

CsvWriter::~CsvWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void CsvWriter::write_row(const std::vector<double>& values) {
  if (values.size() != columns_.size()) {
    throw std::invalid_argument(
        fmt::format("{}: row has {} values for {} columns", path_, values.size(), columns_.size()));
  }
  line_.clear();
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) line_ += ',';
    if (std::isfinite(values[i])) {
      fmt::format_to(std::back_inserter(line_), "{}", values[i]);
    } else {
      line_ += std::isnan(values[i]) ? "nan" : (values[i] > 0 ? "inf" : "-inf");
    }
  }
  line_ += '\n';
  write_text(line_);
}

void CsvWriter::write_text(const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() || std::fflush(file_) != 0) {
    const int error = errno;
    throw IoError(fmt::format("{}: write failed: {}{}", path_, std::strerror(error),
                              write_failure_fix(error, /*resumable=*/true)),
                  exit_code_for_errno(error));
  }
}

}  // namespace ivrl
