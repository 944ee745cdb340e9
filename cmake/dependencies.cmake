# All dependencies come from Debian 12 packages (scripts/setup.sh installs them).
find_package(Threads REQUIRED)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc videoio)
find_package(Torch REQUIRED)
if(IVRL_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()

# Debian's yaml-cpp exports a plain `yaml-cpp` target; name it once here.
if(TARGET yaml-cpp::yaml-cpp)
  set(IVRL_YAML_TARGET yaml-cpp::yaml-cpp)
else()
  set(IVRL_YAML_TARGET yaml-cpp)
endif()
