# Health Gathering Supreme, after ViZDoom's health_gathering_supreme.cfg/.wad: the acid floor of
# health_gathering in a larger square split by walls into a maze-like layout (117 wall segments, converted
# from the WAD's map in shared/reference/maps/health_gathering_supreme.json). Medikits give +20 here, and
# poison vials do 30 damage: 30 medikits and 2 vials at the start, then a medikit and a vial, 25 tics, a
# medikit, 25 tics, and so on. The player starts at one of 12 spots facing a random way.
name: health_gathering_supreme
doc: health_gathering in a maze; medikits +20, poison vials -30; random start among 12 spots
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
    - {loop: [[0, 1856], [544, 1856], [544, 1504], [576, 1504], [576, 1856], [1248, 1856], [1248, 1600], [1472, 1600], [1472, 1856], [1856, 1856], [1856, 1024], [1600, 1024], [1600, 1312], [1568, 1312], [1568, 992], [1856, 992], [1856, 0], [992, 0], [992, 128], [1088, 128], [1088, 160], [960, 160], [960, 0], [800, 0], [800, 192], [768, 192], [768, 0], [0, 0], [0, 352], [128, 352], [128, 384], [0, 384]], texture: stone}
    - {loop: [[448, 928], [448, 992], [416, 992], [416, 960], [160, 960], [160, 736], [576, 736], [576, 768], [192, 768], [192, 928]], texture: stone}
    - {loop: [[832, 960], [736, 960], [736, 1344], [704, 1344], [704, 960], [704, 928], [800, 928], [800, 768], [832, 768], [1120, 768], [1120, 1376], [1344, 1376], [1344, 1440], [1088, 1440], [1088, 1056], [1088, 800], [832, 800]], texture: stone}
    - {loop: [[416, 1280], [256, 1280], [256, 1408], [224, 1408], [224, 1248], [416, 1248]], texture: stone}
    - {loop: [[160, 576], [160, 544], [288, 544], [288, 384], [320, 384], [320, 544], [416, 544], [544, 544], [544, 576], [384, 576], [256, 576]], texture: stone}
    - {loop: [[1024, 480], [1024, 352], [1056, 352], [1056, 448], [1216, 448], [1216, 640], [1184, 640], [1184, 480]], texture: stone}
    - {loop: [[1344, 960], [1344, 896], [1344, 832], [1408, 832], [1408, 960]], texture: stone}
    - {loop: [[192, 192], [192, 160], [512, 160], [512, 352], [768, 352], [768, 512], [896, 512], [896, 544], [736, 544], [736, 384], [480, 384], [480, 192]], texture: stone}
    - {loop: [[1472, 640], [1376, 640], [1376, 608], [1440, 608], [1440, 256], [1216, 256], [1216, 224], [1472, 224], [1472, 288], [1568, 288], [1568, 320], [1472, 320], [1472, 576], [1568, 576], [1568, 608], [1472, 608]], texture: stone}
floor_damage: {amount: 8, period_tics: 32}
player:
  starts: [[96, 1120], [256, 1600], [928, 1664], [960, 1152], [1696, 1504], [1344, 1184], [1664, 832], [864, 288],
           [1760, 448], [1472, 96], [128, 96], [512, 480]]
  random_angle: true
  ammo: 0
  unarmed: true  # ViZDoom clears the inventory: no weapon, not even the fist
rewards:
  living_reward: 1
  death_penalty: 100
item_spawners:
  - {class: Medikit, health: 20, initial: 30, first_tic: 0, period_tics: 25, max_present: 192}
  - {class: Poison, initial: 2, first_tic: 0, period_tics: 50, max_present: 64}
utilities:
  - {name: env_reward, quantity: reward, scale: 400, doc: "scenario reward of the step / 400"}
  - {name: health, quantity: health, scale: 100, doc: "change in HEALTH / 100"}
  - {name: ammo, quantity: ammo, scale: 200, doc: "change in AMMO2 / 200"}
  - {name: kills, quantity: kills, scale: 1, doc: "change in KILLCOUNT"}
