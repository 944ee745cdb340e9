# Executables only. Each links the libraries it needs and nothing else.
add_executable(ivrl-bench ivrl_bench.cpp)
target_link_libraries(ivrl-bench PRIVATE ivrl_envs CLI11::CLI11)
ivrl_set_warnings(ivrl-bench)

add_executable(ivrl-rollout ivrl_rollout.cpp)
target_link_libraries(ivrl-rollout PRIVATE ivrl_envs CLI11::CLI11)
ivrl_set_warnings(ivrl-rollout)
