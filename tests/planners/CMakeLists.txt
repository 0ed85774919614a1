# Tests of layer planners.
ompl_mcoa_test(test_planners_waypoint_problem test_waypoint_problem.cpp LIBS ompl_mcoa_planners)
ompl_mcoa_test(test_planners_segment_cache test_segment_cache.cpp LIBS ompl_mcoa_planners)
ompl_mcoa_test(test_planners_planner test_planner.cpp LIBS ompl_mcoa_planners)
ompl_mcoa_test(test_planners_factory test_factory.cpp LIBS ompl_mcoa_planners)
ompl_mcoa_test(test_planners_validated_param test_validated_param.cpp LIBS ompl_mcoa_planners)
ompl_mcoa_test(test_planners_polish test_polish.cpp LIBS ompl_mcoa_planners)
ompl_mcoa_test(test_planners_docs test_docs.cpp LIBS ompl_mcoa_planners)
ompl_mcoa_test(test_planners_inputs test_planner_inputs.cpp LIBS ompl_mcoa_planners)
ompl_mcoa_test(test_planners_search test_search_mechanisms.cpp LIBS ompl_mcoa_planners)
target_compile_definitions(test_planners_docs PRIVATE OMPL_MCOA_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
ompl_mcoa_test(test_planners_ompl_compat test_ompl_compat.cpp LIBS ompl_mcoa_planners)
target_compile_definitions(test_planners_ompl_compat PRIVATE
  OMPL_MCOA_EXPECTED_OMPL_VERSION="${OMPL_MCOA_OMPL_VERSION}")
if(OMPL_MCOA_OMPL_LIBRARY AND IS_ABSOLUTE "${OMPL_MCOA_OMPL_LIBRARY}")
  add_test(NAME planners.links_configured_ompl
           COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:test_planners_ompl_compat>
                   -DEXPECTED=${OMPL_MCOA_OMPL_LIBRARY} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_linked_ompl.cmake)
endif()
ompl_mcoa_test(test_planners_parallel test_parallel.cpp LIBS ompl_mcoa_planners)
ompl_mcoa_test(test_planners_roadmap test_roadmap.cpp LIBS ompl_mcoa_planners)
ompl_mcoa_test(test_planners_path_objectives test_path_objectives.cpp LIBS ompl_mcoa_planners)
ompl_mcoa_test(test_planners_corner_fillet test_corner_fillet.cpp LIBS ompl_mcoa_planners)
ompl_mcoa_test(test_planners_climb_limit test_climb_limit.cpp LIBS ompl_mcoa_planners)
