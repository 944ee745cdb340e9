// Hitscan bullets, projectiles and damage rolls.

#include <algorithm>
#include <cmath>
#include <limits>

#include "envs/game/game.h"

namespace ivrl::envs::game {
namespace {

// How far past the map and every thing in it a missile flies before the void takes it.
constexpr double kVoidMargin = kMapCellSize;

// The box holding the map's walls and every thing that a missile could still hit, grown by kVoidMargin.
struct WorldBox {
  Vec2 lo;
  Vec2 hi;

  void add(Vec2 p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  bool contains(Vec2 p) const {
    return p.x >= lo.x - kVoidMargin && p.x <= hi.x + kVoidMargin && p.y >= lo.y - kVoidMargin &&
           p.y <= hi.y + kVoidMargin;
  }
};

}  // namespace

int Game::roll(Damage damage) {
  if (damage.multiplier <= 0) return 0;
  return damage.multiplier * (1 + static_cast<int>(rng_.below(static_cast<std::uint32_t>(damage.dice))));
}

void Game::hitscan(Vec2 origin, double angle, double range, int damage, int shooter) {
  const Vec2 dir = direction(angle);
  double nearest = map().cast_ray(origin, dir, range, WallMask::kSolid).t;
  int victim = std::numeric_limits<int>::min();  // none
  if (shooter != kTargetPlayer && !player_.dead) {
    const double t = ray_box(origin, dir, player_.pos, player_.radius);
    if (t >= 0 && t < nearest) {
      nearest = t;
      victim = kTargetPlayer;
    }
  }
  for (int i = 0; i < static_cast<int>(monsters_.size()); ++i) {
    if (i == shooter || !alive(i)) continue;
    const Monster& m = monsters_[static_cast<std::size_t>(i)];
    const double t = ray_box(origin, dir, m.pos, monster_class(m.kind).radius);
    if (t >= 0 && t < nearest) {
      nearest = t;
      victim = i;
    }
  }
  if (victim == kTargetPlayer) {
    damage_player(damage, origin);
  } else if (victim >= 0) {
    add_effect(origin + dir * nearest, EffectKind::kBlood);
    damage_monster(victim, damage, shooter);
  } else if (nearest < range) {
    add_effect(origin + dir * (nearest - 2), EffectKind::kPuff);
  }
}

void Game::spawn_projectile(int owner) {
  const Monster& m = monsters_[static_cast<std::size_t>(owner)];
  const MonsterClass& cls = monster_class(m.kind);
  Projectile* slot = nullptr;
  for (Projectile& p : projectiles_) {
    if (!p.active) {
      slot = &p;
      break;
    }
  }
  if (slot == nullptr) {
    if (projectiles_.size() == projectiles_.capacity()) return;  // never reallocate mid-episode
    slot = &projectiles_.emplace_back();
  }
  const double speed = scenario_->skill >= 5 ? cls.fast_projectile_speed : cls.projectile_speed;
  const Vec2 dir = direction(angle_to(m.pos, target_pos(m)));
  slot->pos = m.pos + dir * (speed * 0.5);  // P_CheckMissileSpawn's half step
  slot->vel = dir * speed;
  slot->radius = cls.projectile_radius;
  slot->damage = cls.ranged_damage;
  slot->owner = owner;
  slot->kind = m.kind;
  slot->active = true;
}

void Game::move_projectiles() {
  // A closed map stops every missile at a wall; in an open one (a path or a line need not close) one that
  // misses would fly on for ever and hold a slot, and once all are held ranged monsters could not fire.
  WorldBox world{map().min_corner(), map().max_corner()};
  if (!player_.dead) world.add(player_.pos);
  for (int i = 0; i < static_cast<int>(monsters_.size()); ++i) {
    if (alive(i)) world.add(monsters_[static_cast<std::size_t>(i)].pos);
  }
  for (Projectile& p : projectiles_) {
    if (!p.active) continue;
    const double step = length(p.vel);
    const Vec2 dir = p.vel * (1.0 / step);
    const RayHit wall = map().cast_ray(p.pos, dir, step + p.radius, WallMask::kSolid);
    double nearest = wall.wall >= 0 ? wall.t : std::numeric_limits<double>::infinity();
    int victim = std::numeric_limits<int>::min();
    if (!player_.dead) {
      const double t = ray_box(p.pos, dir, player_.pos, player_.radius + p.radius);
      if (t >= 0 && t <= step && t < nearest) {
        nearest = t;
        victim = kTargetPlayer;
      }
    }
    for (int i = 0; i < static_cast<int>(monsters_.size()); ++i) {
      if (i == p.owner || !alive(i)) continue;  // a missile never hits its shooter
      const Monster& m = monsters_[static_cast<std::size_t>(i)];
      const double t = ray_box(p.pos, dir, m.pos, monster_class(m.kind).radius + p.radius);
      if (t >= 0 && t <= step && t < nearest) {
        nearest = t;
        victim = i;
      }
    }
    if (victim == kTargetPlayer) {
      p.active = false;
      damage_player(roll(p.damage), p.pos);
    } else if (victim >= 0) {
      p.active = false;
      // PIT_CheckThing: a monster of the shooter's own species stops the missile but takes no damage.
      if (monsters_[static_cast<std::size_t>(victim)].kind != p.kind) damage_monster(victim, roll(p.damage), p.owner);
    } else if (wall.wall >= 0) {
      p.active = false;
    } else {
      p.pos += p.vel;
      p.active = world.contains(p.pos);  // past everything it could hit: gone
    }
  }
}

}  // namespace ivrl::envs::game
