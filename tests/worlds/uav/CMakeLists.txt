# UAV world tests.
find_package(PNG REQUIRED)  # the height-map test writes PNGs with libpng
ompl_mcoa_test(test_uav_paper_cost test_paper_cost.cpp LIBS ompl_mcoa_uav PNG::PNG)
ompl_mcoa_test(test_uav_threats test_threats.cpp LIBS ompl_mcoa_uav)
ompl_mcoa_test(test_uav_world test_uav_world.cpp LIBS ompl_mcoa_scenarios)
ompl_mcoa_test(test_uav_paper_cost_kernels test_paper_cost_kernels.cpp LIBS ompl_mcoa_uav)
