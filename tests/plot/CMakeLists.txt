# The UAV pictures (issue 11): paper_uav's figure data, scripts/plot/plot_paper_uav.py,
# paper_uav_table.py --plots and mcoa_plan --plot on UAV worlds produce PNGs of the expected
# size; a failing plot script fails the test. `ctest -L plot`.
if(OMPL_MCOA_BUILD_BENCHMARKS)
  add_test(NAME plot.uav_pictures
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_plots.py
                   $<TARGET_FILE:paper_uav> $<TARGET_FILE:mcoa_plan> ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(plot.uav_pictures PROPERTIES TIMEOUT 300 LABELS plot)
endif()
