# Basic, after ViZDoom's basic.cfg/.wad (shared/reference/scenarios-standard.md): one rectangular room; a
# Cacodemon appears on the far (east) wall at a random height of the room and never moves or attacks (the
# level script makes it hate a thing that does not exist). Strafe in front of it and shoot: the kill is +106
# and ends the episode; every tic costs 1 and every bullet 5. Skill 5, 300-tic timeout, the player never dies.
name: basic
doc: one room, a passive 1-HP Cacodemon on the far wall; kill +106 ends it, -1 per tic, -5 per shot
skill: 5
episode_start_time: 14
episode_timeout: 300
buttons: [MOVE_LEFT, MOVE_RIGHT, ATTACK]
game_variables: [AMMO2]
map:
  floor_height: 0
  ceiling_height: 104
  light: 210
  floor: gray_floor
  ceiling: light_ceiling
  walls:
    - loop: [[-448, 256], [64, 256], [64, -192], [-448, -192]]
      texture: brick
player:
  position: [-384, 32]
  angle: 0
  ammo: 25  # x2 at skill 5: the pistol's 50 bullets (the fist is taken away; 50 outlast 300 tics of firing)
rewards:
  per_kill: 106
  living_reward: -1
  per_shot: -5
monsters:
  - {class: Cacodemon, position_box: [[0, -161], [0, 224]], angle: 180, health: 1, speed: 0, passive: true,
     ends_episode: true}
utilities:
  - {name: env_reward, quantity: reward, scale: 400, doc: "scenario reward of the step / 400"}
  - {name: health, quantity: health, scale: 100, doc: "change in HEALTH / 100"}
  - {name: ammo, quantity: ammo, scale: 200, doc: "change in AMMO2 / 200"}
  - {name: kills, quantity: kills, scale: 1, doc: "change in KILLCOUNT"}
