// Observation videos: sizes the encoder takes (even sides, within MPEG-4's), and a file only once finished.

#include "envs/video_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "core/error.h"
#include "envs/agent_video.h"
#include "tests/test_support.h"

namespace ivrl::envs {
namespace {

EnvSpec gray_pixels(int height, int width) {
  EnvSpec spec;
  spec.name = "pixels";
  spec.obs_type = ObsType::kPixels;
  spec.obs_shape = {1, height, width};
  spec.num_actions = 1;
  return spec;
}

// The message of the EnvError that `make` throws ("no error" if none).
template <class Make>
std::string env_error_of(Make&& make) {
  return ivrl::testing::error_of<EnvError>(make, "no error");
}

// An odd side gains one black row or column (it lost one: the encoder takes even sides only).
TEST(VideoWriter, OddSidesAreRoundedUpToEven) {
  ivrl::testing::ScratchDir dir;
  const EnvSpec spec = gray_pixels(181, 241);
  VideoWriter video(dir.file("v.mp4"), spec, 35, 480);  // 480 / 241: drawn 1x
  EXPECT_EQ(video.width(), 242);
  EXPECT_EQ(video.height(), 182);
  const std::vector<std::uint8_t> frame(181 * 241, 200);
  for (int i = 0; i < 3; ++i) video.write(frame.data());
  video.finish();
  EXPECT_GT(std::filesystem::file_size(dir.file("v.mp4")), 100U);
  VideoWriter doubled(dir.file("w.mp4"), gray_pixels(85, 85), 35, 340);  // drawn 4x: 340, even already
  EXPECT_EQ(doubled.width(), 340);
}

// A tall, narrow observation scaled by its width alone would ask for 480 x 245760: refused in one line.
TEST(VideoWriter, AFrameLargerThanMpeg4TakesIsRefused) {
  ivrl::testing::ScratchDir dir;
  EXPECT_EQ(env_error_of([&] { VideoWriter(dir.file("v.mp4"), gray_pixels(4096, 8), 35, 480); }),
            "--video: a frame of 8 x 4096 pixels drawn 60x is larger than the 8192 pixels a side an MPEG-4 video "
            "holds; record a smaller observation (env.frames.width, height)");
  EXPECT_FALSE(std::filesystem::exists(dir.file("v.mp4")));
}

// The evaluation video scales its view to at least 336 rows: an observation 4096 wide and 8 tall would be
// 172,032 pixels wide, past what MPEG-4 holds: refused in one line, nothing written.
TEST(AgentVideoWriter, AViewWiderThanMpeg4TakesIsRefused) {
  ivrl::testing::ScratchDir dir;
  EXPECT_EQ(env_error_of([&] { AgentVideoWriter(dir.file("v.mp4"), gray_pixels(8, 4096), 1, 35); }),
            "--video: a frame of 4096 x 8 pixels drawn 42x beside the panel is wider than the 8192 pixels an MPEG-4 "
            "video holds; record a smaller observation (env.frames.width, height)");
  EXPECT_FALSE(std::filesystem::exists(dir.file("v.mp4")));
  const AgentVideoWriter fine(dir.file("w.mp4"), gray_pixels(84, 84), 1, 35);
  EXPECT_EQ(fine.height(), 336);
}

// A scenario may have up to 8 utilities: the panel's bars, values and action line fit in the frame (its last
// line is 152 + 38 K rows down), which grows below the view to hold them.
TEST(AgentVideoWriter, ThePanelOfEightUtilitiesFitsTheFrame) {
  ivrl::testing::ScratchDir dir;
  EnvSpec spec = gray_pixels(84, 84);
  for (int k = 0; k < 8; ++k) spec.utilities.push_back({"u" + std::to_string(k), 1.F, ""});
  AgentVideoWriter video(dir.file("v.mp4"), spec, 1, 35);
  EXPECT_EQ(video.height(), 466);  // 162 + 38 x 8, past the view's 336
  EXPECT_EQ(video.width(), 336 + AgentVideoWriter::kPanelWidth);
  const std::vector<std::uint8_t> frame(84 * 84, 100);
  AgentPanel panel;
  panel.weights.assign(8, 0.125F);
  panel.utilities.assign(8, 0.F);
  panel.action = "ATTACK";
  video.write(frame.data(), panel);
  video.finish();
  EXPECT_GT(std::filesystem::file_size(dir.file("v.mp4")), 100U);
}

}  // namespace
}  // namespace ivrl::envs
