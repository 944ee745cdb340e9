# ivrl_add_test(NAME [TORCH] SOURCES src... [LIBS lib...]): one GoogleTest executable registered with ctest.
# TORCH tests reuse the precompiled torch header and use tests/torch_test_main.cpp, which skips tests named
# *_CUDA when no CUDA device is usable.
include(GoogleTest)
function(ivrl_add_test name)
  cmake_parse_arguments(ARG "TORCH" "" "SOURCES;LIBS" ${ARGN})
  if(ARG_TORCH)
    add_executable(${name} ${ARG_SOURCES} ${PROJECT_SOURCE_DIR}/tests/torch_test_main.cpp)
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest Threads::Threads)
    ivrl_use_torch_pch(${name})
  else()
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main Threads::Threads)
  endif()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  ivrl_set_warnings(${name})
  # Sanitized code runs several times slower: its tests, and the tools they start, get three times as long.
  if(IVRL_SANITIZE)
    set(timeout 900)
  else()
    set(timeout 300)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${timeout})
endfunction()

# ivrl_add_learning_test(NAME ...): as ivrl_add_test, for a test that checks learning (a fixed seed reaching a
# stated return). Not built with the sanitizers: it checks learning, not memory, and its code paths are the
# unit tests' (scripts/test.sh runs it in the release pass).
function(ivrl_add_learning_test name)
  if(NOT IVRL_SANITIZE)
    ivrl_add_test(${name} ${ARGN})
  endif()
endfunction()
