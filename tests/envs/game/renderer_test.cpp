// Rendering sanity: walls fill the view, sprites are occluded by walls, formats and buffers agree.

#include "envs/game/renderer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "envs/gray.h"
#include "envs/registry.h"
#include "tests/envs/game/scenario_fixture.h"

namespace ivrl::envs::game {
namespace {

std::shared_ptr<const Scenario> pillar_room(const std::string& monsters) {
  return parse_scenario(
      "name: pillar\nbuttons: [ATTACK]\nmap:\n  ceiling_height: 128\n  walls:\n"
      "    - loop: [[-1024, -1024], [1024, -1024], [1024, 1024], [-1024, 1024]]\n"
      "    - loop: [[240, -40], [280, -40], [280, 40], [240, 40]]\n      texture: metal\n"
      "player: {position: [0, 0]}\nmonsters: " +
          monsters + "\nutilities: [{name: kills, quantity: kills}]\n",
      "pillar.yaml");
}

RenderOptions with_buffers(int width, int height) {
  RenderOptions options;
  options.width = width;
  options.height = height;
  options.depth = true;
  options.labels = true;
  options.weapon = false;
  return options;
}

TEST(Renderer, AWallInFrontFillsTheCentreColumn) {
  Game game(pillar_room("[]"));
  game.reset(0);
  Renderer renderer(make_assets(), with_buffers(160, 120));
  std::vector<std::uint8_t> frame(renderer.frame_bytes());
  renderer.render(game, frame.data());
  // The pillar face at x = 240: perpendicular distance 240 in the centre columns.
  for (int y = 31; y < 74; ++y) EXPECT_FLOAT_EQ(renderer.depth()[static_cast<std::size_t>(y) * 160 + 80], 240.F);
  // Wall height on screen: (128 − 41)·80/240 = 29 rows above the horizon, 41·80/240 = 13.7 below.
  EXPECT_FLOAT_EQ(renderer.depth()[static_cast<std::size_t>(60 - 28) * 160 + 80], 240.F);
  EXPECT_NE(renderer.depth()[static_cast<std::size_t>(60 - 31) * 160 + 80], 240.F);
  EXPECT_FLOAT_EQ(renderer.depth()[static_cast<std::size_t>(60 + 13) * 160 + 80], 240.F);
  EXPECT_NE(renderer.depth()[static_cast<std::size_t>(60 + 15) * 160 + 80], 240.F);
}

TEST(Renderer, ASpriteBehindAWallIsHiddenAndVisibleOnceInTheOpen) {
  Game game(pillar_room("[{class: Demon, position: [600, 0], angle: 0}]"));
  game.reset(0);
  Renderer renderer(make_assets(), with_buffers(160, 120));
  std::vector<std::uint8_t> frame(renderer.frame_bytes());
  renderer.render(game, frame.data());
  int demon_pixels = 0;
  for (std::uint16_t label : renderer.labels()) demon_pixels += label == 1 ? 1 : 0;
  EXPECT_EQ(demon_pixels, 0);
  game.mutable_monster(0).pos = {600, 300};  // beside the pillar, in view (≈ 26.6° to the left)
  renderer.render(game, frame.data());
  int left_half = 0;
  for (int y = 0; y < 120; ++y) {
    for (int x = 0; x < 160; ++x) {
      if (renderer.labels()[static_cast<std::size_t>(y) * 160 + static_cast<std::size_t>(x)] == 1) {
        ++demon_pixels;
        left_half += x < 80 ? 1 : 0;
      }
    }
  }
  EXPECT_GT(demon_pixels, 30);
  EXPECT_EQ(left_half, demon_pixels);
}

TEST(Renderer, GrayIsTheLumaOfRgb) {
  Game game(pillar_room("[{class: Demon, position: [600, 300]}]"));
  game.reset(0);
  RenderOptions gray_options = with_buffers(64, 48);
  RenderOptions rgb_options = gray_options;
  rgb_options.format = PixelFormat::kRgb24;
  Renderer gray(make_assets(), gray_options);
  Renderer rgb(make_assets(), rgb_options);
  std::vector<std::uint8_t> g(gray.frame_bytes());
  std::vector<std::uint8_t> c(rgb.frame_bytes());
  ASSERT_EQ(c.size(), 3 * g.size());
  gray.render(game, g.data());
  rgb.render(game, c.data());
  int far_off = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const int expected = luma(c[i], c[g.size() + i], c[2 * g.size() + i]);
    far_off += std::abs(expected - g[i]) > 3 ? 1 : 0;  // shading rounds each channel separately
  }
  EXPECT_EQ(far_off, 0);
}

TEST(Renderer, RendersAnyResolution) {
  Game game(pillar_room("[]"));
  game.reset(0);
  for (auto [w, h] : {std::pair{8, 8}, std::pair{320, 240}, std::pair{640, 480}, std::pair{84, 84}}) {
    Renderer renderer(make_assets(), with_buffers(w, h));
    std::vector<std::uint8_t> frame(renderer.frame_bytes());
    renderer.render(game, frame.data());
    EXPECT_FLOAT_EQ(
        renderer
            .depth()[static_cast<std::size_t>(h / 2) * static_cast<std::size_t>(w) + static_cast<std::size_t>(w / 2)],
        240.F);
  }
  EXPECT_THROW(Renderer(make_assets(), with_buffers(4, 4)), std::invalid_argument);
}

// With light 0 and an odd height the horizon row's distance was infinite and its shade 0 x -inf = NaN, cast
// to an index far out of the shade table (a segfault).
TEST(Renderer, ADarkMapAtAnOddHeightRendersWithFiniteDepths) {
  Game game(
      parse_scenario("name: dark\nbuttons: [ATTACK]\nmap:\n  light: 0\n  walls:\n"
                     "    - loop: [[-256, -256], [256, -256], [256, 256], [-256, 256]]\n"
                     "player: {position: [0, 0]}\nutilities: [{name: kills, quantity: kills}]\n",
                     "dark.yaml"));
  game.reset(0);
  for (const PixelFormat format : {PixelFormat::kGray8, PixelFormat::kRgb24}) {
    for (auto [w, h] : {std::pair{160, 121}, std::pair{161, 121}, std::pair{9, 9}}) {
      RenderOptions options = with_buffers(w, h);
      options.format = format;
      Renderer renderer(make_assets(), options);
      std::vector<std::uint8_t> frame(renderer.frame_bytes());
      renderer.render(game, frame.data());
      for (const float d : renderer.depth()) ASSERT_TRUE(std::isfinite(d)) << w << "x" << h;
    }
  }
}

// Plays Defend the Center with random actions in two envs, one told to render only `window`, and checks that
// every frame inside the window is the full render's, bit for bit, and that nothing outside is written.
void expect_window_renders_exactly(const std::string& format, const PixelWindow& window) {
  EnvConfig config;
  config.name = "defend_the_center";
  config.game.width = 320;
  config.game.height = 240;
  config.game.format = format;
  const auto full = make_env_factory(config)(0);
  const auto windowed = make_env_factory(config)(0);
  windowed->set_read_window(window);
  const EnvSpec& spec = full->spec();
  const int channels = spec.obs_shape[0];
  std::vector<std::uint8_t> a(spec.obs_bytes());
  std::vector<std::uint8_t> b(spec.obs_bytes(), 0xAB);
  full->reset(5, ObsSlot(a.data(), a.size()));
  windowed->reset(5, ObsSlot(b.data(), b.size()));
  Rng rng(3);
  int differing = 0;
  int written_outside = 0;
  for (int step = 0; step < 150; ++step) {
    const int action = static_cast<int>(rng.below(static_cast<std::uint32_t>(spec.num_actions)));
    const StepResult ra = full->step(action, ObsSlot(a.data(), a.size()));
    const StepResult rb = windowed->step(action, ObsSlot(b.data(), b.size()));
    ASSERT_EQ(ra.reward, rb.reward);
    for (int c = 0; c < channels; ++c) {
      for (int y = 0; y < 240; ++y) {
        for (int x = 0; x < 320; ++x) {
          const std::size_t i =
              (static_cast<std::size_t>(c) * 240 + static_cast<std::size_t>(y)) * 320 + static_cast<std::size_t>(x);
          const bool inside =
              x >= window.x && x < window.x + window.width && y >= window.y && y < window.y + window.height;
          if (inside) differing += a[i] != b[i] ? 1 : 0;
          if (!inside) written_outside += b[i] != 0xAB ? 1 : 0;
        }
      }
    }
    if (ra.done()) break;
  }
  EXPECT_EQ(differing, 0) << format;
  EXPECT_EQ(written_outside, 0) << format;
}

TEST(Renderer, AWindowDrawsExactlyTheFullRendersPixelsAndNothingElse) {
  // The paper's crop (3/32 of the width off each side, 1/12 of the height off the bottom), and a window
  // that cuts walls, sprites and the weapon at its top and left edges.
  for (const char* format : {"gray", "rgb"}) {
    expect_window_renders_exactly(format, PixelWindow{30, 0, 260, 220});
    expect_window_renders_exactly(format, PixelWindow{7, 103, 201, 131});
  }
}

// Plays Defend the Center at RGB in two envs, one told that only the gray is read (and, when `window` is
// given, only that window), and checks that its first plane is the gray of the full RGB render, bit for bit,
// inside the window, and that nothing else is written.
void expect_gray_of_rgb_exactly(const PixelWindow& window) {
  EnvConfig config;
  config.name = "defend_the_center";
  config.game.width = 320;
  config.game.height = 240;
  config.game.format = "rgb";
  const auto full = make_env_factory(config)(0);
  const auto gray = make_env_factory(config)(0);
  ASSERT_TRUE(gray->set_read_gray());
  gray->set_read_window(window);
  const EnvSpec& spec = full->spec();
  std::vector<std::uint8_t> a(spec.obs_bytes());
  std::vector<std::uint8_t> b(spec.obs_bytes(), 0xAB);
  full->reset(9, ObsSlot(a.data(), a.size()));
  gray->reset(9, ObsSlot(b.data(), b.size()));
  const std::size_t plane = 320 * 240;
  Rng rng(4);
  int differing = 0;
  int written_outside = 0;
  int frames = 0;
  for (int step = 0; step < 200; ++step, ++frames) {
    const int action = static_cast<int>(rng.below(static_cast<std::uint32_t>(spec.num_actions)));
    const StepResult ra = full->step(action, ObsSlot(a.data(), a.size()));
    const StepResult rb = gray->step(action, ObsSlot(b.data(), b.size()));
    ASSERT_EQ(ra.reward, rb.reward);
    for (std::size_t i = 0; i < plane; ++i) {
      const int x = static_cast<int>(i % 320);
      const int y = static_cast<int>(i / 320);
      const bool inside = x >= window.x && x < window.x + window.width && y >= window.y && y < window.y + window.height;
      if (inside) differing += b[i] != gray_of_rgb(a[i], a[plane + i], a[2 * plane + i]) ? 1 : 0;
      if (!inside) written_outside += b[i] != 0xAB ? 1 : 0;
      written_outside += (b[plane + i] != 0xAB ? 1 : 0) + (b[2 * plane + i] != 0xAB ? 1 : 0);
    }
    if (ra.done()) break;
  }
  EXPECT_GT(frames, 50);
  EXPECT_EQ(differing, 0);
  EXPECT_EQ(written_outside, 0);
}

TEST(Renderer, GrayOfRgbIsTheGrayOfTheRgbRenderBitForBit) {
  expect_gray_of_rgb_exactly(PixelWindow{0, 0, 320, 240});
  expect_gray_of_rgb_exactly(PixelWindow{30, 0, 260, 220});  // the paper's crop
}

TEST(Renderer, OnlyAnRgbRendererDrawsTheGrayOfRgb) {
  Renderer renderer(make_assets(), with_buffers(160, 120));
  EXPECT_THROW(renderer.set_gray_of_rgb(), std::logic_error);
  EnvConfig config;
  config.name = "defend_the_center";
  config.game.format = "gray";
  EXPECT_FALSE(make_env_factory(config)(0)->set_read_gray());
}

TEST(Renderer, AWindowMustBeANonEmptyPartOfTheFrame) {
  Renderer renderer(make_assets(), with_buffers(160, 120));
  EXPECT_THROW(renderer.set_window(0, 0, 161, 120), std::invalid_argument);
  EXPECT_THROW(renderer.set_window(-1, 0, 10, 10), std::invalid_argument);
  EXPECT_THROW(renderer.set_window(10, 10, 10, 20), std::invalid_argument);
  EXPECT_NO_THROW(renderer.set_window(0, 0, 160, 120));
}

}  // namespace
}  // namespace ivrl::envs::game
