# The layering rule (README "Layout"), checked on the tree, and the checker itself on a small tree
# with one upward include, one forbidden OMPL include and one upward link (it must fail there).
add_test(NAME layout.layers_point_down
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME layout.checker_finds_violations
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/bad-tree)
set_tests_properties(layout.checker_finds_violations PROPERTIES
  PASS_REGULAR_EXPRESSION "layering: 3 violation\\(s\\)")
set_tests_properties(layout.layers_point_down layout.checker_finds_violations PROPERTIES LABELS layout)
# The code style (.clang-format, OMPL's) holds for every tracked C++ file.
find_program(OMPL_MCOA_CLANG_FORMAT NAMES clang-format clang-format-14)
if(OMPL_MCOA_CLANG_FORMAT)
  add_test(NAME layout.clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/format.sh --check)
  set_tests_properties(layout.clang_format PROPERTIES LABELS layout
                       ENVIRONMENT CLANG_FORMAT=${OMPL_MCOA_CLANG_FORMAT})
endif()
