// AreaResizer: exact area means where they are representable, flat stays flat, and OpenCV's INTER_AREA
// within one grey level on random frames at the shipped pipelines' sizes.

#include "envs/area_resize.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cstdlib>
#include <random>
#include <stdexcept>
#include <vector>

namespace ivrl::envs {
namespace {

std::vector<std::uint8_t> resized(const std::vector<std::uint8_t>& src, int w, int h, int out_w, int out_h) {
  AreaResizer resizer(w, h, out_w, out_h);
  std::vector<std::uint8_t> out(static_cast<std::size_t>(out_w * out_h));
  resizer.resize(src.data(), static_cast<std::size_t>(w), out.data());
  return out;
}

TEST(AreaResize, WholeBlocksAreTheirMeans) {
  const std::vector<std::uint8_t> src = {10, 20, 30, 50,  //
                                         30, 40, 50, 70};
  EXPECT_EQ(resized(src, 4, 2, 2, 1), (std::vector<std::uint8_t>{25, 50}));
}

TEST(AreaResize, FractionalPixelsCountByTheirOverlap) {
  // 3 -> 2: output 0 covers [0, 1.5) = pixel 0 and half of pixel 1: (30 + 0.5 * 60) / 1.5 = 40; output 1:
  // (0.5 * 60 + 90) / 1.5 = 80.
  EXPECT_EQ(resized({30, 60, 90}, 3, 1, 2, 1), (std::vector<std::uint8_t>{40, 80}));
  // 5 -> 2 vertically: (10 + 20 + 0.5 * 40) / 2.5 = 20, (0.5 * 40 + 80 + 100) / 2.5 = 80.
  EXPECT_EQ(resized({10, 20, 40, 80, 100}, 1, 5, 1, 2), (std::vector<std::uint8_t>{20, 80}));
}

TEST(AreaResize, FlatFramesStayFlatAtTheExtremes) {
  for (const std::uint8_t value : {std::uint8_t{0}, std::uint8_t{1}, std::uint8_t{200}, std::uint8_t{255}}) {
    const std::vector<std::uint8_t> src(520 * 440, value);
    const std::vector<std::uint8_t> out = resized(src, 520, 440, 84, 84);
    for (const std::uint8_t v : out) ASSERT_EQ(v, value);
  }
}

TEST(AreaResize, ReadsOnlyTheGivenRowsOfALargerFrame) {
  // A 2x2 crop at (1, 1) of a 4x3 frame, rows 4 bytes apart.
  const std::vector<std::uint8_t> frame = {9, 9,  9,  9,  //
                                           9, 10, 20, 9,  //
                                           9, 30, 40, 9};
  AreaResizer resizer(2, 2, 1, 1);
  std::uint8_t out = 0;
  resizer.resize(frame.data() + 5, 4, &out);
  EXPECT_EQ(out, 25);
}

TEST(AreaResize, AgreesWithOpenCvsInterAreaWithinOneGreyLevel) {
  std::mt19937 rng(7);
  struct Case {
    int w, h, out_w, out_h;
  };
  // The paper's crop of 640x480 (520x440), the tuned 160x120, a slight and an integer shrink.
  for (const Case c : {Case{520, 440, 84, 84}, Case{160, 120, 84, 84}, Case{100, 90, 84, 84}, Case{168, 168, 84, 84}}) {
    std::vector<std::uint8_t> src(static_cast<std::size_t>(c.w * c.h));
    // Smooth content plus noise, as rendered frames: flat areas, edges and texture.
    for (int y = 0; y < c.h; ++y) {
      for (int x = 0; x < c.w; ++x) {
        const int base = ((x / 13 + y / 7) % 3) * 80;
        src[static_cast<std::size_t>(y * c.w + x)] = static_cast<std::uint8_t>(base + static_cast<int>(rng() % 16));
      }
    }
    const std::vector<std::uint8_t> ours = resized(src, c.w, c.h, c.out_w, c.out_h);
    cv::Mat expected;
    cv::resize(cv::Mat(c.h, c.w, CV_8UC1, src.data()), expected, cv::Size(c.out_w, c.out_h), 0, 0, cv::INTER_AREA);
    int differ = 0;
    for (int i = 0; i < c.out_w * c.out_h; ++i) {
      const int diff = std::abs(static_cast<int>(ours[static_cast<std::size_t>(i)]) - expected.data[i]);
      ASSERT_LE(diff, 1) << c.w << "x" << c.h << " pixel " << i;
      differ += diff;
    }
    EXPECT_LT(differ, c.out_w * c.out_h / 10) << c.w << "x" << c.h;  // off by one only near a rounding tie
  }
}

TEST(AreaResize, ExtremeShrinksKeepTheMean) {
  // 480 -> 1: each source pixel's share is 65536 / 480 = 136.53; the shares are rounded cumulatively, so none
  // is negative and one bright pixel gives its true mean 255 / 480 = 0.53 -> 1 (not a wrapped share's 255).
  std::vector<std::uint8_t> row(480, 0);
  row[0] = 255;
  EXPECT_EQ(resized(row, 480, 1, 1, 1), (std::vector<std::uint8_t>{1}));
  row[0] = 0;
  row[479] = 255;
  EXPECT_EQ(resized(row, 480, 1, 1, 1), (std::vector<std::uint8_t>{1}));
  // 4093 -> 8 (about the largest render into the smallest frame, a non-integer factor): OpenCV within one grey level.
  std::mt19937 rng(11);
  std::vector<std::uint8_t> src(4093 * 24);
  for (std::uint8_t& v : src) v = static_cast<std::uint8_t>(rng() % 256);
  const std::vector<std::uint8_t> ours = resized(src, 4093, 24, 8, 3);
  cv::Mat expected;
  cv::resize(cv::Mat(24, 4093, CV_8UC1, src.data()), expected, cv::Size(8, 3), 0, 0, cv::INTER_AREA);
  for (int i = 0; i < 24; ++i) {
    EXPECT_LE(std::abs(static_cast<int>(ours[static_cast<std::size_t>(i)]) - expected.data[i]), 1) << i;
  }
}

// The band (a multiply-add per 8 pixels, for shrinks by more than 2x) gives the taps' loop's bytes exactly, on
// random frames read as crops of a wider frame (the band never reads past a row's end), at the paper's sizes
// and at shrinks whose band is 8, 16 and 32 pixels wide; a 2x or smaller shrink keeps the taps.
TEST(AreaResize, TheBandGivesTheTapsLoopsBytes) {
  std::mt19937 rng(5);
  struct Case {
    int w, h, out_w, out_h;
  };
  for (const Case c : {Case{520, 440, 84, 84}, Case{640, 480, 84, 84}, Case{301, 97, 84, 13}, Case{1000, 50, 41, 7},
                       Case{17, 9, 3, 2}}) {
    const int stride = c.w + 5;
    std::vector<std::uint8_t> frame(static_cast<std::size_t>(stride * c.h));
    for (std::uint8_t& v : frame) v = static_cast<std::uint8_t>(rng() % 256);
    AreaResizer fast(c.w, c.h, c.out_w, c.out_h);
    AreaResizer taps(c.w, c.h, c.out_w, c.out_h, AreaResizer::Kernel::kTaps);
    ASSERT_TRUE(fast.banded()) << c.w;
    ASSERT_FALSE(taps.banded());
    std::vector<std::uint8_t> a(static_cast<std::size_t>(c.out_w * c.out_h)), b(a.size());
    fast.resize(frame.data() + 2, static_cast<std::size_t>(stride), a.data());
    taps.resize(frame.data() + 2, static_cast<std::size_t>(stride), b.data());
    EXPECT_EQ(a, b) << c.w << "x" << c.h;
  }
  EXPECT_FALSE(AreaResizer(168, 168, 84, 84).banded());  // shares of exactly 1/2 do not fit 15 bits
  EXPECT_FALSE(AreaResizer(160, 120, 84, 84).banded());
  EXPECT_FALSE(AreaResizer(4093, 24, 8, 3).banded());  // 512 pixels per output: wider than the band's 32
}

TEST(AreaResize, RejectsSizesOutOfRange) {
  EXPECT_THROW(AreaResizer(0, 10, 5, 5), std::invalid_argument);
  EXPECT_THROW(AreaResizer(10, 10, 5, 16385), std::invalid_argument);
}

}  // namespace
}  // namespace ivrl::envs
