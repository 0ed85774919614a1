# Layer 4 support: what the command-line programs (apps/, benchmark/) share. Not part of the
# installed library (ompl_mcoa::ompl_mcoa): a user's program builds its planners itself.
add_library(ompl_mcoa_programs STATIC
  BenchmarkLog.cpp
  Cli.cpp
  CommandLine.cpp
  Interrupt.cpp
  Output.cpp
  PathMetrics.cpp
  PlannerBuilder.cpp
  PlannerSpec.cpp
  Plot.cpp
  Revision.cpp
  RunRecord.cpp
  Scen.cpp
  Schedule.cpp
)
target_include_directories(ompl_mcoa_programs PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(ompl_mcoa_programs PUBLIC ompl_mcoa_scenarios ompl_mcoa_planners ompl_mcoa_optim
                      nlohmann_json::nlohmann_json Boost::program_options PRIVATE ompl_mcoa_warnings)
target_compile_features(ompl_mcoa_programs PUBLIC cxx_std_17)
# The plot scripts are run from the source tree (override: $OMPL_MCOA_PLOT_DIR).
target_compile_definitions(ompl_mcoa_programs PRIVATE OMPL_MCOA_PLOT_DIR="${PROJECT_SOURCE_DIR}/scripts/plot")
# The source's git revision, rewritten at every build (only when it changed): buildRevision().
set(OMPL_MCOA_REVISION_FILE ${CMAKE_CURRENT_BINARY_DIR}/generated/ompl_mcoa_revision.inc)
add_custom_target(ompl_mcoa_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${OMPL_MCOA_REVISION_FILE}
          -P ${PROJECT_SOURCE_DIR}/cmake/WriteRevision.cmake
  BYPRODUCTS ${OMPL_MCOA_REVISION_FILE}
  COMMENT "ompl-mcoa revision" VERBATIM)
add_dependencies(ompl_mcoa_programs ompl_mcoa_revision)
target_include_directories(ompl_mcoa_programs PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(ompl_mcoa_programs PRIVATE OMPL_MCOA_VERSION="${PROJECT_VERSION}")
