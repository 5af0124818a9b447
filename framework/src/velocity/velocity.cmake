# Fast Biot–Savart summation (issue 4): kernels in include/rotorlab/biot_savart.hpp, direct and FMM
# summation in include/rotorlab/fast_summation.hpp, `rotorlab bench velocity` in bench_velocity.hpp.
# Included by framework/CMakeLists.txt; paths are relative to framework/.
list(APPEND ROTORLAB_KERNEL_SOURCES
  src/velocity/expansion.cpp
  src/velocity/octree.cpp
  src/velocity/huge_alloc.cpp
  src/velocity/direct_summation.cpp
  src/velocity/fast_summation.cpp
  src/velocity/fmm_evaluate.cpp
  src/velocity/distributions.cpp
  src/velocity/bench_velocity.cpp
)
list(APPEND ROTORLAB_KERNEL_TESTS
  src/velocity/biot_savart_test.cpp
  src/velocity/expansion_test.cpp
  src/velocity/fast_summation_test.cpp
  src/velocity/huge_alloc_test.cpp
)
# The numerical core is compute-bound: optimised whatever the build type, and sqrt without errno so
# that the P2P loops vectorise (the code never takes the root of a negative number).
set_source_files_properties(
  ${CMAKE_CURRENT_LIST_DIR}/direct_summation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fmm_evaluate.cpp
  ${CMAKE_CURRENT_LIST_DIR}/expansion.cpp
  PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno")
