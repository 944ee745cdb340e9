# ivrl_envs: EnvSpec, Env, VectorEnv, CartPole and the env registry. No torch.
add_library(ivrl_envs STATIC
  cartpole.cpp
  env_spec.cpp
  registry.cpp
  throughput.cpp
  vector_env.cpp
)
target_link_libraries(ivrl_envs PUBLIC ivrl_core)
ivrl_set_warnings(ivrl_envs)
