#include "envs/game/game.h"

#include <algorithm>
#include <cmath>

namespace ivrl::envs::game {

namespace {
// Projectile slots reserved at reset, so that a tic never allocates.
constexpr std::size_t kMaxProjectiles = 256;
}  // namespace

Vec2 move_direction(int movedir) {
  constexpr double kDiag = 0.70710678118654752440;
  static constexpr Vec2 kDirs[8] = {{1, 0},  {kDiag, kDiag},   {0, 1},  {-kDiag, kDiag},
                                    {-1, 0}, {-kDiag, -kDiag}, {0, -1}, {kDiag, -kDiag}};
  return movedir >= 0 && movedir < 8 ? kDirs[movedir] : Vec2{0, 0};
}

Game::Game(std::shared_ptr<const Scenario> scenario) : scenario_(std::move(scenario)) {
  std::size_t dynamic =
      scenario_->random_spawns.enabled ? static_cast<std::size_t>(scenario_->random_spawns.max_monsters) : 0;
  // A spawner's cap, plus the entries of those killed in the last kDeathTics (not yet reusable).
  for (const MonsterSpawner& spawner : scenario_->monster_spawners) {
    dynamic += static_cast<std::size_t>(spawner.max_alive + kDeathTics / spawner.period_tics + 1);
  }
  monsters_.reserve(scenario_->monsters.size() + dynamic);
  monsters_.resize(scenario_->monsters.size());
  projectiles_.reserve(kMaxProjectiles);
  std::size_t spawned_items = 0;
  for (const ItemSpawner& spawner : scenario_->item_spawners)
    spawned_items += static_cast<std::size_t>(spawner.max_present);
  items_.reserve(scenario_->items.size() + spawned_items);
  items_.resize(scenario_->items.size());
}

int Game::monsters_alive() const {
  int count = 0;
  for (int i = 0; i < static_cast<int>(monsters_.size()); ++i) count += alive(i) ? 1 : 0;
  return count;
}

int Game::frame_tics(const Monster& m, int tics) const {
  return scenario_->skill >= 5 && m.kind == MonsterKind::kDemon ? tics - (tics >> 1) : tics;  // ZDoom's GetTics
}

bool Game::find_free_spot(double radius, double min_player_distance, Vec2* out) {
  const Map& world = map();
  for (int attempt = 0; attempt < 32; ++attempt) {
    const Vec2 p = {rng_.uniform(world.min_corner().x, world.max_corner().x),
                    rng_.uniform(world.min_corner().y, world.max_corner().y)};
    if (world.blocking_wall(p, radius) >= 0 || !world.inside(p)) continue;
    if (distance(p, player_.pos) < min_player_distance) continue;
    bool overlaps = false;
    for (int i = 0; i < static_cast<int>(monsters_.size()) && !overlaps; ++i) {
      overlaps = alive(i) && boxes_overlap(p, radius, monsters_[static_cast<std::size_t>(i)].pos,
                                           monster_class(monsters_[static_cast<std::size_t>(i)].kind).radius);
    }
    if (overlaps) continue;
    *out = p;
    return true;
  }
  return false;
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
  player_.ammo = start.ammo * ammo_factor();
  player_.weapon = start.unarmed ? Weapon::kNone : start.ammo > 0 ? Weapon::kPistol : Weapon::kFist;
  goal_reached_ = false;
  projectiles_.clear();
  monsters_.resize(scenario_->monsters.size());  // drop random spawns (capacity stays reserved)
  items_.resize(scenario_->items.size());        // drop spawned items
  for (std::size_t i = 0; i < items_.size(); ++i) {
    const ItemSpawn& spawn = scenario_->items[i];
    items_[i] = Item{spawn.kind, spawn.position, true, 0, item_class(spawn.kind).health, -1};
  }
  // The scenario's monsters are cleared before the player's random start looks for a free spot (it used to
  // avoid where the previous episode left them: a seed did not fix the episode); placed after it.
  for (Monster& m : monsters_) m = Monster{};
  if (start.random_start) {
    Vec2 spot;
    if (find_free_spot(player_.radius, 0, &spot)) player_.pos = spot;
    player_.angle = rng_.uniform(-kPi, kPi);
  }
  if (!start.starts.empty()) {
    player_.pos = start.starts[rng_.below(static_cast<std::uint32_t>(start.starts.size()))];
  }
  if (start.random_angle) player_.angle = rng_.uniform(-kPi, kPi);
  effects_.fill(Effect{});
  for (std::size_t slot = 0; slot < monsters_.size(); ++slot) spawn_monster(static_cast<int>(slot), false);
  for (int s = 0; s < static_cast<int>(scenario_->item_spawners.size()); ++s) {
    for (int k = 0; k < scenario_->item_spawners[static_cast<std::size_t>(s)].initial; ++k) spawn_item(s);
  }
  const TicInput idle;
  for (int t = 0; t < scenario_->episode_start_time && !episode_over(); ++t) tick(idle);
}

void Game::tick(const TicInput& input) {
  if (episode_over()) return;
  const Vec2 before = player_.pos;
  player_think(input);
  update_floor_damage();
  update_progress_reward(before);
  for (int i = 0; i < static_cast<int>(monsters_.size()); ++i) {
    if (monsters_[static_cast<std::size_t>(i)].present) monster_think(i);
  }
  move_projectiles();
  update_respawns();
  update_random_spawns();
  update_monster_spawners();
  update_item_spawners();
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

void Game::place_monster(Monster& m, const MonsterSpawn& spawn) {
  m = Monster{};
  m.kind = spawn.kind;
  m.pos = spawn.position;
  if (spawn.in_box) {
    m.pos = {rng_.uniform(spawn.position.x, spawn.box_high.x), rng_.uniform(spawn.position.y, spawn.box_high.y)};
  }
  m.angle = spawn.angle;
  m.health = spawn.health;
  m.speed = spawn.speed;
  m.passive = spawn.passive;
  m.ends_episode = spawn.ends_episode;
  m.reaction_time = scenario_->skill >= 5 ? 0 : 8;
  m.present = true;
  m.lives = 1;
  m.state = MonsterState::kIdle;
  m.tics = 10;  // a spawned thing's first state runs no action: the first A_Look comes 10 tics later
}

void Game::spawn_monster(int slot, bool respawn) {
  const MonsterSpawn& spawn = scenario_->monsters[static_cast<std::size_t>(slot)];
  Monster& m = monsters_[static_cast<std::size_t>(slot)];
  const int lives = m.lives;
  place_monster(m, spawn);
  m.lives = lives + 1;
  if (respawn && spawn.respawn.place == RespawnPlace::kRing) {
    const double a = rng_.uniform(0.0, 2.0 * kPi);
    m.pos = spawn.respawn.ring_center + direction(a) * spawn.respawn.ring_radius;
    m.angle = wrap_angle(a + kPi);
  }
  m.health = spawn.health + (m.lives - 1) * spawn.respawn.health_growth;
}

int Game::dynamic_monster_entry() {
  for (std::size_t i = scenario_->monsters.size(); i < monsters_.size(); ++i) {
    if (monsters_[i].state == MonsterState::kDead && tic_ - monsters_[i].death_tic >= kDeathTics) {
      return static_cast<int>(i);
    }
  }
  if (monsters_.size() == monsters_.capacity()) return -1;
  monsters_.emplace_back();
  return static_cast<int>(monsters_.size()) - 1;
}

bool Game::spot_is_free(Vec2 p, double radius, int self) const {
  if (!map().contains(p) || map().blocking_wall(p, radius) >= 0 || !map().inside(p)) return false;
  if (!player_.dead && boxes_overlap(p, radius, player_.pos, player_.radius)) return false;
  for (int i = 0; i < static_cast<int>(monsters_.size()); ++i) {
    if (i == self || !alive(i)) continue;
    const Monster& other = monsters_[static_cast<std::size_t>(i)];
    if (boxes_overlap(p, radius, other.pos, monster_class(other.kind).radius)) return false;
  }
  return true;
}

void Game::update_monster_spawners() {
  for (int s = 0; s < static_cast<int>(scenario_->monster_spawners.size()); ++s) {
    const MonsterSpawner& spawner = scenario_->monster_spawners[static_cast<std::size_t>(s)];
    if (tic_ < spawner.first_tic || (tic_ - spawner.first_tic) % spawner.period_tics != 0) continue;
    int alive_now = 0;
    for (std::size_t i = scenario_->monsters.size(); i < monsters_.size(); ++i) {
      alive_now += monsters_[i].spawner == s && alive(static_cast<int>(i)) ? 1 : 0;
    }
    if (alive_now >= spawner.max_alive) continue;
    const int entry = dynamic_monster_entry();
    if (entry < 0) continue;
    Monster& m = monsters_[static_cast<std::size_t>(entry)];
    const Monster before = m;
    place_monster(m, spawner.monster);
    if (!spot_is_free(m.pos, monster_class(m.kind).radius, entry)) {
      // ZDoom's Spawn removes a thing that does not fit (a wall, another monster, the player): none this period.
      // The entry stays as it was: a new one is dropped, a reused one stays dead and reusable (made idle, it
      // was lost to the spawner for the rest of the episode).
      m = before;
      if (entry + 1 == static_cast<int>(monsters_.size()) && before.lives == 0) monsters_.pop_back();
      continue;
    }
    m.spawner = s;
  }
}

bool Game::spawn_item(int index) {
  const ItemSpawner& spawner = scenario_->item_spawners[static_cast<std::size_t>(index)];
  Item* entry = nullptr;
  int present = 0;
  for (std::size_t i = scenario_->items.size(); i < items_.size(); ++i) {
    if (items_[i].present) {
      present += items_[i].spawner == index ? 1 : 0;
    } else if (entry == nullptr) {
      entry = &items_[i];
    }
  }
  if (present >= spawner.max_present) return false;
  const double radius = item_class(spawner.kind).radius;
  for (int attempt = 0; attempt < 32; ++attempt) {
    const Vec2 p = {rng_.uniform(spawner.area_low.x, spawner.area_high.x),
                    rng_.uniform(spawner.area_low.y, spawner.area_high.y)};
    // ZDoom's Spawn fails on a spot inside a wall or against a solid thing (the player); items may overlap.
    if (map().blocking_wall(p, radius) >= 0 || !map().inside(p)) continue;  // the grid test first: cheap
    if (boxes_overlap(p, radius, player_.pos, player_.radius)) continue;
    if (entry == nullptr) {
      if (items_.size() == items_.capacity()) return false;
      entry = &items_.emplace_back();
    }
    *entry = Item{spawner.kind, p, true, 0, spawner.health, index};
    return true;
  }
  return false;
}

void Game::update_item_spawners() {
  for (int s = 0; s < static_cast<int>(scenario_->item_spawners.size()); ++s) {
    const ItemSpawner& spawner = scenario_->item_spawners[static_cast<std::size_t>(s)];
    if (spawner.period_tics <= 0 || tic_ < spawner.first_tic) continue;
    if ((tic_ - spawner.first_tic) % spawner.period_tics == 0) spawn_item(s);
  }
}

void Game::update_floor_damage() {
  const FloorDamage& floor = scenario_->floor_damage;
  if (floor.amount > 0 && tic_ % floor.period_tics == 0) damage_player(floor.amount, player_.pos);
}

void Game::kill_monster(int index, int /*source*/) {
  Monster& m = monsters_[static_cast<std::size_t>(index)];
  m.state = MonsterState::kDead;
  m.health = 0;
  m.death_tic = tic_;
  m.present = true;  // falls for kDeathTics, then vanishes or stays as a corpse (update_visuals)
  ++kills_;
  if (m.ends_episode) goal_reached_ = true;
  scenario_reward_ += scenario_->rewards.per_kill + scenario_->rewards.per_class[static_cast<std::size_t>(m.kind)];
}

void Game::update_respawns() {
  for (std::size_t slot = 0; slot < scenario_->monsters.size(); ++slot) {
    const Monster& m = monsters_[slot];
    const RespawnRule& rule = scenario_->monsters[slot].respawn;
    if (m.lives == 0 || m.state != MonsterState::kDead) continue;
    if (!rule.enabled) {
      nightmare_respawn(slot);
    } else if (tic_ - m.death_tic >= rule.delay_tics) {
      spawn_monster(static_cast<int>(slot), true);
    }
  }
  for (Item& item : items_) {
    if (!item.present && item.respawn_tic > 0 && tic_ >= item.respawn_tic) item.present = true;
  }
}

void Game::nightmare_respawn(std::size_t slot) {
  // Skill 5 (P_NightmareRespawn): from 12 s after death, every 32 tics a 5-in-256 chance to rise again.
  if (scenario_->skill < 5 || (tic_ & 31) != 0) return;
  if (tic_ - monsters_[slot].death_tic < 12 * kTicsPerSecond) return;
  if (rng_.below(256) > 4) return;
  const int lives = monsters_[slot].lives;
  spawn_monster(static_cast<int>(slot), false);
  monsters_[slot].lives = lives;  // same health as its first life
  monsters_[slot].health = scenario_->monsters[slot].health;
}

void Game::update_random_spawns() {
  const RandomSpawns& spawns = scenario_->random_spawns;
  if (!spawns.enabled || tic_ < spawns.start_tic || (tic_ - spawns.start_tic) % spawns.period_tics != 0) return;
  // max_monsters counts the random spawns alive (the entries' capacity also holds the spawners' shares, which
  // random spawns could otherwise take).
  int alive_now = 0;
  for (std::size_t i = scenario_->monsters.size(); i < monsters_.size(); ++i) {
    alive_now += monsters_[i].spawner < 0 && alive(static_cast<int>(i)) ? 1 : 0;
  }
  for (int k = 0; k < kNumMonsterKinds; ++k) {
    const double probability = spawns.probability[static_cast<std::size_t>(k)];
    if (probability <= 0 || rng_.uniform() >= probability) continue;  // classes not listed draw nothing
    if (alive_now >= spawns.max_monsters) continue;                   // after the draw: the RNG's sequence is as before
    const auto kind = static_cast<MonsterKind>(k);
    const int index = dynamic_monster_entry();
    if (index < 0) continue;
    Monster* entry = &monsters_[static_cast<std::size_t>(index)];
    Vec2 spot;
    if (!find_free_spot(monster_class(kind).radius, spawns.min_player_distance, &spot)) {
      if (entry == &monsters_.back() && entry->lives == 0) monsters_.pop_back();
      continue;
    }
    MonsterSpawn spawn;  // the class's own health and speed, facing the player
    spawn.kind = kind;
    spawn.position = spot;
    spawn.angle = angle_to(spot, player_.pos);
    spawn.health = monster_class(kind).health;
    spawn.speed = monster_class(kind).speed;
    place_monster(*entry, spawn);
    ++alive_now;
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
  amount = static_cast<int>(amount * scenario_->player.damage_factor);
  if (player_.armor > 0) {
    // Green armor absorbs a third of the damage while it lasts.
    const int saved = std::min(player_.armor, amount / 3);
    player_.armor -= saved;
    amount -= saved;
  }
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
  if (m.passive) return;
  m.reaction_time = 0;
  const bool pain = static_cast<int>(rng_.below(256)) < monster_class(m.kind).pain_chance;
  if (pain) m.just_hit = true;  // MF_JUSTHIT only with the pain state: it fires back at once
  // ZDoom's P_DamageMobj: a hit from its own target renews the grudge for BASETHRESHOLD chase steps; any
  // other attacker (the player included) is taken on only when it holds no grudge (infighting).
  const bool source_alive = source == kTargetPlayer ? !player_.dead : source >= 0 && source != index && alive(source);
  if (source_alive && source == m.target) {
    m.threshold = 100;
  } else if (source_alive && m.threshold == 0) {
    m.target = source;
    m.threshold = 100;
  }
  if (pain) {
    m.state = MonsterState::kPain;
    m.tics = monster_class(m.kind).pain_tics;
  } else if (m.state == MonsterState::kIdle) {
    enter_chase(index);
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
