# Defend the Line, after ViZDoom's defend_the_line.cfg/.wad with the paper's 5 buttons (32 actions).
# The player stands at the west end of a rectangular room; across it, three stationary imps throw
# fireballs and three demons charge. Every kill is worth +1 and the slot respawns 90 tics later with
# 4 more HP than its previous life (1, 5, 9, ...). Ammo is effectively unlimited.
name: defend_the_line
doc: rectangle, imps shoot from the far wall, demons charge; respawns grow 4 HP each life
skill: 3
episode_start_time: 10
episode_timeout: 0
buttons: [MOVE_LEFT, MOVE_RIGHT, TURN_LEFT, TURN_RIGHT, ATTACK]
game_variables: [AMMO2, HEALTH]
corpses_vanish: true
map:
  floor_height: 0
  ceiling_height: 104
  light: 210
  floor: brown_floor
  ceiling: dark_ceiling
  walls:
    - loop: [[-512, 64], [128, 64], [128, 512], [-512, 512]]
      texture: stone
player:
  position: [-480, 288]
  angle: 0
  ammo: 70
ammo_regen: {amount: 1, period_tics: 1, cap: 200}
rewards:
  per_kill: 1
  death_penalty: 1
monsters:
  - {class: DoomImp, position: [64, 90], angle: 180, health: 1, speed: 0, respawn: {delay: 90, place: same, health_growth: 4}}
  - {class: DoomImp, position: [64, 200], angle: 180, health: 1, speed: 0, respawn: {delay: 90, place: same, health_growth: 4}}
  - {class: DoomImp, position: [64, 400], angle: 180, health: 1, speed: 0, respawn: {delay: 90, place: same, health_growth: 4}}
  - {class: Demon, position: [64, 150], angle: 180, health: 1, respawn: {delay: 90, place: same, health_growth: 4}}
  - {class: Demon, position: [64, 300], angle: 180, health: 1, respawn: {delay: 90, place: same, health_growth: 4}}
  - {class: Demon, position: [64, 450], angle: 180, health: 1, respawn: {delay: 90, place: same, health_growth: 4}}
utilities:
  - {name: env_reward, quantity: reward, scale: 400, doc: "scenario reward of the step / 400"}
  - {name: health, quantity: health, scale: 100, doc: "change in HEALTH / 100"}
  - {name: ammo, quantity: ammo, scale: 200, doc: "change in AMMO2 / 200"}
  - {name: kills, quantity: kills, scale: 1, doc: "change in KILLCOUNT"}
