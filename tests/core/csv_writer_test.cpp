#include "core/csv_writer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "tests/test_support.h"

namespace ivrl {
namespace {

using ivrl::testing::ScratchDir;
using ivrl::testing::slurp;

TEST(CsvWriter, WritesHeaderAndExactRows) {
  ScratchDir dir;
  const std::string path = dir.file("progress.csv");
  {
    CsvWriter csv(path, {"env_steps", "score_mean", "needs_kills"});
    csv.write_row({1000, 0.5, 0.25});
    csv.write_row({2000, -1.125, NAN});
    // Rows are flushed as written: the file is complete before the writer closes.
    EXPECT_EQ(slurp(path), "env_steps,score_mean,needs_kills\n1000,0.5,0.25\n2000,-1.125,nan\n");
  }
}

TEST(CsvWriter, ShortestRoundTripNumbers) {
  ScratchDir dir;
  CsvWriter csv(dir.file("a.csv"), {"x"});
  csv.write_row({0.1});
  csv.write_row({1e-7});
  csv.write_row({123456789012.0});
  EXPECT_EQ(slurp(dir.file("a.csv")), "x\n0.1\n1e-07\n123456789012\n");
}

TEST(CsvWriter, ReopeningAppendsUnderTheSameHeader) {
  ScratchDir dir;
  const std::string path = dir.file("progress.csv");
  { CsvWriter(path, {"a", "b"}).write_row({1, 2}); }
  { CsvWriter(path, {"a", "b"}).write_row({3, 4}); }
  EXPECT_EQ(slurp(path), "a,b\n1,2\n3,4\n");
}

TEST(CsvWriter, ReopeningWithOtherColumnsIsAnError) {
  ScratchDir dir;
  const std::string path = dir.file("progress.csv");
  { CsvWriter(path, {"a", "b"}); }
  try {
    CsvWriter csv(path, {"a", "c"});
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": has columns 'a,b' but this run writes 'a,c'; use a new run directory");
  }
}

TEST(CsvWriter, RowWidthMustMatch) {
  ScratchDir dir;
  CsvWriter csv(dir.file("a.csv"), {"a", "b"});
  EXPECT_THROW(csv.write_row({1}), std::invalid_argument);
}

TEST(CsvWriter, UnwritablePathIsAnIoError) {
  EXPECT_THROW(CsvWriter("/nonexistent-dir/progress.csv", {"a"}), IoError);
}

}  // namespace
}  // namespace ivrl
