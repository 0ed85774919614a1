# Tests of the programs library (src/programs).
ompl_mcoa_test(test_programs test_programs.cpp LIBS ompl_mcoa_programs)
ompl_mcoa_test(test_programs_scen test_scen.cpp LIBS ompl_mcoa_programs)
target_compile_definitions(test_programs_scen PRIVATE
  OMPL_MCOA_GRID_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/worlds/grid/data")
