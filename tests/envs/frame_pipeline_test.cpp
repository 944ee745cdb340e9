#include "envs/frame_pipeline.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "core/error.h"
#include "envs/cartpole.h"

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

TEST(FramePipeline, StackStartsFilledWithTheFirstFrameAndShiftsOldestFirst) {
  FramePipelineEnv env(std::make_unique<BlockEnv>(1, 4, 4), config(2, 2, 4));
  EXPECT_EQ(env.spec().obs_shape, (std::vector<int>{4, 2, 2}));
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
  // R = 0, G = 50, B = 100: (0·4899 + 50·9617 + 100·1868 + 8192) >> 14 = 41.
  EXPECT_EQ(obs[0], 41);
}

TEST(FramePipeline, RgbCanStayColour) {
  FramePipelineConfig c = config(2, 2, 2);
  c.gray = false;
  FramePipelineEnv env(std::make_unique<BlockEnv>(3, 4, 4), c);
  EXPECT_EQ(env.spec().obs_shape, (std::vector<int>{6, 2, 2}));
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
