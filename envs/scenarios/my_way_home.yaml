# My Way Home, after ViZDoom's my_way_home.cfg/.wad: 18 rooms and corridors (converted from the WAD's map in
# shared/reference/maps/my_way_home.json; each room's walls keep a texture of their own), the player at one of
# 17 spots facing a random way, and a green armor (the vest) in one room: reaching it is +1 and ends the
# episode; every tic costs 0.0001; 2100-tic timeout. Skill 5, no weapon, nothing hostile.
name: my_way_home
doc: a maze of rooms; find the vest (+1, ends it) from a random start; -0.0001 per tic
skill: 5
episode_start_time: 10
episode_timeout: 2100
buttons: [TURN_LEFT, TURN_RIGHT, MOVE_FORWARD, MOVE_LEFT, MOVE_RIGHT]
game_variables: [HEALTH]
map:
  floor_height: 0
  ceiling_height: 128
  light: 192
  floor: gray_floor
  ceiling: light_ceiling
  walls:
    - {path: [[160, -256], [160, -96], [320, -96], [320, -144]], texture: door}
    - {line: [[320, -256], [160, -256]], texture: door}
    - {line: [[320, -208], [320, -256]], texture: door}
    - {line: [[544, -256], [496, -256]], texture: panel}
    - {line: [[544, -96], [544, -144]], texture: panel}
    - {line: [[384, -96], [432, -96]], texture: panel}
    - {line: [[384, -256], [384, -208]], texture: panel}
    - {line: [[544, -32], [496, -32]], texture: crate}
    - {line: [[544, 128], [544, 80]], texture: crate}
    - {line: [[384, 128], [544, 128]], texture: crate}
    - {line: [[384, -32], [384, 128]], texture: crate}
    - {line: [[608, -256], [608, -208]], texture: metal}
    - {line: [[768, -256], [608, -256]], texture: metal}
    - {line: [[768, -96], [768, -256]], texture: metal}
    - {line: [[608, -96], [656, -96]], texture: metal}
    - {line: [[608, -32], [608, 16]], texture: tech}
    - {line: [[768, -32], [720, -32]], texture: tech}
    - {line: [[768, 128], [768, 80]], texture: tech}
    - {line: [[608, 128], [768, 128]], texture: tech}
    - {line: [[384, -384], [432, -384]], texture: wood}
    - {line: [[384, -544], [384, -384]], texture: wood}
    - {line: [[544, -544], [496, -544]], texture: wood}
    - {line: [[544, -384], [544, -544]], texture: wood}
    - {line: [[960, -32], [960, 16]], texture: silver}
    - {line: [[1120, -32], [1072, -32]], texture: silver}
    - {line: [[1120, 128], [1120, -32]], texture: silver}
    - {line: [[960, 128], [1120, 128]], texture: silver}
    - {path: [[960, -256], [960, -96], [1008, -96]], texture: slime}
    - {line: [[1120, -256], [1088, -256]], texture: slime}
    - {line: [[1120, -96], [1120, -256]], texture: slime}
    - {line: [[992, -416], [992, -256]], texture: brick}
    - {line: [[1088, -416], [992, -416]], texture: brick}
    - {line: [[1088, -256], [1088, -416]], texture: brick}
    - {line: [[384, -208], [320, -208]], texture: brick}
    - {line: [[992, -256], [960, -256]], texture: slime}
    - {line: [[1072, -96], [1120, -96]], texture: slime}
    - {line: [[1072, -32], [1072, -96]], texture: brick}
    - {line: [[1008, -96], [1008, -32]], texture: brick}
    - {line: [[1008, -32], [960, -32]], texture: silver}
    - {line: [[848, 16], [768, 16]], texture: brick}
    - {line: [[768, 80], [960, 80]], texture: brick}
    - {line: [[960, 16], [848, 16]], texture: brick}
    - {line: [[768, 16], [768, -32]], texture: tech}
    - {line: [[960, 80], [960, 128]], texture: silver}
    - {line: [[576, 16], [544, 16]], texture: brick}
    - {line: [[544, 80], [608, 80]], texture: brick}
    - {line: [[608, 16], [576, 16]], texture: brick}
    - {line: [[544, 16], [544, -32]], texture: crate}
    - {line: [[608, 80], [608, 128]], texture: tech}
    - {line: [[720, -32], [720, -96]], texture: brick}
    - {line: [[656, -96], [656, -32]], texture: brick}
    - {line: [[384, -144], [384, -96]], texture: panel}
    - {line: [[720, -96], [768, -96]], texture: metal}
    - {line: [[656, -32], [608, -32]], texture: tech}
    - {line: [[496, -32], [496, -96]], texture: brick}
    - {line: [[432, -96], [432, -32]], texture: brick}
    - {line: [[496, -96], [544, -96]], texture: panel}
    - {line: [[432, -32], [384, -32]], texture: crate}
    - {line: [[432, -256], [384, -256]], texture: panel}
    - {line: [[432, -384], [432, -256]], texture: brick}
    - {line: [[496, -256], [496, -384]], texture: brick}
    - {line: [[320, -144], [384, -144]], texture: brick}
    - {line: [[496, -384], [544, -384]], texture: wood}
    - {line: [[432, -704], [432, -544]], texture: brick}
    - {path: [[496, -544], [496, -640], [576, -640], [576, -704], [432, -704]], texture: brick}
    - {line: [[432, -544], [384, -544]], texture: wood}
    - {line: [[608, -208], [544, -208]], texture: brick}
    - {line: [[544, -144], [608, -144]], texture: brick}
    - {line: [[608, -144], [608, -96]], texture: metal}
    - {line: [[544, -208], [544, -256]], texture: panel}
player:
  starts: [[240, -176], [464, -176], [470.331, -321.672], [466.983, -466.749], [460.326, -596.12], [543.986, -672.089], [575.372, -171.77], [686.83, -173.247], [686.646, -62.382], [464.098, -60.496], [460.326, 56.436], [571.6, 54.55], [694.19, 58.322], [871.474, 54.55], [1043.1, 60.208], [1039.74, -61.676], [1039.33, -169.884]]
  random_angle: true
  ammo: 0
  unarmed: true  # ViZDoom clears the inventory: no weapon, not even the fist
rewards:
  living_reward: -0.0001
items:
  - {class: GreenArmor, position: [1040, -352], reward: 1, ends_episode: true}
utilities:
  # The scenario reward is ViZDoom's own, in [-0.21, 1] per episode: unscaled (the others' 1/400 made the vest
  # worth 0.0025, below the critic's noise: PPO at 1M steps fell to a vest in 8% of greedy episodes, random 21%).
  - {name: env_reward, quantity: reward, scale: 1, doc: "scenario reward of the step"}
  - {name: health, quantity: health, scale: 100, doc: "change in HEALTH / 100"}
  - {name: ammo, quantity: ammo, scale: 200, doc: "change in AMMO2 / 200"}
  - {name: kills, quantity: kills, scale: 1, doc: "change in KILLCOUNT"}
