# IVRL_FUZZ (the `fuzz` preset, clang only): libFuzzer harnesses in tests/fuzz/. Every target is built with
# coverage instrumentation plus AddressSanitizer and UBSan; each harness is a ctest test that fuzzes for a few
# seconds from its committed seed corpus (IVRL_FUZZ_SECONDS), so the test command runs them.
if(IVRL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "IVRL_FUZZ needs clang (libFuzzer): configure with the fuzz preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  set(IVRL_FUZZ_SECONDS 10 CACHE STRING "seconds each harness fuzzes when run by ctest")
  add_custom_target(fuzzers)
endif()

# ivrl_add_fuzzer(NAME SOURCES src... LIBS lib...): a libFuzzer harness and its ctest run over
# tests/fuzz/corpus/NAME (new inputs go to the build tree; the committed seeds are read only).
function(ivrl_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  ivrl_set_warnings(${name})
  add_dependencies(fuzzers ${name})
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  file(MAKE_DIRECTORY ${corpus})
  add_test(NAME fuzz.${name}
           COMMAND ${name} -seed=1 -max_total_time=${IVRL_FUZZ_SECONDS} -timeout=20 -rss_limit_mb=4096 -max_len=65536
                   -print_final_stats=1 ${corpus} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT 300
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1")
endfunction()
