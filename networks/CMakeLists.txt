# ivrl_networks: device selection, encoders (Nature CNN, MLP), heads (Q, dueling, needs, utility) and the
# DQN-family value networks and the actor-critic networks.
add_library(ivrl_networks STATIC
  device.cpp
  encoder.cpp
  heads.cpp
  layers.cpp
  q_network.cpp
  value_network.cpp
  actor_critic.cpp
)
target_link_libraries(ivrl_networks PUBLIC ivrl_envs)
ivrl_use_torch_pch(ivrl_networks)
ivrl_set_warnings(ivrl_networks)
