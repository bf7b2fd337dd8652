# Google Benchmark programs: bench/*.cpp, one program each. Figures go to bench/results/.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${bench_srcs})
  get_filename_component(bn ${src} NAME_WE)
  add_executable(${bn} ${src})
  target_compile_options(${bn} PRIVATE ${LF_WARNINGS})
  target_link_libraries(${bn} PRIVATE lf_common lf_stationary lf_sh lf_langevin lf_granular
    lf_fitting benchmark::benchmark)
endforeach()
