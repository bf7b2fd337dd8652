# Fuzz targets, one per reader (issue 17). Each fuzz_<name>.cpp defines
# LLVMFuzzerTestOneInput:
#   scene    granular scene TOML + --set          fit_csv  fit CSV tables, sample specs
#   plans    sweep and report plans               h5       analyze / --from / --resume / compare inputs
# With LF_WITH_FUZZ (clang, `make fuzz`): libFuzzer binaries fuzz_<name>, built with
# -fsanitize=fuzzer,address,undefined. Otherwise (the normal build): fuzz_<name>_replay, a
# plain driver (replay_main.cpp) that runs the crash inputs of regressions/<name> and the
# seed corpus (fast label) and a 10 s mutation smoke run (long label).
set(LF_FUZZ_TARGETS scene fit_csv plans h5)
set(LF_FUZZ_LIBS_scene lf_granular)
set(LF_FUZZ_LIBS_fit_csv lf_fitting)
set(LF_FUZZ_LIBS_plans lf_granular lf_fitting)
set(LF_FUZZ_LIBS_h5 lf_granular lf_fitting)

foreach(t ${LF_FUZZ_TARGETS})
  if(LF_WITH_FUZZ)
    set(exe fuzz_${t})
    add_executable(${exe} fuzz_${t}.cpp)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer,address,undefined)
  else()
    set(exe fuzz_${t}_replay)
    add_executable(${exe} fuzz_${t}.cpp replay_main.cpp)
    add_test(NAME fuzz_regress_${t}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_target.sh $<TARGET_FILE:${exe}> ${t}
                     ${CMAKE_SOURCE_DIR} $<TARGET_FILE:leidenfrost> 0)
    set_tests_properties(fuzz_regress_${t} PROPERTIES LABELS fast TIMEOUT 300)
    add_test(NAME fuzz_smoke_${t}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_target.sh $<TARGET_FILE:${exe}> ${t}
                     ${CMAKE_SOURCE_DIR} $<TARGET_FILE:leidenfrost> 10)
    set_tests_properties(fuzz_smoke_${t} PROPERTIES LABELS long TIMEOUT 300)
  endif()
  target_compile_options(${exe} PRIVATE ${LF_WARNINGS})
  target_link_libraries(${exe} PRIVATE ${LF_FUZZ_LIBS_${t}})
endforeach()
