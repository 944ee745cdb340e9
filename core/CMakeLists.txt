# ivrl_core: errors, config, RNG, progress, CSV, files, run directories, thread pool. No torch.
add_library(ivrl_core STATIC
  allocator.cpp
  config.cpp
  crc32c.cpp
  csv_reader.cpp
  csv_writer.cpp
  error.cpp
  exit_status.cpp
  files.cpp
  json_reader.cpp
  json_writer.cpp
  memory.cpp
  progress.cpp
  rng.cpp
  run_claim.cpp
  run_dir.cpp
  signals.cpp
  subprocess.cpp
  text.cpp
  tfevents.cpp
  thread_pool.cpp
  fan_out_choice.cpp
  cpu_load.cpp
  yaml_document.cpp
  lock_file.cpp
  child_process.cpp
  rank_launcher.cpp
  job_pool.cpp
  sweep_grid.cpp
  score_statistics.cpp
  host_name.cpp
  staged_output.cpp
  sweep_runs.cpp
  mp4_layout.cpp
  open_directory.cpp
  usable_cores.cpp
)
target_include_directories(ivrl_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(ivrl_core PUBLIC IVRL_VERSION="${PROJECT_VERSION}")
target_link_libraries(ivrl_core PUBLIC fmt::fmt Threads::Threads ${IVRL_YAML_TARGET})
ivrl_set_warnings(ivrl_core)
