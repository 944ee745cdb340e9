#include "envs/frame_pipeline.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <memory>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "envs/cartpole.h"
#include "envs/registry.h"

namespace ivrl::envs {
namespace {

// A pixel env whose frame is made of 2×2 blocks: block (by, bx) of channel c holds
// 10·(by·(W/2) + bx) + step + 50·c, so an exact INTER_AREA halving yields the block values.
class BlockEnv final : public Env {
 public:
  BlockEnv(int channels, int height, int width) {
    spec_.name = "blocks";
    spec_.obs_type = ObsType::kPixels;
    spec_.obs_shape = {channels, height, width};
    spec_.num_actions = 1;
    spec_.utilities = {{"u", 1.F, ""}};
  }
  const EnvSpec& spec() const override { return spec_; }
  void reset(std::uint64_t, ObsSlot obs) override {
    step_ = 0;
    draw(obs);
  }
  StepResult step(int, ObsSlot obs) override {
    ++step_;
    draw(obs);
    return StepResult{};
  }

 private:
  void draw(ObsSlot obs) const {
    const int c_count = spec_.obs_shape[0];
    const int h = spec_.obs_shape[1];
    const int w = spec_.obs_shape[2];
    for (int c = 0; c < c_count; ++c) {
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          obs[static_cast<std::size_t>((c * h + y) * w + x)] =
              static_cast<std::uint8_t>(10 * ((y / 2) * (w / 2) + x / 2) + step_ + 50 * c);
        }
      }
    }
  }
  EnvSpec spec_;
  int step_ = 0;
};

FramePipelineConfig config(int width, int height, int stack) {
  FramePipelineConfig c;
  c.enabled = true;
  c.width = width;
  c.height = height;
  c.stack = stack;
  return c;
}

TEST(FramePipeline, AreaResizeOfAlignedBlocksIsExact) {
  FramePipelineEnv env(std::make_unique<BlockEnv>(1, 8, 8), config(4, 4, 1));
  EXPECT_EQ(env.spec().obs_shape, (std::vector<int>{1, 4, 4}));
  std::vector<std::uint8_t> obs(env.spec().obs_bytes());
  env.reset(0, ObsSlot(obs.data(), obs.size()));
  const std::vector<std::uint8_t> expected = {0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150};
  EXPECT_EQ(obs, expected);
}

TEST(FramePipeline, CropRemovesTheGivenFractions) {
  // 12×8 frame; crop bottom 1/3 (4 rows), left and right 1/4 (2 columns each): 8×4 left, halved to 4×2.
  FramePipelineConfig c = config(2, 4, 1);
  c.crop.bottom = 1.0 / 3;
  c.crop.left = 0.25;
  c.crop.right = 0.25;
  FramePipelineEnv env(std::make_unique<BlockEnv>(1, 12, 8), c);
  std::vector<std::uint8_t> obs(env.spec().obs_bytes());
  env.reset(0, ObsSlot(obs.data(), obs.size()));
  // Blocks are 4 per row; kept block columns 1..2, block rows 0..3.
  const std::vector<std::uint8_t> expected = {10, 20, 50, 60, 90, 100, 130, 140};
  EXPECT_EQ(obs, expected);
}

TEST(FramePipeline, EnlargingACropIsOpenCvsInterArea) {
  // 8x8 frame, the left and top quarter cropped (6x6 left), enlarged to 9x9: cv::resize's INTER_AREA (which
  // interpolates when enlarging), not the shrinking kernel.
  FramePipelineConfig c = config(9, 9, 1);
  c.crop.left = 0.25;
  c.crop.top = 0.25;
  FramePipelineEnv env(std::make_unique<BlockEnv>(1, 8, 8), c);
  std::vector<std::uint8_t> obs(env.spec().obs_bytes());
  env.reset(0, ObsSlot(obs.data(), obs.size()));
  std::vector<std::uint8_t> frame(64);
  BlockEnv(1, 8, 8).reset(0, ObsSlot(frame.data(), frame.size()));
  cv::Mat expected;
  cv::resize(cv::Mat(8, 8, CV_8UC1, frame.data())(cv::Rect(2, 2, 6, 6)), expected, cv::Size(9, 9), 0, 0,
             cv::INTER_AREA);
  EXPECT_EQ(obs, std::vector<std::uint8_t>(expected.datastart, expected.dataend));
}

// One axis shrinking (64 → 8 columns) and the other enlarged (8 → 16 rows): the shrinking axis is still area
// averaged, so a one-column bright bar at x = 3 is 255 / 8 ≈ 32 in output column 0 of every row (OpenCV's
// INTER_AREA interpolates here and dropped it to 0).
TEST(FramePipeline, AShrinkingAxisIsAreaAveragedWhenTheOtherEnlarges) {
  class BarEnv final : public Env {
   public:
    BarEnv() {
      spec_.name = "bar";
      spec_.obs_type = ObsType::kPixels;
      spec_.obs_shape = {1, 8, 64};
      spec_.num_actions = 1;
      spec_.utilities = {{"u", 1.F, ""}};
    }
    const EnvSpec& spec() const override { return spec_; }
    void reset(std::uint64_t, ObsSlot obs) override { draw(obs); }
    StepResult step(int, ObsSlot obs) override {
      draw(obs);
      return StepResult{};
    }

   private:
    static void draw(ObsSlot obs) {
      for (std::size_t i = 0; i < obs.size(); ++i) obs[i] = i % 64 == 3 ? 255 : 0;
    }
    EnvSpec spec_;
  };
  FramePipelineEnv env(std::make_unique<BarEnv>(), config(8, 16, 1));
  std::vector<std::uint8_t> obs(env.spec().obs_bytes());
  env.reset(0, ObsSlot(obs.data(), obs.size()));
  for (int y = 0; y < 16; ++y) {
    EXPECT_EQ(obs[static_cast<std::size_t>(y * 8)], 32) << "row " << y;
    for (int x = 1; x < 8; ++x) EXPECT_EQ(obs[static_cast<std::size_t>(y * 8 + x)], 0) << y << ", " << x;
  }
}

TEST(FramePipeline, StackStartsFilledWithTheFirstFrameAndShiftsOldestFirst) {
  FramePipelineEnv env(std::make_unique<BlockEnv>(1, 4, 4), config(2, 2, 4));
  EXPECT_EQ(env.spec().obs_shape, (std::vector<int>{4, 2, 2}));
  EXPECT_EQ(env.spec().frame_stack, 4);  // what downstream code (replay buffer, video) needs to split frames
  EXPECT_EQ(env.spec().frame_channels(), 1);
  std::vector<std::uint8_t> obs(env.spec().obs_bytes());
  env.reset(0, ObsSlot(obs.data(), obs.size()));
  const std::vector<std::uint8_t> first = {0, 10, 20, 30};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(std::vector<std::uint8_t>(obs.begin() + 4 * k, obs.begin() + 4 * k + 4), first) << k;
  }
  env.step(0, ObsSlot(obs.data(), obs.size()));
  env.step(0, ObsSlot(obs.data(), obs.size()));
  const std::vector<std::uint8_t> expected = {0, 10, 20, 30, 0, 10, 20, 30, 1, 11, 21, 31, 2, 12, 22, 32};
  EXPECT_EQ(obs, expected);
  for (int s = 0; s < 3; ++s) env.step(0, ObsSlot(obs.data(), obs.size()));
  EXPECT_EQ(obs[0], 2);   // oldest: step 2
  EXPECT_EQ(obs[12], 5);  // newest: step 5
}

TEST(FramePipeline, RgbBecomesBt601Gray) {
  FramePipelineEnv env(std::make_unique<BlockEnv>(3, 2, 2), config(1, 1, 1));
  std::vector<std::uint8_t> obs(env.spec().obs_bytes());
  env.reset(0, ObsSlot(obs.data(), obs.size()));
  // R = 0, G = 50, B = 100: (0·9798 + 50·19235 + 100·3735 + 16384) >> 15 = 41 (OpenCV's fixed point).
  EXPECT_EQ(obs[0], 41);
}

// A pixel env of uniformly random bytes.
class NoiseEnv final : public Env {
 public:
  NoiseEnv(int channels, int height, int width) {
    spec_.name = "noise";
    spec_.obs_type = ObsType::kPixels;
    spec_.obs_shape = {channels, height, width};
    spec_.num_actions = 1;
    spec_.utilities = {{"u", 1.F, ""}};
  }
  const EnvSpec& spec() const override { return spec_; }
  void reset(std::uint64_t seed, ObsSlot obs) override {
    rng_ = Rng(seed);
    for (auto& byte : obs) byte = static_cast<std::uint8_t>(rng_.below(256));
  }
  StepResult step(int, ObsSlot obs) override {
    for (auto& byte : obs) byte = static_cast<std::uint8_t>(rng_.below(256));
    return StepResult{};
  }

 private:
  EnvSpec spec_;
  Rng rng_{0};
};

TEST(FramePipeline, RgbGrayIsOpenCvsCvtColorBitForBitUnderACrop) {
  FramePipelineConfig c = config(1, 1, 1);
  c.crop.left = 0.1;  // 4 of 40 columns
  c.crop.top = 0.2;   // 6 of 30 rows
  c.width = 36;       // the crop's own size: the resize copies
  c.height = 24;
  FramePipelineEnv env(std::make_unique<NoiseEnv>(3, 30, 40), c);
  std::vector<std::uint8_t> obs(env.spec().obs_bytes());
  env.reset(17, ObsSlot(obs.data(), obs.size()));

  std::vector<std::uint8_t> raw(3 * 30 * 40);
  NoiseEnv(3, 30, 40).reset(17, ObsSlot(raw.data(), raw.size()));
  std::vector<std::uint8_t> interleaved(raw.size());
  for (std::size_t i = 0; i < 1200; ++i) {
    for (std::size_t ch = 0; ch < 3; ++ch) interleaved[3 * i + ch] = raw[ch * 1200 + i];
  }
  cv::Mat gray;
  cv::cvtColor(cv::Mat(30, 40, CV_8UC3, interleaved.data()), gray, cv::COLOR_RGB2GRAY);
  const cv::Mat expected = gray(cv::Rect(4, 6, 36, 24)).clone();
  for (int y = 0; y < 24; ++y) {
    for (int x = 0; x < 36; ++x) {
      ASSERT_EQ(obs[static_cast<std::size_t>(y * 36 + x)], expected.at<std::uint8_t>(y, x)) << y << "," << x;
    }
  }
}

// Forwards to an env but passes on none of the hints: the pipeline then reads the whole RGB frame and makes
// the gray itself.
class Unhinted final : public Env {
 public:
  explicit Unhinted(std::unique_ptr<Env> inner) : inner_(std::move(inner)) {}
  const EnvSpec& spec() const override { return inner_->spec(); }
  void reset(std::uint64_t seed, ObsSlot obs) override { inner_->reset(seed, obs); }
  StepResult step(int action, ObsSlot obs) override { return inner_->step(action, obs); }

 private:
  std::unique_ptr<Env> inner_;
};

TEST(FramePipeline, AGameThatDrawsTheGrayItselfGivesTheSameObservationsBitForBit) {
  EnvConfig game;
  game.name = "defend_the_center";
  game.game.width = 320;
  game.game.height = 240;
  game.game.format = "rgb";
  FramePipelineConfig c = config(84, 84, 4);
  c.crop.left = 0.09375;  // the paper's crop
  c.crop.right = 0.09375;
  c.crop.bottom = 0.0833333;
  FramePipelineEnv hinted(make_env_factory(game)(0), c);
  FramePipelineEnv plain(std::make_unique<Unhinted>(make_env_factory(game)(0)), c);
  const std::size_t bytes = hinted.spec().obs_bytes();
  std::vector<std::uint8_t> a(bytes);
  std::vector<std::uint8_t> b(bytes);
  hinted.reset(21, ObsSlot(a.data(), bytes));
  plain.reset(21, ObsSlot(b.data(), bytes));
  ASSERT_EQ(a, b);
  Rng rng(8);
  int episodes = 0;
  for (int step = 0; step < 600; ++step) {
    const int action = static_cast<int>(rng.below(static_cast<std::uint32_t>(hinted.spec().num_actions)));
    const StepResult ra = hinted.step(action, ObsSlot(a.data(), bytes));
    const StepResult rb = plain.step(action, ObsSlot(b.data(), bytes));
    ASSERT_EQ(ra.reward, rb.reward) << step;
    ASSERT_EQ(a, b) << step;
    if (ra.done()) {
      ++episodes;
      hinted.reset(100 + static_cast<std::uint64_t>(step), ObsSlot(a.data(), bytes));
      plain.reset(100 + static_cast<std::uint64_t>(step), ObsSlot(b.data(), bytes));
      ASSERT_EQ(a, b) << step;
    }
  }
  EXPECT_GE(episodes, 2);
}

TEST(FramePipeline, RgbCanStayColour) {
  FramePipelineConfig c = config(2, 2, 2);
  c.gray = false;
  FramePipelineEnv env(std::make_unique<BlockEnv>(3, 4, 4), c);
  EXPECT_EQ(env.spec().obs_shape, (std::vector<int>{6, 2, 2}));
  EXPECT_EQ(env.spec().frame_stack, 2);
  EXPECT_EQ(env.spec().frame_channels(), 3);
  std::vector<std::uint8_t> obs(env.spec().obs_bytes());
  env.reset(0, ObsSlot(obs.data(), obs.size()));
  const std::vector<std::uint8_t> frame = {0, 10, 20, 30, 50, 60, 70, 80, 100, 110, 120, 130};
  EXPECT_EQ(std::vector<std::uint8_t>(obs.begin(), obs.begin() + 12), frame);
  EXPECT_EQ(std::vector<std::uint8_t>(obs.begin() + 12, obs.end()), frame);
}

TEST(FramePipeline, RejectsVectorEnvsAndEmptyCrops) {
  EXPECT_THROW(FramePipelineEnv(std::make_unique<CartPole>(), config(84, 84, 4)), EnvError);
  FramePipelineConfig c = config(84, 84, 4);
  c.crop.left = 0.6;
  c.crop.right = 0.5;
  EXPECT_THROW(FramePipelineEnv(std::make_unique<BlockEnv>(1, 8, 8), c), EnvError);
}

}  // namespace
}  // namespace ivrl::envs
