#include "agents/novelty_bonus.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <vector>

#include "agents/archive.h"
#include "core/error.h"

namespace ivrl::agents {
namespace {

NoveltyBonusOptions pixel_options(int envs) {
  NoveltyBonusOptions options;
  options.obs_shape = {2, 36, 36};
  options.pixels = true;
  options.num_envs = envs;
  options.lr = 1e-3;
  options.seed = 3;
  return options;
}

// A [B, 2, 36, 36] uint8 batch whose planes are filled with `older` and `newest` patterns.
torch::Tensor frames(const torch::Tensor& older, const torch::Tensor& newest) {
  return torch::stack({older, newest}, 1).to(torch::kUInt8);
}

TEST(NoveltyBonus, ARepeatedObservationLosesItsNoveltyAndAnUnseenOneKeepsIt) {
  torch::manual_seed(11);
  NoveltyBonus bonus(pixel_options(4));
  const torch::Tensor seen = frames(torch::zeros({4, 36, 36}), torch::randint(0, 256, {4, 36, 36}));
  const torch::Tensor unseen = frames(torch::zeros({1, 36, 36}), torch::randint(0, 256, {1, 36, 36}));
  const torch::Tensor no_done = torch::zeros({3, 4});
  const double before = bonus.novelty(seen).mean().item<double>();
  for (int i = 0; i < 200; ++i) bonus.rollout_bonus(seen.unsqueeze(0).expand({3, 4, 2, 36, 36}), seen, no_done);
  const double after = bonus.novelty(seen).mean().item<double>();
  EXPECT_LT(after, 0.05 * before) << before << " -> " << after;
  EXPECT_GT(bonus.novelty(unseen).item<double>(), 10 * after);
}

TEST(NoveltyBonus, TheBonusKeepsItsScaleAsNoveltyFalls) {
  // Revisiting the same frames, their novelty falls by orders of magnitude; the bonus is divided by the
  // recent size of the novelty sums, so it falls far less (cumulative moments would let it vanish too).
  torch::manual_seed(5);
  NoveltyBonus bonus(pixel_options(4));
  const torch::Tensor seen = frames(torch::zeros({4, 36, 36}), torch::randint(0, 256, {4, 36, 36}));
  const torch::Tensor rollout = seen.unsqueeze(0).expand({8, 4, 2, 36, 36});
  const torch::Tensor no_done = torch::zeros({8, 4});
  std::vector<double> losses, bonuses;
  for (int i = 0; i < 300; ++i) {
    bonus.rollout_bonus(rollout, seen, no_done);
    losses.push_back(bonus.last_loss());
    bonuses.push_back(bonus.last_bonus());
  }
  EXPECT_LT(losses[299], 0.05 * losses[20]);   // measured: 1/377
  EXPECT_GT(bonuses[299], 0.3 * bonuses[20]);  // measured: 2.3x (cumulative moments: 1/364)
  EXPECT_LT(bonuses[299], 5 * bonuses[20]);
}

TEST(NoveltyBonus, AnEquallyNovelWorldEarnsOneMinusGammaPerStep) {
  // One frame in every env and a predictor that barely learns: every step is as novel as every other, the
  // envs' discounted sums settle at novelty / (1 - gamma) and their spread vanishes. The bonus is novelty
  // over the sums' root mean square: 1 - gamma per step (dividing by their standard deviation instead gave
  // 29 here).
  torch::manual_seed(7);
  NoveltyBonusOptions options = pixel_options(4);
  options.lr = 1e-9;
  options.gamma = 0.99;
  NoveltyBonus bonus(options);
  const torch::Tensor frame = torch::randint(0, 256, {1, 36, 36}).expand({4, 36, 36});
  const torch::Tensor seen = frames(torch::zeros({4, 36, 36}), frame);
  const torch::Tensor rollout = seen.unsqueeze(0).expand({8, 4, 2, 36, 36});
  const torch::Tensor no_done = torch::zeros({8, 4});
  torch::Tensor last;
  for (int i = 0; i < 300; ++i) last = bonus.rollout_bonus(rollout, seen, no_done);
  EXPECT_NEAR(bonus.last_bonus(), 0.01, 0.001);
  EXPECT_LT(last.max().item<float>(), 0.011F);
}

TEST(NoveltyBonus, ScoresOnlyTheNewestPlane) {
  NoveltyBonus bonus(pixel_options(1));
  const torch::Tensor newest = torch::randint(0, 256, {1, 36, 36});
  const torch::Tensor a = frames(torch::zeros({1, 36, 36}), newest);
  const torch::Tensor b = frames(torch::full({1, 36, 36}, 255), newest);
  EXPECT_TRUE(torch::equal(bonus.novelty(a), bonus.novelty(b)));
}

TEST(NoveltyBonus, AStepThatEndsAnEpisodeEarnsNothingAndTheRestAreScaledNovelties) {
  NoveltyBonus bonus(pixel_options(2));
  const torch::Tensor obs = torch::randint(0, 256, {3, 2, 2, 36, 36}).to(torch::kUInt8);
  const torch::Tensor last = torch::randint(0, 256, {2, 2, 36, 36}).to(torch::kUInt8);
  torch::Tensor done = torch::zeros({3, 2});
  done[1][0] = 1;
  const torch::Tensor b = bonus.rollout_bonus(obs, last, done);
  ASSERT_EQ(b.sizes(), (std::vector<std::int64_t>{3, 2}));
  EXPECT_EQ(b[1][0].item<float>(), 0.F);
  EXPECT_GT(b.min().item<float>(), -1e-12F);
  EXPECT_GT(b[0][0].item<float>(), 0.F);
  EXPECT_GT(b[2][1].item<float>(), 0.F);
  EXPECT_GT(bonus.last_loss(), 0.0);
  EXPECT_NEAR(bonus.last_bonus(), b.mean().item<double>(), 1e-6);
  EXPECT_THROW(bonus.rollout_bonus(obs, last, torch::zeros({2, 2})), std::invalid_argument);
}

TEST(NoveltyBonus, TheBonusScaleDoesNotDependOnTheNoveltyScale) {
  // The same observations give the same first-rollout bonus whatever the frames' brightness: inputs are
  // standardised and the scores divided by the size of their discounted sums.
  NoveltyBonus dim(pixel_options(2));
  NoveltyBonus bright(pixel_options(2));
  const torch::Tensor pattern = torch::randint(0, 64, {4, 2, 2, 36, 36});
  const torch::Tensor no_done = torch::zeros({3, 2});
  const torch::Tensor a =
      dim.rollout_bonus(pattern.slice(0, 0, 3).to(torch::kUInt8), pattern[3].to(torch::kUInt8), no_done);
  const torch::Tensor b =
      bright.rollout_bonus((pattern.slice(0, 0, 3) * 4).to(torch::kUInt8), (pattern[3] * 4).to(torch::kUInt8), no_done);
  EXPECT_TRUE(torch::allclose(a, b, 1e-3, 1e-5)) << a << b;
}

TEST(NoveltyBonus, ASavedBonusResumesBitIdentically) {
  NoveltyBonusOptions options = pixel_options(2);
  NoveltyBonus first(options);
  const torch::Tensor obs = torch::randint(0, 256, {3, 2, 2, 36, 36}).to(torch::kUInt8);
  const torch::Tensor last = torch::randint(0, 256, {2, 2, 36, 36}).to(torch::kUInt8);
  const torch::Tensor no_done = torch::zeros({3, 2});
  first.rollout_bonus(obs, last, no_done);
  Archive archive;
  first.save(archive);
  options.seed = 99;  // other initial networks: everything must come from the archive
  NoveltyBonus second(options);
  second.load(archive);
  EXPECT_TRUE(torch::equal(first.rollout_bonus(last.unsqueeze(0).expand({3, 2, 2, 36, 36}), last, no_done),
                           second.rollout_bonus(last.unsqueeze(0).expand({3, 2, 2, 36, 36}), last, no_done)));
  NoveltyBonus vector_bonus(NoveltyBonusOptions{{4}, false, 2});
  EXPECT_ANY_THROW(vector_bonus.load(archive));
}

TEST(NoveltyBonus, VectorObservationsAreScoredWhole) {
  NoveltyBonus bonus(NoveltyBonusOptions{{4}, false, 1});
  const torch::Tensor a = torch::tensor({{0.F, 0.F, 0.F, 1.F}});
  const torch::Tensor b = torch::tensor({{1.F, 0.F, 0.F, 1.F}});
  EXPECT_FALSE(torch::equal(bonus.novelty(a), bonus.novelty(b)));
}

TEST(NoveltyBonus, FramesTooSmallForItsNetworksAreAConfigError) {
  NoveltyBonusOptions options = pixel_options(1);
  options.obs_shape = {4, 30, 30};
  try {
    NoveltyBonus bonus(options);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("4x30x30"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ac.novelty"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ivrl::agents
