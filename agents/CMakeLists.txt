# ivrl_agents: the innate reward and (from the DQN issue on) buffers, algorithms, loops, checkpoints.
add_library(ivrl_agents STATIC
  innate_reward.cpp
  dqn.cpp
  dqn_algorithm.cpp
  replay_buffer.cpp
  run_memory.cpp
  rollout_buffer.cpp
  running_moments.cpp
  novelty_bonus.cpp
  train_config.cpp
  update_sizes.cpp
  training_log.cpp
  evaluation.cpp
  actor_critic.cpp
  actor_critic_algorithm.cpp
  algorithm.cpp
  gradient_reducer.cpp
  archive.cpp
  state_archive.cpp
  training_loop.cpp
  checkpoint.cpp
  policy.cpp
  progress_columns.cpp
  world_row.cpp
  trainer.cpp
  distributed.cpp
)
target_link_libraries(ivrl_agents PUBLIC ivrl_networks)
ivrl_use_torch_pch(ivrl_agents)
ivrl_set_warnings(ivrl_agents)
# c10d's Gloo process group is declared only with USE_C10D_GLOO and needs libgloo-dev's headers (Debian's
# LibTorch has the implementation); the define differs from the precompiled header's, so this file skips it.
set_source_files_properties(distributed.cpp PROPERTIES COMPILE_DEFINITIONS USE_C10D_GLOO SKIP_PRECOMPILE_HEADERS ON)
