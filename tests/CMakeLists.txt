include(GoogleTest)

# lf_test_suite(NAME DIR LIBS...): tests/DIR/*.cpp is one test program (fast, in CI);
# tests/DIR/long/*.cpp is a second one carrying the ctest label `long` (make test-long).
function(lf_test_suite name dir)
  file(GLOB fast CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(fast)
    add_executable(test_${name} ${fast})
    target_compile_options(test_${name} PRIVATE ${LF_WARNINGS})
    target_link_libraries(test_${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
    target_compile_definitions(test_${name} PRIVATE
      LF_SOURCE_DIR="${CMAKE_SOURCE_DIR}" LF_BINARY_DIR="${CMAKE_BINARY_DIR}")
    gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fast)
  endif()
  file(GLOB slow CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/long/*.cpp)
  if(slow)
    add_executable(test_${name}_long ${slow})
    target_compile_options(test_${name}_long PRIVATE ${LF_WARNINGS})
    target_link_libraries(test_${name}_long PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
    target_compile_definitions(test_${name}_long PRIVATE
      LF_SOURCE_DIR="${CMAKE_SOURCE_DIR}" LF_BINARY_DIR="${CMAKE_BINARY_DIR}")
    gtest_discover_tests(test_${name}_long DISCOVERY_TIMEOUT 60 PROPERTIES LABELS long)
  endif()
endfunction()

lf_test_suite(common common lf_common)
lf_test_suite(stationary stationary lf_stationary)
lf_test_suite(sh sh lf_sh)
lf_test_suite(langevin langevin lf_langevin)
lf_test_suite(granular granular lf_granular)
lf_test_suite(fitting fitting lf_fitting)
lf_test_suite(observables observables lf_granular)
lf_test_suite(contract contract lf_granular lf_fitting)
lf_test_suite(configs configs lf_granular lf_fitting lf_sh lf_langevin lf_pipeline)
lf_test_suite(pipeline pipeline lf_pipeline)
lf_test_suite(fft fft lf_sh lf_granular)

# Command-line tests: the program itself, its exit codes and its files.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(t ${cli_tests})
  get_filename_component(tn ${t} NAME_WE)
  add_test(NAME cli_${tn} COMMAND bash ${t} $<TARGET_FILE:leidenfrost> ${CMAKE_SOURCE_DIR})
  # exit 77: a check that cannot run here (no mpirun, no AVX2) is reported as skipped
  set_tests_properties(cli_${tn} PROPERTIES LABELS fast TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()
# The whole demo (about a minute on two idle cores), slower beside the rest of the suite.
set_tests_properties(cli_demo_report PROPERTIES TIMEOUT 900)

# Fuzz targets (tests/fuzz/): replay and smoke tests here, libFuzzer binaries under `make fuzz`.
add_subdirectory(fuzz)
