# Helpers shared by the kernel, the plugins and the tests.

# rotorlab_add_plugin(<target> <sources>...): a dlopen-only MODULE library placed in
# lib/rotorlab/plugins, which the kernel searches next to the executable.
function(rotorlab_add_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE rotorlab::kernel)
  set_target_properties(${name} PROPERTIES PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY ${ROTORLAB_PLUGIN_DIR}
    BUILD_RPATH "$ORIGIN/../.." INSTALL_RPATH "$ORIGIN/../..")
  # clang links the sanitizer runtimes into executables only: a sanitized plugin takes its
  # __asan_*/__ubsan_* symbols from the executable that loads it.
  if(NOT (ROTORLAB_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang"))
    target_link_options(${name} PRIVATE "LINKER:--no-undefined")
  endif()
  install(TARGETS ${name} LIBRARY DESTINATION lib/rotorlab/plugins)
endfunction()

# rotorlab_add_test(<name> SOURCES <files>... [LIBS <targets>...] [LABELS <labels>...])
# One GoogleTest executable; every TEST is registered with ctest by gtest_discover_tests.
# Tests run with the source tree as working directory and ROTORLAB_SOURCE_DIR set.
function(rotorlab_add_test name)
  if(NOT ROTORLAB_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE rotorlab::kernel GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    ROTORLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ROTORLAB_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(labels unit)
  if(T_LABELS)
    set(labels ${T_LABELS})
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS "${labels}" ENVIRONMENT "ROTORLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    DISCOVERY_TIMEOUT 60)
endfunction()
