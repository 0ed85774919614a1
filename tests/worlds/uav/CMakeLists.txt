# UAV world tests.
find_package(PNG REQUIRED)  # the height-map test writes PNGs with libpng
ompl_mcoa_test(test_uav_paper_cost test_paper_cost.cpp LIBS ompl_mcoa_uav PNG::PNG)
ompl_mcoa_test(test_uav_threats test_threats.cpp LIBS ompl_mcoa_uav)
ompl_mcoa_test(test_uav_world test_uav_world.cpp LIBS ompl_mcoa_scenarios)
ompl_mcoa_test(test_uav_paper_cost_kernels test_paper_cost_kernels.cpp LIBS ompl_mcoa_uav)
# The two kernels keep their code apart (see the script); under a second.
add_test(NAME uav.kernel_symbols_apart
         COMMAND ${CMAKE_COMMAND} "-DOBJECTS=$<JOIN:$<TARGET_OBJECTS:ompl_mcoa_uav>,$<COMMA>>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_kernel_symbols.cmake)
ompl_mcoa_test(test_uav_fast_checks test_fast_checks.cpp LIBS ompl_mcoa_scenarios)
ompl_mcoa_test(test_uav_terrain_segment test_terrain_segment.cpp LIBS ompl_mcoa_uav)
