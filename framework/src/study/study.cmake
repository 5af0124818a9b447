# `rotorlab study` (issue 7): runs the variants of a study file and writes the report with
# tools/study_report.py. Included by framework/CMakeLists.txt; paths are relative to framework/.
list(APPEND ROTORLAB_KERNEL_SOURCES src/study/study.cpp src/study/validate.cpp)
set_source_files_properties(src/study/study.cpp PROPERTIES
  COMPILE_DEFINITIONS "ROTORLAB_TOOLS_DIR=\"${PROJECT_SOURCE_DIR}/tools\"")
# `rotorlab validate` (validate.hpp): the suite file of the source tree by default.
set_source_files_properties(src/study/validate.cpp PROPERTIES
  COMPILE_DEFINITIONS "ROTORLAB_CONFIGS_DIR=\"${PROJECT_SOURCE_DIR}/configs\"")

# Whole-case tests of the dynamic trim and the study command (need the in-tree plugins).
rotorlab_add_test(study_test SOURCES src/study/study_test.cpp LABELS integration)
if(TARGET study_test)
  target_include_directories(study_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  add_dependencies(study_test rotorlab wake_uniform_inflow blade_element trim_dynamic)
endif()
# `rotorlab validate --quick` against the committed baseline of its predictions (a regression
# check at CI resolution, not a validation; rewrite it with --write-baseline when a change is meant).
if(ROTORLAB_BUILD_TESTS AND EXISTS /usr/bin/python3)
  add_test(NAME validate_quick_baseline
    COMMAND rotorlab validate --quick --quiet --force -o ${PROJECT_BINARY_DIR}/validate_quick
            --baseline ${PROJECT_SOURCE_DIR}/tests/baselines/validation_quick.json
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(validate_quick_baseline PROPERTIES LABELS integration)
endif()
# The report's numerical kernels (A.7 decomposition, spectra) are Python: tested with unittest.
if(ROTORLAB_BUILD_TESTS AND EXISTS /usr/bin/python3)
  add_test(NAME study_analysis_py COMMAND /usr/bin/python3 -m unittest -v test_study_analysis
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tools)
  set_tests_properties(study_analysis_py PROPERTIES LABELS unit)
endif()
