# Defend the Center, after ViZDoom's defend_the_center.cfg/.wad (numbers: shared/reference/scenarios.md).
# The player stands in the middle of a circular room and can only turn and shoot. Five 1-HP melee monsters
# walk in from the wall; each kill is worth +1 and the same class comes back 90 tics later somewhere on the
# ring. With 26 bullets death is inevitable: the score is kills − 1.
name: defend_the_center
doc: circular room, turn and shoot, melee monsters respawn on the ring; score = kills - 1
skill: 3
episode_start_time: 10
episode_timeout: 2100
buttons: [TURN_LEFT, TURN_RIGHT, ATTACK]
game_variables: [AMMO2, HEALTH]
corpses_vanish: true
map:
  floor_height: 0
  ceiling_height: 300
  light: 210
  floor: gray_floor
  ceiling: dark_ceiling
  walls:
    - polygon: {center: [0, 0], radius: 800, sides: 16}
      texture: brick
player:
  position: [0, 0]
  angle: 0
  ammo: 26
rewards:
  per_kill: 1
  death_penalty: 1
monsters:
  - {class: MarineChainsaw, polar: {radius: 735, angle: 0}, face: [0, 0], health: 1,
     respawn: {delay: 90, place: ring, center: [0, 0], radius: 735}}
  - {class: Demon, polar: {radius: 735, angle: 72}, face: [0, 0], health: 1,
     respawn: {delay: 90, place: ring, center: [0, 0], radius: 735}}
  - {class: Marine, polar: {radius: 735, angle: 144}, face: [0, 0], health: 1,
     respawn: {delay: 90, place: ring, center: [0, 0], radius: 735}}
  - {class: Demon, polar: {radius: 735, angle: 216}, face: [0, 0], health: 1,
     respawn: {delay: 90, place: ring, center: [0, 0], radius: 735}}
  - {class: Marine, polar: {radius: 735, angle: 288}, face: [0, 0], health: 1,
     respawn: {delay: 90, place: ring, center: [0, 0], radius: 735}}
utilities:
  - {name: env_reward, quantity: reward, scale: 400, doc: "scenario reward of the step / 400"}
  - {name: health, quantity: health, scale: 100, doc: "change in HEALTH / 100"}
  - {name: ammo, quantity: ammo, scale: 200, doc: "change in AMMO2 / 200"}
  - {name: kills, quantity: kills, scale: 1, doc: "change in KILLCOUNT"}
