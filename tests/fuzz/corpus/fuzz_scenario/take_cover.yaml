# Take Cover, after ViZDoom's take_cover.cfg/.wad: the player stands at the west end of a room with only
# MOVE_LEFT and MOVE_RIGHT; on the east wall imps that never move throw fireballs at it: three at the start
# and one more every 60 tics at a random point of the wall. The player takes 7x damage (a fireball does
# 3-24, so one or two kill); +1 per tic alive, no timeout: the episode ends at death. Skill 4. ViZDoom makes
# the imps immune to damage; here nothing can hurt them either (no weapon, and an imp's fireball explodes
# harmlessly on an imp). A new imp that would overlap another is not spawned (ZDoom's Spawn destroys it).
name: take_cover
doc: dodge fireballs from imps on the far wall (one more every 60 tics); +1 per tic alive, 7x damage
skill: 4
episode_start_time: 1
episode_timeout: 0
buttons: [MOVE_LEFT, MOVE_RIGHT]
game_variables: [HEALTH]
map:
  floor_height: 0
  ceiling_height: 104
  light: 210
  floor: brown_floor
  ceiling: brown_floor
  walls:
    - loop: [[0, 768], [128, 768], [128, 0], [0, 0], [-448, 0], [-448, 768]]
      texture: brick
player:
  position: [-416, 384]
  angle: 0
  ammo: 0
  unarmed: true  # ViZDoom clears the inventory: no weapon, not even the fist
  damage_factor: 7
rewards:
  living_reward: 1
monsters:
  - {class: DoomImp, position: [64, 20], angle: 180, speed: 0}
  - {class: DoomImp, position: [64, 278], angle: 180, speed: 0}
  - {class: DoomImp, position: [64, 652], angle: 180, speed: 0}
monster_spawners:
  - {class: DoomImp, position_box: [[64, 20], [64, 652]], angle: 180, speed: 0, first_tic: 60, period_tics: 60,
     max_alive: 200}
utilities:
  - {name: env_reward, quantity: reward, scale: 400, doc: "scenario reward of the step / 400"}
  - {name: health, quantity: health, scale: 100, doc: "change in HEALTH / 100"}
  - {name: ammo, quantity: ammo, scale: 200, doc: "change in AMMO2 / 200"}
  - {name: kills, quantity: kills, scale: 1, doc: "change in KILLCOUNT"}
