# `rotorlab sweep` (issue 18): one case at many points, in parallel child processes, one table.
# Included by framework/CMakeLists.txt; paths are relative to framework/.
list(APPEND ROTORLAB_KERNEL_SOURCES src/sweep/sweep.cpp src/sweep/point_pool.cpp)

rotorlab_add_test(sweep_test SOURCES src/sweep/sweep_test.cpp LABELS integration)
if(TARGET sweep_test)
  target_include_directories(sweep_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  add_dependencies(sweep_test rotorlab wake_uniform_inflow blade_element trim_basic)
endif()
