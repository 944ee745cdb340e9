// The player's tic: turning (with Doom's slow-turn rule), thrust, friction and sliding collision, and the
// pistol/fist weapon state machine.

#include <algorithm>
#include <cmath>

#include "envs/game/game.h"

namespace ivrl::envs::game {

namespace {
constexpr double kTurnNormal = 640.0 * 360.0 / 65536.0;  // angleturn 640 → 3.516°/tic
constexpr double kTurnSlow = 320.0 * 360.0 / 65536.0;    // 1.758°/tic
constexpr int kSlowTurnTics = 6;
constexpr double kThrustScale = 2048.0 / 65536.0;
constexpr double kForwardMove = 25;
constexpr double kSideMove = 24;
constexpr double kFriction = 0.90625;
constexpr double kStopSpeed = 0x1000 / 65536.0;
constexpr double kMaxMove = 30;
constexpr double kMeleeRange = 64;
constexpr int kSwitchTics = 16;        // WEAPONTOP 32 to WEAPONBOTTOM 128 at 6 units/tic, lowering and raising each
constexpr double kPlayerRange = 8192;  // PLAYERMISSILERANGE (monsters: MISSILERANGE 2048)
// P_GunShot's refire spread: Random2() << 18, i.e. (r1 − r2) · 360/16384 degrees (±5.603°, triangular).
constexpr double kRefireSpread = 255 * 360.0 / 16384;
constexpr int kMaxAmmo = 200;

struct WeaponFrame {
  int tics;
  bool shoots;
  bool refire;
};
// Pistol: PISG A 4, B 6 (A_FirePistol), C 4, B 5 (A_ReFire); fist: 4, 4 (A_Punch), 5, 4, 5 (A_ReFire). An action
// runs as its frame is entered, so a held trigger jumps from A_ReFire straight back to the first frame:
// a shot every 14 tics (a punch every 17); released, the last frame plays its 5 tics before ready.
constexpr WeaponFrame kPistolFrames[] = {{4, false, false}, {6, true, false}, {4, false, false}, {5, false, true}};
constexpr WeaponFrame kFistFrames[] = {
    {4, false, false}, {4, true, false}, {5, false, false}, {4, false, false}, {5, false, true}};

const WeaponFrame* frames_of(Weapon weapon, int* count) {
  if (weapon == Weapon::kPistol) {
    *count = 4;
    return kPistolFrames;
  }
  *count = 5;
  return kFistFrames;
}
}  // namespace

void Game::player_think(const TicInput& input) {
  if (player_.dead) return;
  player_turn(input);
  player_move(input);
  pick_up_items();
  if (!player_.dead && player_.weapon != Weapon::kNone) player_weapon(input);
}

void Game::pick_up_items() {
  const ItemSpawn spawned{};  // what a spawner's item has in place of a scenario entry: no reward, no goal
  for (std::size_t i = 0; i < items_.size(); ++i) {
    Item& item = items_[i];
    const ItemClass& cls = item_class(item.kind);
    if (!item.present || !boxes_overlap(player_.pos, player_.radius, item.pos, cls.radius)) continue;
    const ItemSpawn& spawn = i < scenario_->items.size() ? scenario_->items[i] : spawned;
    // Doom leaves an item that would do nothing where it is (full health, full ammo, better armor).
    const bool heals = item.health > 0 && player_.health < cls.health_cap;
    const bool arms = cls.ammo > 0 && player_.ammo < kMaxAmmo;
    const bool armors = cls.armor > 0 && player_.armor < cls.armor;
    const bool hurts = cls.damage > 0;
    if (!heals && !arms && !armors && !hurts && !spawn.ends_episode && spawn.reward == 0) continue;
    if (heals) player_.health = std::min(cls.health_cap, player_.health + item.health);
    if (arms) player_.ammo = std::min(kMaxAmmo, player_.ammo + cls.ammo * ammo_factor());
    if (armors) player_.armor = cls.armor;
    scenario_reward_ += spawn.reward;
    if (spawn.ends_episode) goal_reached_ = true;
    item.present = false;
    item.respawn_tic = spawn.respawn_tics > 0 ? tic_ + spawn.respawn_tics : 0;
    if (hurts) damage_player(cls.damage, player_.pos);
    if (player_.dead) return;
  }
}

void Game::player_turn(const TicInput& input) {
  const int direction_sign = (input.turn_left ? 1 : 0) - (input.turn_right ? 1 : 0);
  if (input.turn_left || input.turn_right) {
    ++player_.turn_held;
  } else {
    player_.turn_held = 0;
  }
  const double step = player_.turn_held < kSlowTurnTics ? kTurnSlow : kTurnNormal;  // G_BuildTiccmd: tics 1..5
  player_.angle = wrap_angle(player_.angle + direction_sign * degrees_to_radians(step));
}

bool Game::player_try_move(Vec2 to) const {
  if (map().blocking_wall(to, player_.radius, &player_.pos) >= 0) return false;
  for (std::size_t i = 0; i < monsters_.size(); ++i) {
    if (!alive(static_cast<int>(i))) continue;
    const Monster& m = monsters_[i];
    if (boxes_overlap(to, player_.radius, m.pos, monster_class(m.kind).radius) &&
        box_distance(to, m.pos) <= box_distance(player_.pos, m.pos)) {
      return false;
    }
  }
  return true;
}

void Game::player_move(const TicInput& input) {
  const double forward = (input.move_forward ? kForwardMove : 0) - (input.move_backward ? kForwardMove : 0);
  const double side = (input.move_left ? kSideMove : 0) - (input.move_right ? kSideMove : 0);
  const Vec2 facing = direction(player_.angle);
  const Vec2 left = {-facing.y, facing.x};
  player_.vel += facing * (forward * kThrustScale) + left * (side * kThrustScale);
  player_.vel.x = std::clamp(player_.vel.x, -kMaxMove, kMaxMove);
  player_.vel.y = std::clamp(player_.vel.y, -kMaxMove, kMaxMove);

  const Vec2 velocity = player_.vel;
  if (velocity.x != 0 || velocity.y != 0) {
    const Vec2 target = player_.pos + velocity;
    if (player_try_move(target)) {
      player_.pos = target;
    } else {
      // Slide along the wall in the way, else try each axis alone (Doom's stair-step fallback), else stop.
      const int wall = map().blocking_wall(target, player_.radius, &player_.pos);
      bool moved = false;
      if (wall >= 0) {
        const Wall& w = map().walls()[static_cast<std::size_t>(wall)];
        const Vec2 along = (w.b - w.a) * (1.0 / w.length);
        Vec2 slide = along * dot(velocity, along);
        // No longer per axis than a direct move (kMaxMove, below the player's width): only where the slide
        // lands is checked, and a longer one could pass a thin wall (a diagonal knockback along a 22.5° wall
        // made (36, 15)).
        const double longest = std::max(std::abs(slide.x), std::abs(slide.y));
        if (longest > kMaxMove) slide = slide * (kMaxMove / longest);
        if (player_try_move(player_.pos + slide)) {
          player_.pos += slide;
          player_.vel = slide;
          moved = true;
        }
      }
      if (!moved && player_try_move(player_.pos + Vec2{velocity.x, 0})) {
        player_.pos += Vec2{velocity.x, 0};
        player_.vel = {velocity.x, 0};
        moved = true;
      }
      if (!moved && player_try_move(player_.pos + Vec2{0, velocity.y})) {
        player_.pos += Vec2{0, velocity.y};
        player_.vel = {0, velocity.y};
        moved = true;
      }
      if (!moved) player_.vel = {0, 0};
    }
  }
  const bool pushing = forward != 0 || side != 0;
  if (!pushing && std::abs(player_.vel.x) < kStopSpeed && std::abs(player_.vel.y) < kStopSpeed) {
    player_.vel = {0, 0};
  } else {
    player_.vel = player_.vel * kFriction;
  }
}

void Game::player_weapon(const TicInput& input) {
  Player& p = player_;
  if (p.flash_tics > 0) --p.flash_tics;
  switch (p.phase) {
    case WeaponPhase::kReady:
      weapon_ready(input);
      return;
    case WeaponPhase::kLowering:
      if (--p.frame_tics > 0) return;
      p.weapon = p.ammo > 0 ? Weapon::kPistol : Weapon::kFist;
      p.phase = WeaponPhase::kRaising;
      p.frame_tics = kSwitchTics;
      return;
    case WeaponPhase::kRaising:
      if (--p.frame_tics > 0) return;
      p.refire = 0;
      weapon_ready(input);  // A_WeaponReady runs as the ready state is entered: a held trigger fires now
      return;
    case WeaponPhase::kFiring: {
      if (--p.frame_tics > 0) return;
      int count = 0;
      const WeaponFrame* frames = frames_of(p.weapon, &count);
      if (p.frame + 1 >= count) {  // the A_ReFire frame has played out with the trigger released
        weapon_ready(input);
        return;
      }
      ++p.frame;
      p.frame_tics = frames[p.frame].tics;
      if (frames[p.frame].shoots) weapon_fire_frame();
      if (frames[p.frame].refire) weapon_refire(input);
      return;
    }
  }
}

void Game::weapon_ready(const TicInput& input) {
  Player& p = player_;
  p.phase = WeaponPhase::kReady;
  if (p.weapon == Weapon::kFist && p.ammo > 0) {  // ammo arrived: back to the pistol
    p.phase = WeaponPhase::kLowering;
    p.frame_tics = kSwitchTics;
    return;
  }
  if (!input.attack) return;
  if (p.weapon == Weapon::kPistol && p.ammo <= 0) {
    p.phase = WeaponPhase::kLowering;
    p.frame_tics = kSwitchTics;
    return;
  }
  int count = 0;
  wake_all();  // P_FireWeapon's noise alert
  p.phase = WeaponPhase::kFiring;
  p.frame = 0;
  p.frame_tics = frames_of(p.weapon, &count)[0].tics;
}

void Game::weapon_refire(const TicInput& input) {
  Player& p = player_;
  const bool loaded = p.weapon == Weapon::kFist || p.ammo > 0;
  if (input.attack) {
    ++p.refire;
    if (loaded) {  // P_FireWeapon: straight back to the first frame, with the noise alert
      int count = 0;
      wake_all();
      p.frame = 0;
      p.frame_tics = frames_of(p.weapon, &count)[0].tics;
      return;
    }
  } else {
    p.refire = 0;
  }
  if (!loaded) {  // P_CheckAmmo: out of bullets, lower the pistol for the fist
    p.phase = WeaponPhase::kLowering;
    p.frame_tics = kSwitchTics;
  }
}

void Game::weapon_fire_frame() {
  Player& p = player_;
  double angle = p.angle;
  if (p.weapon == Weapon::kPistol) {
    if (p.ammo <= 0) return;
    --p.ammo;
    ++p.shots_fired;
    scenario_reward_ += scenario_->rewards.per_shot;
    p.flash_tics = 7;
    if (p.refire > 0) {
      const int r1 = static_cast<int>(rng_.below(256));
      const int r2 = static_cast<int>(rng_.below(256));
      angle += degrees_to_radians((r1 - r2) * (kRefireSpread / 255.0));
    }
    hitscan(p.pos, angle, kPlayerRange, roll(Damage{5, 3}), kTargetPlayer);
  } else {
    const int r1 = static_cast<int>(rng_.below(256));
    const int r2 = static_cast<int>(rng_.below(256));
    angle += degrees_to_radians((r1 - r2) * (kRefireSpread / 255.0));
    hitscan(p.pos, angle, kMeleeRange, roll(Damage{2, 10}), kTargetPlayer);
  }
}

}  // namespace ivrl::envs::game
