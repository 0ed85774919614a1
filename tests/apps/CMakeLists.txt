# Tests of layer apps: the command-line programs run as a user runs them (exit codes, messages,
# output), each test naming the programs it drives.
set(_grid_data "${PROJECT_SOURCE_DIR}/tests/worlds/grid/data")
function(ompl_mcoa_app_test name)
  ompl_mcoa_test(${name} ${ARGN})
  target_compile_definitions(${name} PRIVATE
    OMPL_MCOA_GRID_TEST_DATA_DIR="${_grid_data}"
    MCOA_PLAN_EXE="$<TARGET_FILE:mcoa_plan>")
  add_dependencies(${name} mcoa_plan)
endfunction()

ompl_mcoa_app_test(test_mcoa_plan_grid test_mcoa_plan_grid.cpp LIBS ompl_mcoa_grid nlohmann_json::nlohmann_json)
ompl_mcoa_app_test(test_mcoa_plan_uav test_mcoa_plan_uav.cpp LIBS ompl_mcoa_uav nlohmann_json::nlohmann_json)
ompl_mcoa_app_test(test_mcoa_plan_input test_mcoa_plan_input.cpp LIBS ompl_mcoa_programs nlohmann_json::nlohmann_json)

if(OMPL_MCOA_BUILD_BENCHMARKS)
  ompl_mcoa_test(test_benchmark_input test_benchmark_input.cpp LIBS ompl_mcoa_programs)
  target_compile_definitions(test_benchmark_input PRIVATE
    MCOA_BENCHMARK_EXE="$<TARGET_FILE:mcoa_benchmark>" PAPER_UAV_EXE="$<TARGET_FILE:paper_uav>"
    MCOA_CLASSIC_EXE="$<TARGET_FILE:mcoa_classic>" MCOA_ROUTE_MAPS_EXE="$<TARGET_FILE:mcoa_route_maps>"
    MCOA_COUNT_EVALUATIONS_EXE="$<TARGET_FILE:mcoa_count_evaluations>")
  add_dependencies(test_benchmark_input mcoa_benchmark paper_uav mcoa_classic mcoa_route_maps mcoa_count_evaluations)
  find_package(pagmo QUIET)  # benchmark/ builds mcoa_cec2014 only with pagmo
  if(pagmo_FOUND)
    target_compile_definitions(test_benchmark_input PRIVATE CEC2014_EXE="$<TARGET_FILE:mcoa_cec2014>")
    add_dependencies(test_benchmark_input mcoa_cec2014)
  endif()
endif()
