#include "envs/game/monster_class.h"

namespace ivrl::envs::game {

namespace {
using A = FrameAction;
// The hitscanners' spread: Random2() << 20, i.e. (r1 − r2) · 360/4096 degrees (±22.41°, triangular).
constexpr double kSpread = 255 * 360.0 / 4096;

// State timings follow Doom's info.c (and ZDoom's ScriptedMarine for the chainsaw marine).
// clang-format off
constexpr std::array<MonsterClass, kNumMonsterKinds> kClasses = {{
    // name, hp, radius, height, speed, chase tics, pain chance, pain tics, melee?, ranged?,
    // melee frames, ranged frames, melee damage, ranged damage, pellets, spread°, projectile speed (normal, fast),
    // projectile radius, mass
    {"ZombieMan", 20, 20, 56, 8, 4, 200, 6, false, true,
     {},
     {{{{10, A::kFaceTarget}, {8, A::kHitscan}, {8, A::kNone}}}, 3, 0},
     {}, {3, 5}, 1, kSpread, 0, 0, 0, 100},
    {"ShotgunGuy", 30, 20, 56, 8, 3, 170, 6, false, true,
     {},
     {{{{10, A::kFaceTarget}, {10, A::kHitscan}, {10, A::kNone}}}, 3, 0},
     {}, {3, 5}, 3, kSpread, 0, 0, 0, 100},
    {"ChaingunGuy", 70, 20, 56, 8, 3, 170, 6, false, true,
     {},
     {{{{10, A::kFaceTarget}, {4, A::kHitscan}, {4, A::kHitscan}, {1, A::kRefire}}}, 4, 1},
     {}, {3, 5}, 1, kSpread, 0, 0, 0, 100},
    {"DoomImp", 60, 20, 56, 8, 3, 200, 4, true, true,
     {{{{8, A::kFaceTarget}, {8, A::kFaceTarget}, {6, A::kMissile}}}, 3, 0},
     {{{{8, A::kFaceTarget}, {8, A::kFaceTarget}, {6, A::kMissile}}}, 3, 0},
     {3, 8}, {3, 8}, 0, 0, 10, 20, 6, 100},
    {"Demon", 150, 30, 56, 10, 2, 180, 4, true, false,
     {{{{8, A::kFaceTarget}, {8, A::kFaceTarget}, {8, A::kMelee}}}, 3, 0},
     {},
     {4, 10}, {}, 0, 0, 0, 0, 0, 400},
    {"MarineChainsaw", 100, 16, 56, 8, 4, 160, 8, true, false,
     {{{{4, A::kFaceTarget}, {4, A::kMelee}, {0, A::kRefire}}}, 3, 1},
     {},
     {2, 10}, {}, 0, 0, 0, 0, 0, 100},
    {"HellKnight", 500, 24, 64, 8, 3, 50, 4, true, true,
     {{{{8, A::kFaceTarget}, {8, A::kFaceTarget}, {8, A::kMissile}}}, 3, 0},
     {{{{8, A::kFaceTarget}, {8, A::kFaceTarget}, {8, A::kMissile}}}, 3, 0},
     {10, 8}, {8, 8}, 0, 0, 15, 20, 6, 1000},
    {"Cacodemon", 400, 31, 56, 8, 3, 128, 12, true, true,
     {{{{5, A::kFaceTarget}, {5, A::kFaceTarget}, {5, A::kMissile}}}, 3, 0},
     {{{{5, A::kFaceTarget}, {5, A::kFaceTarget}, {5, A::kMissile}}}, 3, 0},
     {10, 6}, {5, 8}, 0, 0, 10, 20, 6, 400},
}};
// clang-format on
}  // namespace

const MonsterClass& monster_class(MonsterKind kind) {
  return kClasses[static_cast<std::size_t>(kind)];
}

std::optional<MonsterKind> monster_kind_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kClasses.size(); ++i) {
    if (kClasses[i].name == name) return static_cast<MonsterKind>(i);
  }
  if (name == "Marine") return MonsterKind::kMarineChainsaw;
  return std::nullopt;
}

std::string_view monster_kind_names() {
  return "ZombieMan, ShotgunGuy, ChaingunGuy, DoomImp, Demon, MarineChainsaw (or Marine), HellKnight, Cacodemon";
}

}  // namespace ivrl::envs::game
