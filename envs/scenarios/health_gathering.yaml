# Health Gathering, after ViZDoom's health_gathering.cfg/.wad: a square room whose acid floor (sector
# special 83) takes 8 health every 32 tics; medikits (+25, up to 100) lie at random spots, 16 at the start
# and one more every 30 tics. Turn and walk to them: +1 per tic alive, -100 on death, 2100-tic timeout.
# No weapon. The health need has something to do here.
name: health_gathering
doc: acid floor drains 8 HP every 32 tics; pick up medikits (16, then one every 30 tics); +1 per tic alive
skill: 3
episode_start_time: 0
episode_timeout: 2100
buttons: [TURN_LEFT, TURN_RIGHT, MOVE_FORWARD]
game_variables: [HEALTH]
map:
  floor_height: 0
  ceiling_height: 104
  light: 210
  floor: nukage
  ceiling: dark_ceiling
  walls:
    - loop: [[0, 1216], [1216, 1216], [1216, 0], [0, 0]]
      texture: stone
floor_damage: {amount: 8, period_tics: 32}
player:
  position: [608, 608]
  angle: 0
  ammo: 0
  unarmed: true  # ViZDoom clears the inventory: no weapon, not even the fist
rewards:
  living_reward: 1
  death_penalty: 100
item_spawners:
  - {class: Medikit, initial: 16, first_tic: 30, period_tics: 30, max_present: 128, area: [[1, 1], [1215, 1215]]}
utilities:
  - {name: env_reward, quantity: reward, scale: 400, doc: "scenario reward of the step / 400"}
  - {name: health, quantity: health, scale: 100, doc: "change in HEALTH / 100"}
  - {name: ammo, quantity: ammo, scale: 200, doc: "change in AMMO2 / 200"}
  - {name: kills, quantity: kills, scale: 1, doc: "change in KILLCOUNT"}
