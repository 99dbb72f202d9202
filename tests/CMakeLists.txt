include(GoogleTest)

# What every GoogleTest program is built with: the scenario layer, gtest's main, the tests' helpers, the test code's
# own optimisation (GAZELAB_TEST_OPTIMIZE) and where the binary and the test data are.
function(gazelab_test_target name)
  target_link_libraries(${name} PRIVATE gazelab_batch gazelab_tools GTest::gtest_main ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_options(${name} PRIVATE ${GAZELAB_TEST_OPTIMIZE})
  target_compile_definitions(${name} PRIVATE GAZELAB_BINARY="$<TARGET_FILE:gazelab>"
                                             GAZELAB_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  if(NOT name STREQUAL "gazelab_test_pch")
    target_precompile_headers(${name} REUSE_FROM gazelab_test_pch)
  endif()
endfunction()

# The headers nearly every test parses (gtest, Eigen, json, OpenCV core, the scenario layer: test_pch.hpp), compiled
# once here and reused by each program below (the same flags, so the compilers accept it; test_viewer's one extra
# definition, GAZELAB_VIEW, appears in none of these headers): 1-3 s less per test file.
add_library(gazelab_test_pch OBJECT test_pch.cpp)
gazelab_test_target(gazelab_test_pch)
target_precompile_headers(gazelab_test_pch PRIVATE test_pch.hpp)

# One GoogleTest executable per file; label says which suite (unit, scenario) it belongs to. ONE_PROCESS: the whole
# program is one ctest test (its tests share what they render once per process) instead of one process per test.
function(gazelab_test name label)
  cmake_parse_arguments(T "ONE_PROCESS" "" "" ${ARGN})
  add_executable(${name} ${name}.cpp)
  gazelab_test_target(${name} ${T_UNPARSED_ARGUMENTS})
  if(T_ONE_PROCESS)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS ${label})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
  endif()
endfunction()

add_subdirectory(unit)
if(GAZELAB_BUILD_SCENARIO_TESTS)
  add_subdirectory(scenario)
endif()
add_subdirectory(hw)
add_subdirectory(fuzz)

# Report metrics and pages: Python (Debian's /usr/bin/python3 with numpy and matplotlib).
add_test(NAME report.metrics COMMAND /usr/bin/python3 -m unittest -v test_metrics
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/report)
add_test(NAME report.pages COMMAND /usr/bin/python3 -m unittest -v test_report
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/report)
add_test(NAME report.ptz_sweep COMMAND /usr/bin/python3 -m unittest -v test_ptz_sweep
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/report)
add_test(NAME report.sweep COMMAND /usr/bin/python3 -m unittest -v test_sweep
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/report)
set_tests_properties(report.metrics report.pages report.ptz_sweep report.sweep PROPERTIES LABELS report)
set_tests_properties(report.pages report.ptz_sweep PROPERTIES ENVIRONMENT "GAZELAB_BINARY=$<TARGET_FILE:gazelab>")

# Sweeps on Slurm: a real one-node cluster (own munged, slurmctld, slurmd) under a temporary directory; needs root
# and Debian's slurm-wlm and munge, and fails (never skips) without them.
add_test(NAME sweep.slurm_cluster COMMAND /usr/bin/python3 -m unittest -v test_slurm_cluster
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/sweep)
set_tests_properties(sweep.slurm_cluster PROPERTIES LABELS sweep TIMEOUT 300 RESOURCE_LOCK slurm)

# Every C++ file holds .clang-format (clang-format-14, dry run, any difference fails).
add_test(NAME format.clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)
set_tests_properties(format.clang_format PROPERTIES LABELS format)

# gazelab test and gazelab sweep through the binary: the suite's verdicts and JUnit, the local executor, and the
# Slurm executor on a real one-node cluster that the test starts (root needed; it fails and says why otherwise).
foreach(t suite_cli sweep_cli slurm_sweep shipped_suite run_folders pursuit babybot_learning)
  add_test(NAME sweep.${t} COMMAND /usr/bin/python3 -m unittest -v test_${t}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/sweep)
  set_tests_properties(sweep.${t} PROPERTIES LABELS sweep TIMEOUT 900
                       ENVIRONMENT "GAZELAB_BINARY=$<TARGET_FILE:gazelab>")
endforeach()
set_tests_properties(sweep.slurm_sweep PROPERTIES RESOURCE_LOCK slurm)
set_tests_properties(sweep.shipped_suite PROPERTIES TIMEOUT 2700)
# The longest tests start first (ctest -j runs the others beside them), so that none is left running alone at the end.
set_tests_properties(sweep.shipped_suite PROPERTIES COST 100000)
set_tests_properties(sweep.babybot_learning PROPERTIES COST 50000)

# The Python module (python/gazelab), through Debian's /usr/bin/python3 and pytest.
if(GAZELAB_PYTHON)
  add_test(NAME python.gazelab COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python.gazelab PROPERTIES LABELS python ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endif()
