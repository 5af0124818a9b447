# librotorlab_mpi.so: the MPI pool (src/sweep/mpi_pool.cpp), beside the kernel library, which
# loads it when a sweep or study runs under mpirun/srun. Built when an MPI is found (Debian:
# libopenmpi-dev); without it, such a run stops with an error that says so.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX)
if(NOT MPI_CXX_FOUND)
  message(STATUS "rotorlab: no MPI found (libopenmpi-dev): sweeps and studies run without mpirun only")
  return()
endif()
add_library(rotorlab_mpi MODULE src/sweep/mpi_pool.cpp)
target_include_directories(rotorlab_mpi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rotorlab_mpi PRIVATE rotorlab::kernel MPI::MPI_CXX)
set_target_properties(rotorlab_mpi PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib
  BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN")
add_dependencies(rotorlab rotorlab_mpi)
install(TARGETS rotorlab_mpi LIBRARY DESTINATION lib)

# Sweeps and a study under `mpirun --oversubscribe -np 2` against -j 1; the test sets
# OMPI_ALLOW_RUN_AS_ROOT and OMPI_ALLOW_RUN_AS_ROOT_CONFIRM for mpirun (label mpi: the sanitizer
# job, which runs the unit and integration labels, leaves them out: Open MPI's own allocations
# at exit are not the kernel's).
find_program(ROTORLAB_MPIEXEC NAMES mpirun mpiexec)
if(ROTORLAB_MPIEXEC)
  rotorlab_add_test(sweep_mpi_test SOURCES src/sweep/sweep_mpi_test.cpp LABELS mpi)
  if(TARGET sweep_mpi_test)
    target_include_directories(sweep_mpi_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_compile_definitions(sweep_mpi_test PRIVATE ROTORLAB_MPIEXEC="${ROTORLAB_MPIEXEC}")
    add_dependencies(sweep_mpi_test rotorlab rotorlab_mpi wake_uniform_inflow blade_element trim_basic trim_dynamic)
  endif()
endif()
