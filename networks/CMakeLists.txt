# ivrl_networks: device selection and (from the DQN issue on) encoders, heads and composite models.
add_library(ivrl_networks STATIC
  device.cpp
)
target_link_libraries(ivrl_networks PUBLIC ivrl_envs)
ivrl_use_torch_pch(ivrl_networks)
ivrl_set_warnings(ivrl_networks)
