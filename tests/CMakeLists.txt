# One GoogleTest executable per source file under test; tests/X/Y_test.cpp tests X/Y.cpp.
ivrl_add_test(core_allocator_test SOURCES core/allocator_test.cpp LIBS ivrl_core)
ivrl_add_test(core_config_test SOURCES core/config_test.cpp LIBS ivrl_core)
ivrl_add_test(core_csv_writer_test SOURCES core/csv_writer_test.cpp LIBS ivrl_core)
ivrl_add_test(core_files_test SOURCES core/files_test.cpp LIBS ivrl_core)
ivrl_add_test(core_json_writer_test SOURCES core/json_writer_test.cpp LIBS ivrl_core)
ivrl_add_test(core_progress_test SOURCES core/progress_test.cpp LIBS ivrl_core)
ivrl_add_test(core_rng_test SOURCES core/rng_test.cpp LIBS ivrl_core)
ivrl_add_test(core_run_dir_test SOURCES core/run_dir_test.cpp LIBS ivrl_core)
ivrl_add_test(core_thread_pool_test SOURCES core/thread_pool_test.cpp LIBS ivrl_core)

ivrl_add_test(envs_cartpole_test SOURCES envs/cartpole_test.cpp LIBS ivrl_envs)
ivrl_add_test(envs_registry_test SOURCES envs/registry_test.cpp LIBS ivrl_envs)
ivrl_add_test(envs_throughput_test SOURCES envs/throughput_test.cpp LIBS ivrl_envs)
ivrl_add_test(envs_vector_env_test SOURCES envs/vector_env_test.cpp LIBS ivrl_envs)
ivrl_add_test(envs_vector_env_alloc_test SOURCES envs/vector_env_alloc_test.cpp LIBS ivrl_envs)

ivrl_add_test(networks_device_test TORCH SOURCES networks/device_test.cpp LIBS ivrl_networks)
ivrl_add_test(agents_innate_reward_test TORCH SOURCES agents/innate_reward_test.cpp
              LIBS ivrl_agents)

ivrl_add_test(tools_ivrl_bench_test SOURCES tools/ivrl_bench_test.cpp)
target_compile_definitions(tools_ivrl_bench_test PRIVATE IVRL_BENCH_PATH="$<TARGET_FILE:ivrl-bench>")
add_dependencies(tools_ivrl_bench_test ivrl-bench)

ivrl_add_test(envs_game_buttons_test SOURCES envs/game/buttons_test.cpp LIBS ivrl_envs)
ivrl_add_test(envs_game_combat_test SOURCES envs/game/combat_test.cpp LIBS ivrl_envs)
ivrl_add_test(envs_game_game_env_test SOURCES envs/game/game_env_test.cpp LIBS ivrl_envs)
ivrl_add_test(envs_game_map_test SOURCES envs/game/map_test.cpp LIBS ivrl_envs)
ivrl_add_test(envs_game_player_test SOURCES envs/game/player_test.cpp LIBS ivrl_envs)
ivrl_add_test(envs_game_renderer_test SOURCES envs/game/renderer_test.cpp LIBS ivrl_envs)
ivrl_add_test(envs_game_scenario_rules_test SOURCES envs/game/scenario_rules_test.cpp LIBS ivrl_envs)
ivrl_add_test(envs_game_scenario_test SOURCES envs/game/scenario_test.cpp LIBS ivrl_envs)
target_compile_definitions(envs_game_scenario_test PRIVATE IVRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

ivrl_add_test(tools_ivrl_rollout_test SOURCES tools/ivrl_rollout_test.cpp)
target_compile_definitions(tools_ivrl_rollout_test PRIVATE IVRL_ROLLOUT_PATH="$<TARGET_FILE:ivrl-rollout>")
add_dependencies(tools_ivrl_rollout_test ivrl-rollout)
ivrl_add_test(envs_game_items_skills_test SOURCES envs/game/items_skills_test.cpp LIBS ivrl_envs)
