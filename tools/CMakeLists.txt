# Executables only. Each links the libraries it needs and nothing else.
add_executable(ivrl-bench ivrl_bench.cpp)
target_link_libraries(ivrl-bench PRIVATE ivrl_agents ivrl_presets CLI11::CLI11)
ivrl_use_torch_pch(ivrl-bench)
ivrl_set_warnings(ivrl-bench)

add_executable(ivrl-rollout ivrl_rollout.cpp)
target_link_libraries(ivrl-rollout PRIVATE ivrl_envs CLI11::CLI11)
ivrl_set_warnings(ivrl-rollout)

# The shipped presets, compiled in (tools/presets/*.yaml, layered as tools/presets.h says).
include(embed_scenarios)
file(GLOB IVRL_PRESET_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/presets/*.yaml)
list(SORT IVRL_PRESET_FILES)
ivrl_embed_texts(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/builtin_presets.cpp HEADER tools/presets.h
                 NAMESPACE ivrl::tools FUNCTION builtin_presets FILES ${IVRL_PRESET_FILES})
add_library(ivrl_presets STATIC ${CMAKE_CURRENT_BINARY_DIR}/builtin_presets.cpp presets.cpp)
target_include_directories(ivrl_presets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ivrl_presets PUBLIC ivrl_agents)
ivrl_set_warnings(ivrl_presets)

add_executable(ivrl-train ivrl_train.cpp)
target_link_libraries(ivrl-train PRIVATE ivrl_agents ivrl_presets CLI11::CLI11)
ivrl_use_torch_pch(ivrl-train)
ivrl_set_warnings(ivrl-train)

add_executable(ivrl-eval ivrl_eval.cpp)
target_link_libraries(ivrl-eval PRIVATE ivrl_agents CLI11::CLI11)
ivrl_use_torch_pch(ivrl-eval)
ivrl_set_warnings(ivrl-eval)

add_executable(ivrl-plot ivrl_plot.cpp)
target_link_libraries(ivrl-plot PRIVATE ivrl_agents CLI11::CLI11)
ivrl_set_warnings(ivrl-plot)

add_executable(ivrl-sweep ivrl_sweep.cpp)
target_link_libraries(ivrl-sweep PRIVATE ivrl_agents ivrl_presets CLI11::CLI11)
ivrl_set_warnings(ivrl-sweep)
add_dependencies(ivrl-sweep ivrl-train)

add_executable(ivrl-report ivrl_report.cpp)
target_link_libraries(ivrl-report PRIVATE ivrl_core CLI11::CLI11)
ivrl_set_warnings(ivrl-report)
