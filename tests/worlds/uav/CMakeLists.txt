# UAV world tests.
find_package(PNG REQUIRED)  # the height-map test writes PNGs with libpng
ompl_mcoa_test(test_uav_paper_cost test_paper_cost.cpp LIBS ompl_mcoa_uav PNG::PNG)
ompl_mcoa_test(test_uav_threats test_threats.cpp LIBS ompl_mcoa_uav)
ompl_mcoa_test(test_uav_world test_uav_world.cpp LIBS ompl_mcoa_scenarios)
ompl_mcoa_test(test_uav_mcoa_plan test_mcoa_plan.cpp LIBS ompl_mcoa_uav nlohmann_json::nlohmann_json)
target_compile_definitions(test_uav_mcoa_plan PRIVATE MCOA_PLAN_EXE="$<TARGET_FILE:mcoa_plan>")
add_dependencies(test_uav_mcoa_plan mcoa_plan)
