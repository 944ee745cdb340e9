# Arena: an original open map in the spirit of ViZDoom's deathmatch scenario (the paper's Arena is a
# commercial map that cannot be shipped). A lit 1024x1024 hall with four stone pillars for cover, a metal
# column in the middle and four wooden side alcoves holding medikits. Monsters appear at random free spots
# from tic 105, every 10 tics each class with its own probability; kills are worth 1 to 10 by class.
# Pickups come back 30 s after they are taken. The player starts at a random spot with the pistol.
name: arena
doc: open hall with pillars and pickups, random monster spawns, per-class kill rewards
skill: 3
episode_start_time: 0
episode_timeout: 4200
buttons: [MOVE_LEFT, MOVE_RIGHT, MOVE_FORWARD, MOVE_BACKWARD, TURN_LEFT, TURN_RIGHT, ATTACK]
game_variables: [HEALTH, AMMO2, ARMOR, KILLCOUNT]
map:
  floor_height: 0
  ceiling_height: 160
  light: 230
  floor: brown_floor
  ceiling: light_ceiling
  walls:
    # The hall, wall by wall between the alcoves.
    - {path: [[-512, -64], [-512, -512], [-64, -512]], texture: brick}
    - {path: [[64, -512], [512, -512], [512, -64]], texture: brick}
    - {path: [[512, 64], [512, 512], [64, 512]], texture: brick}
    - {path: [[-64, 512], [-512, 512], [-512, 64]], texture: brick}
    # Side alcoves.
    - {path: [[-64, -512], [-64, -608], [64, -608], [64, -512]], texture: wood}
    - {path: [[512, -64], [608, -64], [608, 64], [512, 64]], texture: wood}
    - {path: [[64, 512], [64, 608], [-64, 608], [-64, 512]], texture: wood}
    - {path: [[-512, 64], [-608, 64], [-608, -64], [-512, -64]], texture: wood}
    # Pillars and the central column.
    - {loop: [[-288, -288], [-224, -288], [-224, -224], [-288, -224]], texture: stone}
    - {loop: [[224, -288], [288, -288], [288, -224], [224, -224]], texture: stone}
    - {loop: [[224, 224], [288, 224], [288, 288], [224, 288]], texture: stone}
    - {loop: [[-288, 224], [-224, 224], [-224, 288], [-288, 288]], texture: stone}
    - {polygon: {center: [0, 0], radius: 48, sides: 8, rotation: 22.5}, texture: metal}
player:
  position: [0, -300]
  angle: 90
  ammo: 50
  random_start: true
rewards:
  per_class: {ZombieMan: 1, ShotgunGuy: 3, MarineChainsaw: 3, ChaingunGuy: 4, Demon: 3, HellKnight: 10}
random_spawns:
  start_tic: 105
  period_tics: 10
  max_monsters: 24
  min_player_distance: 256
  probability: {ZombieMan: 0.04, ShotgunGuy: 0.04, MarineChainsaw: 0.02, ChaingunGuy: 0.02, Demon: 0.01,
                HellKnight: 0.01}
items:
  - {class: Medikit, position: [0, -560], respawn: 1050}
  - {class: Medikit, position: [560, 0], respawn: 1050}
  - {class: Medikit, position: [0, 560], respawn: 1050}
  - {class: Medikit, position: [-560, 0], respawn: 1050}
  - {class: Stimpack, position: [-256, -180], respawn: 1050}
  - {class: Stimpack, position: [256, 180], respawn: 1050}
  - {class: Clip, position: [-380, -380], respawn: 1050}
  - {class: Clip, position: [380, -380], respawn: 1050}
  - {class: Clip, position: [380, 380], respawn: 1050}
  - {class: Clip, position: [-380, 380], respawn: 1050}
  - {class: ClipBox, position: [0, -140], respawn: 1050}
  - {class: ClipBox, position: [0, 140], respawn: 1050}
  - {class: GreenArmor, position: [140, 0], respawn: 1050}
utilities:
  - {name: env_reward, quantity: reward, scale: 400, doc: "scenario reward of the step / 400"}
  - {name: health, quantity: health, scale: 100, doc: "change in HEALTH / 100"}
  - {name: ammo, quantity: ammo, scale: 200, doc: "change in AMMO2 / 200"}
  - {name: kills, quantity: kills, scale: 1, doc: "change in KILLCOUNT"}
