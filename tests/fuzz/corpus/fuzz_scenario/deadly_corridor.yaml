# Deadly Corridor, after ViZDoom's deadly_corridor.cfg/.wad with the paper's 6 buttons (64 actions).
# A corridor with three alcoves on each side; six stationary 1-HP hitscan monsters guard it from the
# alcoves, behind lines that stop movement but not sight or bullets. The reward is the player's progress
# along +x each tic; the green armor (the "vest") at the far end gives +1000 and ends the episode.
# Skill 5 (fast, no reaction time, 52 bullets from 26) and the player takes 2x damage.
name: deadly_corridor
doc: corridor with alcoves, six hitscan guards, reach the vest; reward = x progress + 1000 for the vest
skill: 5
episode_start_time: 1
episode_timeout: 2100
buttons: [MOVE_LEFT, MOVE_RIGHT, MOVE_FORWARD, TURN_LEFT, TURN_RIGHT, ATTACK]
game_variables: [HEALTH]
map:
  floor_height: 0
  ceiling_height: 128
  light: 192
  floor: green_floor
  ceiling: dark_ceiling
  walls:
    - loop: [[-32, -96], [352, -96], [352, -32], [448, -32], [448, -96], [768, -96], [768, -32], [864, -32],
             [864, -96], [1184, -96], [1184, -32], [1344, -32], [1344, 32], [1184, 32], [1184, 96], [864, 96],
             [864, 32], [768, 32], [768, 96], [448, 96], [448, 32], [352, 32], [352, 96], [-32, 96]]
      texture: tech
    # Alcove openings: block movement, not sight or bullets.
    - {line: [[-32, 32], [352, 32]], solid: false}
    - {line: [[-32, -32], [352, -32]], solid: false}
    - {line: [[448, 32], [768, 32]], solid: false}
    - {line: [[448, -32], [768, -32]], solid: false}
    - {line: [[864, 32], [1184, 32]], solid: false}
    - {line: [[864, -32], [1184, -32]], solid: false}
player:
  position: [0, 0]
  angle: 0
  ammo: 26
  damage_factor: 2
rewards:
  progress: {axis: x, per_unit: 1}
  death_penalty: 100
items:
  - {class: GreenArmor, position: [1312, 0], reward: 1000, ends_episode: true}
monsters:
  - {class: ShotgunGuy, position: [160, 64], face: [160, 0], health: 1, speed: 0}
  - {class: ShotgunGuy, position: [1024, -64], face: [1024, 0], health: 1, speed: 0}
  - {class: ZombieMan, position: [160, -64], face: [160, 0], health: 1, speed: 0}
  - {class: ZombieMan, position: [608, 64], face: [608, 0], health: 1, speed: 0}
  - {class: ChaingunGuy, position: [608, -64], face: [608, 0], health: 1, speed: 0}
  - {class: ChaingunGuy, position: [1024, 64], face: [1024, 0], health: 1, speed: 0}
utilities:
  - {name: env_reward, quantity: reward, scale: 400, doc: "scenario reward of the step / 400"}
  - {name: health, quantity: health, scale: 100, doc: "change in HEALTH / 100"}
  - {name: ammo, quantity: ammo, scale: 200, doc: "change in AMMO2 / 200"}
  - {name: kills, quantity: kills, scale: 1, doc: "change in KILLCOUNT"}
