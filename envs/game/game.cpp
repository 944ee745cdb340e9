#include "envs/game/game.h"

#include <algorithm>
#include <cmath>

namespace ivrl::envs::game {

namespace {
// Projectile slots reserved at reset, so that a tic never allocates.
constexpr std::size_t kMaxProjectiles = 64;
}  // namespace

Vec2 move_direction(int movedir) {
  constexpr double kDiag = 0.70710678118654752440;
  static constexpr Vec2 kDirs[8] = {{1, 0},  {kDiag, kDiag},   {0, 1},  {-kDiag, kDiag},
                                    {-1, 0}, {-kDiag, -kDiag}, {0, -1}, {kDiag, -kDiag}};
  return movedir >= 0 && movedir < 8 ? kDirs[movedir] : Vec2{0, 0};
}

Game::Game(std::shared_ptr<const Scenario> scenario) : scenario_(std::move(scenario)) {
  monsters_.resize(scenario_->monsters.size());
  projectiles_.reserve(kMaxProjectiles);
}

void Game::reset(std::uint64_t seed) {
  rng_.reseed(seed);
  tic_ = 0;
  kills_ = 0;
  scenario_reward_ = 0;
  const PlayerStart& start = scenario_->player;
  player_ = Player{};
  player_.pos = start.position;
  player_.angle = start.angle;
  player_.health = start.health;
  player_.armor = start.armor;
  player_.ammo = start.ammo;
  player_.weapon = start.ammo > 0 ? Weapon::kPistol : Weapon::kFist;
  projectiles_.clear();
  effects_.fill(Effect{});
  for (std::size_t slot = 0; slot < monsters_.size(); ++slot) {
    monsters_[slot] = Monster{};
    spawn_monster(static_cast<int>(slot), false);
  }
  const TicInput idle;
  for (int t = 0; t < scenario_->episode_start_time && !episode_over(); ++t) tick(idle);
}

void Game::tick(const TicInput& input) {
  if (episode_over()) return;
  const Vec2 before = player_.pos;
  player_think(input);
  update_progress_reward(before);
  for (int i = 0; i < static_cast<int>(monsters_.size()); ++i) {
    if (monsters_[static_cast<std::size_t>(i)].present) monster_think(i);
  }
  move_projectiles();
  update_respawns();
  update_ammo_regen();
  update_visuals();
  ++tic_;
}

GameVariables Game::variables() const {
  GameVariables v;
  v.health = player_.health;
  v.ammo2 = player_.ammo;
  v.killcount = kills_;
  v.armor = player_.armor;
  v.position_x = player_.pos.x;
  v.position_y = player_.pos.y;
  double degrees = std::fmod(radians_to_degrees(player_.angle), 360.0);
  v.angle = degrees < 0 ? degrees + 360.0 : degrees;
  return v;
}

void Game::spawn_monster(int slot, bool respawn) {
  const MonsterSpawn& spawn = scenario_->monsters[static_cast<std::size_t>(slot)];
  Monster& m = monsters_[static_cast<std::size_t>(slot)];
  const int lives = m.lives;
  m = Monster{};
  m.kind = spawn.kind;
  m.lives = lives + 1;
  m.pos = spawn.position;
  m.angle = spawn.angle;
  if (respawn && spawn.respawn.place == RespawnPlace::kRing) {
    const double a = rng_.uniform(0.0, 2.0 * kPi);
    m.pos = spawn.respawn.ring_center + direction(a) * spawn.respawn.ring_radius;
    m.angle = wrap_angle(a + kPi);
  }
  m.health = spawn.health + (m.lives - 1) * spawn.respawn.health_growth;
  m.speed = spawn.speed;
  m.reaction_time = scenario_->skill >= 5 ? 0 : 8;
  m.present = true;
  m.state = MonsterState::kIdle;
  m.tics = 10;  // a spawned thing's first state runs no action: the first A_Look comes 10 tics later
}

void Game::kill_monster(int index, int /*source*/) {
  Monster& m = monsters_[static_cast<std::size_t>(index)];
  m.state = MonsterState::kDead;
  m.health = 0;
  m.death_tic = tic_;
  m.present = true;  // falls for kDeathTics, then vanishes or stays as a corpse (update_visuals)
  ++kills_;
  scenario_reward_ += scenario_->rewards.per_kill + scenario_->rewards.per_class[static_cast<std::size_t>(m.kind)];
}

void Game::update_respawns() {
  for (std::size_t slot = 0; slot < monsters_.size(); ++slot) {
    const Monster& m = monsters_[slot];
    const RespawnRule& rule = scenario_->monsters[slot].respawn;
    if (m.lives == 0 || m.state != MonsterState::kDead || !rule.enabled) continue;
    if (tic_ - m.death_tic >= rule.delay_tics) spawn_monster(static_cast<int>(slot), true);
  }
}

void Game::update_progress_reward(Vec2 before) {
  const RewardRules& rules = scenario_->rewards;
  double progress = 0;
  switch (rules.progress) {
    case ProgressKind::kNone:
      return;
    case ProgressKind::kAxisX:
      progress = player_.pos.x - before.x;
      break;
    case ProgressKind::kAxisY:
      progress = player_.pos.y - before.y;
      break;
    case ProgressKind::kTowardPoint:
      progress = distance(before, rules.progress_point) - distance(player_.pos, rules.progress_point);
      break;
  }
  scenario_reward_ += progress * rules.progress_per_unit;
}

void Game::update_visuals() {
  for (Effect& effect : effects_) {
    if (effect.tics_left > 0) --effect.tics_left;
  }
  if (!scenario_->corpses_vanish) return;
  for (Monster& m : monsters_) {
    if (m.present && m.state == MonsterState::kDead && tic_ - m.death_tic >= kDeathTics) m.present = false;
  }
}

void Game::add_effect(Vec2 pos, EffectKind kind) {
  Effect* oldest = &effects_[0];
  for (Effect& effect : effects_) {
    if (effect.tics_left == 0) {
      oldest = &effect;
      break;
    }
    if (effect.tics_left < oldest->tics_left) oldest = &effect;
  }
  *oldest = Effect{pos, kind, kEffectTics};
}

void Game::update_ammo_regen() {
  const AmmoRegen& regen = scenario_->ammo_regen;
  if (regen.amount <= 0 || (tic_ + 1) % regen.period_tics != 0) return;
  player_.ammo = std::min(regen.cap, player_.ammo + regen.amount);
}

void Game::damage_player(int amount, Vec2 inflictor) {
  if (player_.dead || amount <= 0) return;
  if (scenario_->skill == 1) amount /= 2;
  if (!(inflictor == player_.pos)) {
    const Vec2 away = player_.pos - inflictor;
    player_.vel += away * (amount * 12.5 / player_.mass / length(away));
  }
  player_.health -= amount;
  player_.damage_taken += amount;
  if (player_.health <= 0) {
    player_.damage_taken += player_.health;  // count only the health there was to lose
    player_.health = 0;
    player_.dead = true;
  }
}

void Game::damage_monster(int index, int amount, int source) {
  if (!alive(index) || amount <= 0) return;
  Monster& m = monsters_[static_cast<std::size_t>(index)];
  m.health -= amount;
  if (m.health <= 0) {
    kill_monster(index, source);
    return;
  }
  m.just_hit = true;
  m.reaction_time = 0;
  if (m.state == MonsterState::kIdle) enter_chase(index);
  if (static_cast<int>(rng_.below(256)) < monster_class(m.kind).pain_chance) {
    m.state = MonsterState::kPain;
    m.tics = monster_class(m.kind).pain_tics;
  }
}

Vec2 Game::target_pos(const Monster& m) const {
  return m.target == kTargetPlayer ? player_.pos : monsters_[static_cast<std::size_t>(m.target)].pos;
}

double Game::target_radius(const Monster& m) const {
  return m.target == kTargetPlayer ? player_.radius
                                   : monster_class(monsters_[static_cast<std::size_t>(m.target)].kind).radius;
}

bool Game::target_alive(const Monster& m) const {
  return m.target == kTargetPlayer ? !player_.dead : alive(m.target);
}

}  // namespace ivrl::envs::game
