add_subdirectory(uav)
add_subdirectory(grid)
# Bad input files of every world format (docs/bad-input.md).
find_package(PNG REQUIRED)  # the size-limit test writes a large PNG
ompl_mcoa_test(test_worlds_bad_input test_bad_input.cpp LIBS ompl_mcoa_grid ompl_mcoa_uav ompl_mcoa_programs PNG::PNG)
