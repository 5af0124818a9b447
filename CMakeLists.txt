# rotorlab: open research framework for rotorcraft interactional aerodynamics.
# Kernel (shared library + public plugin API) and Boost.DLL plugins composed from YAML.
cmake_minimum_required(VERSION 3.18)
project(rotorlab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROTORLAB_NATIVE "Compile for the build machine's CPU (-march=native)" ON)
option(ROTORLAB_BUILD_TESTS "Build the GoogleTest suite" ON)
# Sanitizer build (docs/reliability.md): e.g. -DROTORLAB_SANITIZE=address,undefined compiles the
# kernel, the plugins and the tests with -fsanitize=<list>; every UBSan finding aborts the test.
set(ROTORLAB_SANITIZE "" CACHE STRING "Sanitizers for every target (e.g. address,undefined); empty: none")
# libFuzzer targets in tests/fuzz (clang only; docs/reliability.md).
option(ROTORLAB_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)

set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(ROTORLAB_PLUGIN_DIR ${PROJECT_BINARY_DIR}/lib/rotorlab/plugins)

find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)  # SHA-256 of the composed case (summary.json)
if(NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
if(ROTORLAB_NATIVE)
  add_compile_options(-march=native)
endif()

if(ROTORLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ROTORLAB_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  if(NOT ROTORLAB_SANITIZE)
    set(ROTORLAB_SANITIZE address,undefined)
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(ROTORLAB_SANITIZE)
  add_compile_options(-fsanitize=${ROTORLAB_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${ROTORLAB_SANITIZE})
endif()

include(cmake/Rotorlab.cmake)

if(ROTORLAB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(framework)
add_subdirectory(plugins)
if(ROTORLAB_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ROTORLAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# The SDK (docs/writing_a_plugin.md): `cmake --install build --prefix P` installs bin/rotorlab, the
# kernel library and public headers, the plugins (lib/rotorlab/plugins), the airfoil data, configs
# and report tools (share/rotorlab), and the CMake package: find_package(rotorlab) gives
# rotorlab::kernel and rotorlab_add_plugin().
include(CMakePackageConfigHelpers)
install(EXPORT rotorlabTargets NAMESPACE rotorlab:: DESTINATION lib/cmake/rotorlab)
configure_package_config_file(cmake/rotorlabConfig.cmake.in ${PROJECT_BINARY_DIR}/rotorlabConfig.cmake
  INSTALL_DESTINATION lib/cmake/rotorlab)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rotorlabConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rotorlabConfig.cmake ${PROJECT_BINARY_DIR}/rotorlabConfigVersion.cmake
  cmake/RotorlabPlugin.cmake DESTINATION lib/cmake/rotorlab)
install(DIRECTORY data/ DESTINATION share/rotorlab/data)
install(DIRECTORY configs/ DESTINATION share/rotorlab/configs)
install(DIRECTORY templates/ DESTINATION share/rotorlab/templates)
install(FILES tools/study_report.py tools/study_analysis.py tools/sweep_plot.py tools/validation_report.py
  DESTINATION share/rotorlab/tools)
