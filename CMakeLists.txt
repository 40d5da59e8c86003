cmake_minimum_required(VERSION 3.16)
project(ompl_dqn VERSION 0.1.0 LANGUAGES CXX)

# ---- options ---------------------------------------------------------------
option(OMPL_DQN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OMPL_DQN_BUILD_BENCHMARKS "Build the Google Benchmark programs under bench/" ON)
option(OMPL_DQN_BUILD_DEMOS "Build the ompl_dqn command-line tool and example programs" ON)
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(OMPL_DQN_NATIVE "Compile everything for this machine's CPU (-march=native) instead of any x86-64" OFF)
option(OMPL_DQN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OMPL_DQN_BUILD_FUZZERS "Build the libFuzzer targets under tests/fuzz (clang; implies OMPL_DQN_SANITIZE)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# Installed libraries find each other, and installed programs find them, wherever the prefix is.
set(CMAKE_INSTALL_RPATH "$ORIGIN;$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

# ---- dependencies (all from Debian 12) --------------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(octomap 1.9 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
include(OmplTarget)  # find_package(ompl) + the ompl::ompl target it lacks
include(OmplDqnLibrary)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)

# Warnings for our own targets only.
add_library(ompl_dqn_warnings INTERFACE)
target_compile_options(ompl_dqn_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
# GCC 12 reports false "may be used uninitialized" inside its own AVX-512 intrinsics headers (via Eigen).
target_compile_options(ompl_dqn_warnings INTERFACE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)

# The default build runs on any x86-64 (the hot kernels dispatch at run time: learning/src/Kernels.h). The
# opt-in OMPL_DQN_NATIVE compiles every translation unit with -march=native (Eigen's vectorisation and
# alignment must agree across all code that shares its matrices); the binaries then run on this CPU only. The
# flag does not travel with the installed package: the planner's headers hold no Eigen type (see learning/).
if(OMPL_DQN_NATIVE)
  add_compile_options(-march=native)
endif()

if(OMPL_DQN_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "OMPL_DQN_BUILD_FUZZERS needs clang: configure with CXX=clang++ CC=clang")
  endif()
  set(OMPL_DQN_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(OMPL_DQN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- libraries -------------------------------------------------------------
add_subdirectory(maps)
add_subdirectory(learning)
add_subdirectory(plugin)

if(OMPL_DQN_BUILD_DEMOS)
  add_subdirectory(demos)
endif()
if(OMPL_DQN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(OMPL_DQN_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(OMPL_DQN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# ---- install + export: find_package(ompl_dqn) ------------------------------
# The shipped models: the default (scripts/make_default_model.sh), which plan and benchmark use when none is
# given, and the fast one (scripts/make_fast_model.sh, --model fast).
install(FILES models/default.model models/fast.model DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_dqn/models)
include(CMakePackageConfigHelpers)
install(EXPORT ompl_dqnTargets NAMESPACE ompl_dqn:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_dqn)
configure_package_config_file(cmake/ompl_dqnConfig.cmake.in "${CMAKE_CURRENT_BINARY_DIR}/ompl_dqnConfig.cmake"
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_dqn)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/ompl_dqnConfigVersion.cmake"
                                 COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/ompl_dqnConfig.cmake" "${CMAKE_CURRENT_BINARY_DIR}/ompl_dqnConfigVersion.cmake"
              cmake/OmplTarget.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_dqn)
