// Rendering sanity: walls fill the view, sprites are occluded by walls, formats and buffers agree.

#include "envs/game/renderer.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace ivrl::envs::game
