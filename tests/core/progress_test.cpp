#include "core/progress.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace ivrl {
namespace {

// Reads everything written to a tmpfile() so far.
std::string contents(std::FILE* file) {
  std::fflush(file);
  std::rewind(file);
  std::string text;
  for (int c = std::fgetc(file); c != EOF; c = std::fgetc(file)) text += static_cast<char>(c);
  return text;
}

TEST(Progress, FormatsCountsAndDurations) {
  EXPECT_EQ(format_count(0), "0");
  EXPECT_EQ(format_count(999), "999");
  EXPECT_EQ(format_count(1000), "1,000");
  EXPECT_EQ(format_count(1234567), "1,234,567");
  EXPECT_EQ(format_count(-1234), "-1,234");
  EXPECT_EQ(format_count(INT64_MIN), "-9,223,372,036,854,775,808");  // its magnitude does not fit an int64
  EXPECT_EQ(format_duration(42), "42s");
  EXPECT_EQ(format_duration(308), "5m08s");
  EXPECT_EQ(format_duration(3720), "1h02m");
  EXPECT_EQ(format_duration(-1), "?");
}

TEST(Progress, RendersStepsRatesEtaAndScore) {
  double now = 100.0;
  ProgressLine line(stderr, ProgressOptions{1000, 0, false, 0.1, 10.0}, [&] { return now; });
  ProgressSnapshot snapshot{250, 1000, 3.14159};
  EXPECT_EQ(line.render(snapshot, 110.0), "steps 250/1,000 (25.0%) | 25 steps/s, 100 frames/s | ETA 30s | score 3.14");
  snapshot.last_score.reset();
  EXPECT_EQ(line.render(snapshot, 110.0), "steps 250/1,000 (25.0%) | 25 steps/s, 100 frames/s | ETA 30s | score -");
}

TEST(Progress, ResumedRunCountsOnlyNewStepsInTheRate) {
  ProgressLine line(stderr, ProgressOptions{1000, 500, false, 0.1, 10.0}, [] { return 0.0; });
  EXPECT_EQ(line.render(ProgressSnapshot{600, 600, {}}, 10.0),
            "steps 600/1,000 (60.0%) | 10 steps/s, 10 frames/s | ETA 40s | score -");
}

TEST(Progress, PlainOutputPrintsOneLinePerInterval) {
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  double now = 0.0;
  ProgressLine line(out, ProgressOptions{100, 0, false, 0.1, 10.0}, [&] { return now; });
  for (int step = 1; step <= 100; ++step) {
    now = step * 0.5;  // 2 steps per second; a line every 10 s = every 20 steps
    line.update(ProgressSnapshot{step, step, {}});
  }
  line.finish(ProgressSnapshot{100, 100, 1.0});
  const std::string text = contents(out);
  std::fclose(out);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 6);  // at 20, 40, 60, 80, 100 steps, then finish
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_NE(text.find("steps 20/100 (20.0%) | 2 steps/s, 2 frames/s | ETA 40s | score -\n"), std::string::npos) << text;
  EXPECT_NE(text.find("steps 100/100 (100.0%) | 2 steps/s, 2 frames/s | ETA 0s | score 1.00\n"), std::string::npos)
      << text;
}

TEST(Progress, TerminalOutputRedrawsInPlace) {
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  double now = 0.0;
  ProgressLine line(out, ProgressOptions{0, 0, true, 0.1, 10.0}, [&] { return now; });
  now = 1.0;
  line.update(ProgressSnapshot{10000, 10000, {}});
  now = 2.0;
  line.update(ProgressSnapshot{10, 10, {}});
  line.finish(ProgressSnapshot{10, 10, {}});
  const std::string text = contents(out);
  std::fclose(out);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\r'), 3);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1);
  // The shorter second line is padded over the first.
  EXPECT_NE(text.find("\rsteps 10 | 5 steps/s, 5 frames/s | score -   "), std::string::npos) << text;
}

}  // namespace
}  // namespace ivrl
