find_package(GTest REQUIRED)
include(GoogleTest)

# ompl_mcoa_test(<name> <sources...> [LIBS <libs...>]): one GoogleTest executable, its tests
# registered one by one with ctest.
function(ompl_mcoa_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main ompl_mcoa_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    OMPL_MCOA_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    OMPL_MCOA_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 300)
endfunction()

add_subdirectory(optim)
add_subdirectory(planners)
add_subdirectory(worlds)
add_subdirectory(programs)
add_subdirectory(apps)
add_subdirectory(install)
add_subdirectory(benchmark)
add_subdirectory(layout)
add_subdirectory(plot)
add_subdirectory(fuzz)
