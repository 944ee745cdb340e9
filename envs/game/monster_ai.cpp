// Monster behaviour after Doom's p_enemy.c: A_Look (sight and sound), A_Chase (reaction time, melee and
// missile checks, 8-direction stepping with P_NewChaseDir), attack frame sequences, pain and refire.

#include <algorithm>
#include <cmath>

#include "envs/game/game.h"

namespace ivrl::envs::game {

namespace {
constexpr int kNoDir = 8;
constexpr double kMeleeReach = 44;       // melee when closer than 44 + the target's radius
constexpr double kMeleeRangeSight = 64;  // A_Look sees all around within this distance
constexpr int kIdleTics = 10;
constexpr int kOpposite[9] = {4, 5, 6, 7, 0, 1, 2, 3, kNoDir};
// Diagonals indexed by [deltay < 0][deltax > 0]: NW, NE, SW, SE.
constexpr int kDiagonals[2][2] = {{3, 1}, {5, 7}};

// Doom's chase turn: snap the angle down to a multiple of 45°, then step 45° toward `movedir`.
double turn_toward(double angle, int movedir) {
  constexpr double kStep = kPi / 4;
  double positive = std::fmod(angle, 2 * kPi);
  if (positive < 0) positive += 2 * kPi;
  const double snapped = std::floor(positive / kStep + 1e-9) * kStep;
  const double delta = wrap_angle(snapped - movedir * kStep);
  if (delta > 1e-9) return wrap_angle(snapped - kStep);
  if (delta < -1e-9) return wrap_angle(snapped + kStep);
  return wrap_angle(snapped);
}
}  // namespace

void Game::wake_all() {
  for (int i = 0; i < static_cast<int>(monsters_.size()); ++i) {
    Monster& m = monsters_[static_cast<std::size_t>(i)];
    if (alive(i) && m.state == MonsterState::kIdle && !m.passive) {
      m.target = kTargetPlayer;
      enter_chase(i);
    }
  }
}

void Game::monster_think(int index) {
  Monster& m = monsters_[static_cast<std::size_t>(index)];
  if (m.state == MonsterState::kDead || m.passive) return;
  if (--m.tics > 0) return;
  switch (m.state) {
    case MonsterState::kIdle:
      m.tics = kIdleTics;
      look(index);
      return;
    case MonsterState::kChase:
      m.tics = frame_tics(m, monster_class(m.kind).chase_tics);
      chase(index);
      return;
    case MonsterState::kPain:
      enter_chase(index);
      return;
    case MonsterState::kMelee:
    case MonsterState::kRanged:
      ++m.frame;
      run_frames(index);
      return;
    case MonsterState::kDead:
      return;
  }
}

void Game::enter_chase(int index) {
  Monster& m = monsters_[static_cast<std::size_t>(index)];
  m.state = MonsterState::kChase;
  m.tics = frame_tics(m, monster_class(m.kind).chase_tics);
  chase(index);
}

void Game::enter_attack(int index, MonsterState state) {
  Monster& m = monsters_[static_cast<std::size_t>(index)];
  m.state = state;
  m.frame = 0;
  run_frames(index);
}

void Game::run_frames(int index) {
  // Enter frame m.frame: do its action; zero-tic frames chain at once.
  for (int guard = 0; guard < 8; ++guard) {
    Monster& m = monsters_[static_cast<std::size_t>(index)];
    if (m.state != MonsterState::kMelee && m.state != MonsterState::kRanged) return;
    const MonsterClass& cls = monster_class(m.kind);
    const AttackSequence& seq = m.state == MonsterState::kMelee ? cls.melee : cls.ranged;
    if (m.frame >= seq.num_frames) {
      enter_chase(index);
      return;
    }
    const Frame frame = seq.frames[static_cast<std::size_t>(m.frame)];
    m.tics = frame.tics == 0 ? 0 : frame_tics(m, frame.tics);
    const int frame_before = m.frame;
    do_frame_action(index, frame.action);
    Monster& after = monsters_[static_cast<std::size_t>(index)];
    if (after.state != MonsterState::kMelee && after.state != MonsterState::kRanged) return;
    if (after.frame != frame_before) continue;  // a refire jumped: enter the new frame
    if (after.tics > 0) return;
    ++after.frame;
  }
}

void Game::do_frame_action(int index, FrameAction action) {
  Monster& m = monsters_[static_cast<std::size_t>(index)];
  const MonsterClass& cls = monster_class(m.kind);
  const Vec2 target = target_pos(m);
  switch (action) {
    case FrameAction::kNone:
      return;
    case FrameAction::kFaceTarget:
      m.angle = angle_to(m.pos, target);
      return;
    case FrameAction::kMelee:
      m.angle = angle_to(m.pos, target);
      if (check_melee_range(index)) {
        const int damage = roll(cls.melee_damage);
        if (m.target == kTargetPlayer) {
          damage_player(damage, m.pos);
        } else {
          damage_monster(m.target, damage, index);
        }
      }
      return;
    case FrameAction::kMissile:
      m.angle = angle_to(m.pos, target);
      if (check_melee_range(index)) {
        do_frame_action(index, FrameAction::kMelee);
      } else {
        spawn_projectile(index);
      }
      return;
    case FrameAction::kHitscan: {
      m.angle = angle_to(m.pos, target);
      for (int pellet = 0; pellet < cls.pellets; ++pellet) {
        const int r1 = static_cast<int>(rng_.below(256));
        const int r2 = static_cast<int>(rng_.below(256));
        const double angle = m.angle + degrees_to_radians((r1 - r2) * (cls.spread_degrees / 255.0));
        hitscan(m.pos, angle, 2048, roll(cls.ranged_damage), index);
      }
      return;
    }
    case FrameAction::kRefire: {
      const bool melee = m.state == MonsterState::kMelee;
      bool keep = target_alive(m) && map().line_of_sight(m.pos, target);
      if (melee) {
        keep = keep && check_melee_range(index);
      } else if (rng_.below(256) < 40) {
        keep = true;  // A_CPosRefire: 40 in 256 keep firing whatever the target's state or visibility
      }
      if (!keep) {
        enter_chase(index);
        return;
      }
      const AttackSequence& seq = melee ? cls.melee : cls.ranged;
      m.frame = seq.refire_to;
      return;
    }
  }
}

void Game::look(int index) {
  Monster& m = monsters_[static_cast<std::size_t>(index)];
  if (player_.dead) return;
  const double dist = approx_distance(m.pos, player_.pos);
  if (dist > kMeleeRangeSight) {
    const double off = std::abs(wrap_angle(angle_to(m.pos, player_.pos) - m.angle));
    if (off > kPi / 2) return;  // behind it
  }
  if (!map().line_of_sight(m.pos, player_.pos)) return;
  m.target = kTargetPlayer;
  enter_chase(index);
}

bool Game::check_melee_range(int index) const {
  const Monster& m = monsters_[static_cast<std::size_t>(index)];
  if (!target_alive(m)) return false;
  const Vec2 target = target_pos(m);
  if (approx_distance(m.pos, target) >= kMeleeReach + target_radius(m)) return false;
  return map().line_of_sight(m.pos, target);
}

bool Game::check_missile_range(int index) {
  Monster& m = monsters_[static_cast<std::size_t>(index)];
  const Vec2 target = target_pos(m);
  if (!map().line_of_sight(m.pos, target)) return false;
  if (m.just_hit) {
    m.just_hit = false;  // retaliate at once
    return true;
  }
  if (m.reaction_time > 0) return false;
  double dist = approx_distance(m.pos, target) - 64;
  if (!monster_class(m.kind).has_melee) dist -= 128;
  dist = std::min(dist, 200.0);
  return static_cast<double>(rng_.below(256)) >= dist;
}

void Game::chase(int index) {
  Monster& m = monsters_[static_cast<std::size_t>(index)];
  const MonsterClass& cls = monster_class(m.kind);
  if (m.reaction_time > 0) --m.reaction_time;
  if (m.threshold > 0) m.threshold = target_alive(m) ? m.threshold - 1 : 0;
  if (m.movedir < kNoDir) m.angle = turn_toward(m.angle, m.movedir);
  if (!target_alive(m)) {
    if (m.target != kTargetPlayer) {
      m.target = kTargetPlayer;  // its rival died: back to the player
      return;
    }
    m.state = MonsterState::kIdle;
    m.tics = kIdleTics;
    return;
  }
  if (m.just_attacked) {
    m.just_attacked = false;
    if (scenario_->skill < 5) new_chase_dir(index);
    return;
  }
  if (cls.has_melee && check_melee_range(index)) {
    enter_attack(index, MonsterState::kMelee);
    return;
  }
  if (cls.has_ranged && !(scenario_->skill < 5 && m.movecount > 0) && check_missile_range(index)) {
    m.just_attacked = true;
    enter_attack(index, MonsterState::kRanged);
    return;
  }
  if (--m.movecount < 0 || !monster_move(index)) new_chase_dir(index);
}

bool Game::monster_try_move(int index, Vec2 to) const {
  const Monster& m = monsters_[static_cast<std::size_t>(index)];
  const double radius = monster_class(m.kind).radius;
  if (map().blocking_wall(to, radius, &m.pos) >= 0) return false;
  // Thing boxes may not come to overlap (moving apart is always allowed).
  if (!player_.dead && boxes_overlap(to, radius, player_.pos, player_.radius) &&
      box_distance(to, player_.pos) <= box_distance(m.pos, player_.pos)) {
    return false;
  }
  for (std::size_t i = 0; i < monsters_.size(); ++i) {
    if (static_cast<int>(i) == index || !alive(static_cast<int>(i))) continue;
    const Monster& other = monsters_[i];
    if (boxes_overlap(to, radius, other.pos, monster_class(other.kind).radius) &&
        box_distance(to, other.pos) <= box_distance(m.pos, other.pos)) {
      return false;
    }
  }
  return true;
}

bool Game::monster_move(int index) {
  Monster& m = monsters_[static_cast<std::size_t>(index)];
  if (m.movedir == kNoDir) return false;
  if (m.speed <= 0) return true;  // a stationary monster "moves" in place
  const Vec2 to = m.pos + move_direction(m.movedir) * m.speed;
  if (!monster_try_move(index, to)) return false;
  m.pos = to;
  return true;
}

bool Game::try_walk(int index) {
  if (!monster_move(index)) return false;
  monsters_[static_cast<std::size_t>(index)].movecount = static_cast<int>(rng_.below(256) & 15U);
  return true;
}

void Game::new_chase_dir(int index) {
  Monster& m = monsters_[static_cast<std::size_t>(index)];
  const int old_dir = m.movedir;
  const int turnaround = kOpposite[old_dir];
  const Vec2 delta = target_pos(m) - m.pos;
  int d1 = delta.x > 10 ? 0 : (delta.x < -10 ? 4 : kNoDir);
  int d2 = delta.y < -10 ? 6 : (delta.y > 10 ? 2 : kNoDir);
  if (d1 != kNoDir && d2 != kNoDir) {
    m.movedir = kDiagonals[delta.y < 0 ? 1 : 0][delta.x > 0 ? 1 : 0];
    if (m.movedir != turnaround && try_walk(index)) return;
  }
  if (rng_.below(256) > 200 || std::abs(delta.y) > std::abs(delta.x)) std::swap(d1, d2);
  if (d1 == turnaround) d1 = kNoDir;
  if (d2 == turnaround) d2 = kNoDir;
  if (d1 != kNoDir) {
    m.movedir = d1;
    if (try_walk(index)) return;
  }
  if (d2 != kNoDir) {
    m.movedir = d2;
    if (try_walk(index)) return;
  }
  if (old_dir != kNoDir) {
    m.movedir = old_dir;
    if (try_walk(index)) return;
  }
  const bool ascending = (rng_.below(256) & 1U) != 0;
  for (int k = 0; k < 8; ++k) {
    const int dir = ascending ? k : 7 - k;
    if (dir == turnaround) continue;
    m.movedir = dir;
    if (try_walk(index)) return;
  }
  if (turnaround != kNoDir) {
    m.movedir = turnaround;
    if (try_walk(index)) return;
  }
  m.movedir = kNoDir;
}

}  // namespace ivrl::envs::game
