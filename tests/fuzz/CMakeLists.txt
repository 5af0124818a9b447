# libFuzzer targets (docs/reliability.md §Fuzzing), built with -DROTORLAB_FUZZ=ON by clang, with
# the kernel and the plugins instrumented (-fsanitize=fuzzer-no-link plus ROTORLAB_SANITIZE).
# Each target's seed corpus is tests/fuzz/corpus/<target>; tools/sanitize.sh runs them.
function(rotorlab_add_fuzzer name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE rotorlab::kernel)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/framework/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ROTORLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES BUILD_RPATH "$ORIGIN/../lib")
endfunction()

rotorlab_add_fuzzer(case_fuzz case_fuzz.cpp)
# the case target validates against the plugins' schemas: they are loaded from lib/rotorlab/plugins
add_dependencies(case_fuzz wake_uniform_inflow blade_element trim_basic blade_weissinger_l
                 body_vortex_panels wake_prescribed trim_dynamic wake_vtm)
rotorlab_add_fuzzer(airfoil_fuzz airfoil_fuzz.cpp)
rotorlab_add_fuzzer(mesh_fuzz mesh_fuzz.cpp $<TARGET_OBJECTS:body_vortex_panels_core>)
target_include_directories(mesh_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/plugins/body_vortex_panels)
