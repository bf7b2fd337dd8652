cmake_minimum_required(VERSION 3.25)
project(leidenfrost VERSION 0.1.0 LANGUAGES C CXX)

# Release -O3 unless the user asks otherwise.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(LF_WITH_MPI "Build the MPI sweep driver" ON)
option(LF_WITH_BENCH "Build the Google Benchmark programs" ON)
option(LF_WITH_FUZZ "Build the libFuzzer targets (clang; `make fuzz`)" OFF)

# ---- dependencies: Debian packages only (scripts/install-deps.sh installs them) ----
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_package(SUNDIALS REQUIRED CONFIG COMPONENTS arkode cvode nvecserial)
find_package(GSL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C HL)
find_package(GTest REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
if(LF_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(LF_WITH_BENCH)
  find_package(benchmark QUIET)
endif()

# Warnings for the project's own code only (dependencies come in as SYSTEM).
set(LF_WARNINGS -Wall -Wextra -Wpedantic)
# GCC 12 reports a false -Wrestrict inside libstdc++ for `"literal" + std::string&&`
# (GCC bug 105651, fixed in GCC 13); it says nothing about the project's code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND LF_WARNINGS -Wno-restrict)
endif()

# Version and git revision: written at configure time and refreshed at every build
# (cmake/git_revision.cmake), so that a binary built after a commit records that commit.
set(LF_VERSION_ARGS -DSRC=${CMAKE_SOURCE_DIR} -DIN=${CMAKE_SOURCE_DIR}/common/version.hpp.in
    -DOUT=${CMAKE_BINARY_DIR}/generated/common/version.hpp -DPROJECT_VERSION=${PROJECT_VERSION})
execute_process(COMMAND ${CMAKE_COMMAND} ${LF_VERSION_ARGS} -P ${CMAKE_SOURCE_DIR}/cmake/git_revision.cmake)
add_custom_target(lf_git_revision
  COMMAND ${CMAKE_COMMAND} ${LF_VERSION_ARGS} -P ${CMAKE_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/common/version.hpp
  COMMENT "git revision into version.hpp")

# lf_library(NAME DIR [DEPS ...]): every .cpp under DIR (recursively) is one library,
# so a new observer or scheme is one new file and nothing else, and a new boundary one new
# file (granular/boundaries/) plus its line in the registry (granular/boundary.cpp).
function(lf_library name dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT srcs)  # a module with headers only (or not started yet)
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
    target_link_libraries(${name} INTERFACE ${ARGN})
    return()
  endif()
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
  target_compile_options(${name} PRIVATE ${LF_WARNINGS})
  target_link_libraries(${name} PUBLIC ${ARGN})
endfunction()

lf_library(lf_common common
  tomlplusplus::tomlplusplus hdf5::hdf5 hdf5::hdf5_hl nlohmann_json::nlohmann_json
  fmt::fmt spdlog::spdlog Threads::Threads PkgConfig::FFTW3)
add_dependencies(lf_common lf_git_revision)
lf_library(lf_stationary continuum/stationary lf_common GSL::gsl)
lf_library(lf_sh continuum/sh lf_common lf_stationary PkgConfig::FFTW3
  SUNDIALS::arkode SUNDIALS::cvode SUNDIALS::nvecserial Eigen3::Eigen)
lf_library(lf_langevin continuum/langevin lf_common lf_stationary Eigen3::Eigen)
lf_library(lf_granular granular lf_common PkgConfig::FFTW3 GSL::gsl Eigen3::Eigen)
# The report (fitting/report) reads each producer's files through that producer's reader.
lf_library(lf_fitting fitting lf_common lf_stationary lf_granular lf_langevin lf_sh GSL::gsl Eigen3::Eigen)
# The paper pipeline sits above everything: granular sweeps, continuum runs, fits, report.
# Nothing below includes it.
lf_library(lf_pipeline pipeline lf_granular lf_langevin lf_sh lf_fitting)

# The one program.
file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*.cpp)
add_executable(leidenfrost ${app_srcs})
add_dependencies(leidenfrost lf_git_revision)
target_compile_options(leidenfrost PRIVATE ${LF_WARNINGS})
target_link_libraries(leidenfrost PRIVATE lf_common lf_stationary lf_sh lf_langevin
  lf_granular lf_fitting lf_pipeline CLI11::CLI11)
if(MPI_CXX_FOUND)
  target_link_libraries(leidenfrost PRIVATE MPI::MPI_CXX)
  target_compile_definitions(leidenfrost PRIVATE LF_HAVE_MPI=1)
endif()

enable_testing()
add_subdirectory(tests)
if(LF_WITH_BENCH AND benchmark_FOUND)
  add_subdirectory(bench)
endif()
