#pragma once
// Appends rows of numbers under a fixed header (progress.csv). Each row is flushed as it is written, so a
// crash loses at most the row being written.

#include <cstdio>
#include <string>
#include <vector>

namespace ivrl {

class CsvWriter {
 public:
  /// Opens `path` for appending. A new or empty file gets the header `columns`; an existing file must
  /// already have exactly that header (a resumed run), else IoError names both headers.
  CsvWriter(std::string path, std::vector<std::string> columns);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  /// Writes one row; `values` must have one entry per column. Throws IoError if the disk refuses it.
  void write_row(const std::vector<double>& values);
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  void write_text(const std::string& text);

  std::string path_;
  std::vector<std::string> columns_;
  std::FILE* file_ = nullptr;
  std::string line_;  ///< reused row buffer
};

}  // namespace ivrl
