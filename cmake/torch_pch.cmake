# One precompiled torch header, built once and reused by every torch target with matching flags.
# Torch's exported flags (-D_GLIBCXX_USE_CXX11_ABI, include dirs) travel with the `torch` target.
add_library(ivrl_torch_pch STATIC ${CMAKE_CURRENT_LIST_DIR}/torch_pch.cpp)
target_link_libraries(ivrl_torch_pch PUBLIC torch)
target_precompile_headers(ivrl_torch_pch PRIVATE <torch/torch.h>)
ivrl_set_warnings(ivrl_torch_pch)

# ivrl_use_torch_pch(target): link torch and reuse the shared precompiled header.
function(ivrl_use_torch_pch target)
  target_link_libraries(${target} PUBLIC torch)
  target_precompile_headers(${target} REUSE_FROM ivrl_torch_pch)
endfunction()
