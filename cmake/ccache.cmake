# Use ccache when it is installed: rebuilds of unchanged sources become near-free.
find_program(IVRL_CCACHE ccache)
if(IVRL_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${IVRL_CCACHE})
  message(STATUS "ivrl: using ccache (${IVRL_CCACHE})")
endif()
