cmake_minimum_required(VERSION 3.16)
project(ompl_mcoa VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Multi-Strategy Enhanced Crayfish Optimization (MCOA) as an OMPL planner")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(OMPL_MCOA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OMPL_MCOA_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(OMPL_MCOA_FUZZ "Build the fuzz targets as libFuzzer programs (clang; scripts/run-tests.sh --sanitize)" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# ---------------------------------------------------------------------------
# Dependencies (all from Debian bookworm packages)
# ---------------------------------------------------------------------------
find_package(Threads REQUIRED)
find_package(fcl 0.7 REQUIRED)           # libfcl-dev
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3.10 REQUIRED) # nlohmann-json3-dev: JSON output and world files
# libpagmo-dev (2.18): the optimizer core's CMA-ES, xNES and SaDE (src/optim/algorithms/Pagmo.cpp).
# Required, not optional: the registry, the planners, the docs and the tests name the same
# optimizers in every build.
find_package(pagmo REQUIRED)

# OMPL 1.5 to 2.x (Debian's 1.5.2 by default; another with -DCMAKE_PREFIX_PATH=<its prefix>),
# wrapped in the INTERFACE target ompl_mcoa_ompl. Version differences in the code:
# include/ompl_mcoa/planners/OmplCompat.h.
include(${PROJECT_SOURCE_DIR}/cmake/OmplMcoaOmpl.cmake)

# Warnings for our own targets only.
add_library(ompl_mcoa_warnings INTERFACE)
target_compile_options(ompl_mcoa_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)

# Helper: a layer library of the project. Layers only point down:
#   optim (no OMPL)  <-  planners (OMPL)  <-  worlds (FCL, maps)  <-  apps, demos, benchmark
# Each layer is its own static library so the build itself refuses an upward include
# (optim does not even see OMPL's headers); ompl_mcoa::ompl_mcoa is the one target users link.
function(ompl_mcoa_layer name)
  add_library(${name} STATIC ${ARGN})
  add_library(ompl_mcoa::${name} ALIAS ${name})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${name} PRIVATE $<BUILD_INTERFACE:ompl_mcoa_warnings>)
  target_compile_features(${name} PUBLIC cxx_std_17)
  set_property(GLOBAL APPEND PROPERTY OMPL_MCOA_LAYERS ${name})
endfunction()

# Where built-in data (the paper's maps and world) is found at run time: the source tree for
# a build, the installed share directory otherwise.
set(OMPL_MCOA_DATA_DIR "${PROJECT_SOURCE_DIR}/data")

add_subdirectory(src)

# The umbrella target: everything a user needs, one name.
add_library(ompl_mcoa INTERFACE)
add_library(ompl_mcoa::ompl_mcoa ALIAS ompl_mcoa)
get_property(_layers GLOBAL PROPERTY OMPL_MCOA_LAYERS)
target_link_libraries(ompl_mcoa INTERFACE ${_layers})

add_subdirectory(apps)
add_subdirectory(demos)

if(OMPL_MCOA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OMPL_MCOA_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
# The Python module ompl_mcoa (pybind11; OMPL_MCOA_PYTHON, on when pybind11 is found): docs/python.md.
add_subdirectory(python)

# ---------------------------------------------------------------------------
# Install and CMake package export: find_package(ompl_mcoa) -> ompl_mcoa::ompl_mcoa
# ---------------------------------------------------------------------------
install(DIRECTORY include/ompl_mcoa DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_mcoa)
install(TARGETS ompl_mcoa ompl_mcoa_ompl ompl_mcoa_warnings ${_layers}
        EXPORT ompl_mcoaTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT ompl_mcoaTargets NAMESPACE ompl_mcoa::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_mcoa)
configure_package_config_file(cmake/ompl_mcoaConfig.cmake.in
  ${PROJECT_BINARY_DIR}/ompl_mcoaConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_mcoa)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ompl_mcoaConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ompl_mcoaConfig.cmake
              ${PROJECT_BINARY_DIR}/ompl_mcoaConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_mcoa)
