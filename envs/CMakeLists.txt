# ivrl_envs: EnvSpec, Env, VectorEnv, CartPole, the first-person game (game/) with its built-in scenarios
# (scenarios/, compiled in), the env registry and throughput measurement. No torch.
include(embed_scenarios)
set(IVRL_SCENARIO_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/arena.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/basic.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/deadly_corridor.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/defend_the_center.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/defend_the_line.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/health_gathering.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/health_gathering_supreme.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/my_way_home.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/take_cover.yaml
)
ivrl_embed_texts(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios.cpp HEADER envs/game/builtin_scenarios.h
                 NAMESPACE ivrl::envs::game FUNCTION builtin_scenarios FILES ${IVRL_SCENARIO_FILES})

add_library(ivrl_envs STATIC
  cartpole.cpp
  lure.cpp
  recall.cpp
  env_spec.cpp
  episode_log.cpp
  area_resize.cpp
  frame_pipeline.cpp
  registry.cpp
  throughput.cpp
  vector_env.cpp
  video_writer.cpp
  agent_video.cpp
  mp4_file.cpp
  game/assets.cpp
  game/buttons.cpp
  game/combat.cpp
  game/game.cpp
  game/game_env.cpp
  game/item_class.cpp
  game/map.cpp
  game/monster_ai.cpp
  game/monster_class.cpp
  game/player.cpp
  game/renderer.cpp
  game/scenario.cpp
  game/turret_policy.cpp
  game/yaml_reader.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios.cpp
)
target_link_libraries(ivrl_envs PUBLIC ivrl_core PRIVATE ${IVRL_YAML_TARGET} opencv_core opencv_imgproc opencv_videoio)
ivrl_set_warnings(ivrl_envs)
