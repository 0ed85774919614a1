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
# The size limits (README "Layout"): no function over 80 lines and no source file over 600 lines
# in the C++ and Python outside tests/, except the files of size-allowlist.txt, which must still
# exceed a limit (under 1 s on the 2-core VM); and the checker itself on a generated tree with one
# violation of each kind, a stale allow-list entry and functions of exactly 80 lines (it must find
# exactly those; 0.1 s).
add_test(NAME layout.functions_and_files_short
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_sizes.py ${PROJECT_SOURCE_DIR})
add_test(NAME layout.size_checker_finds_violations
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_sizes.py --self-test)
set_tests_properties(layout.size_checker_finds_violations PROPERTIES
  PASS_REGULAR_EXPRESSION "size self-test: 5 violation\\(s\\), expected 5 - ok")
set_tests_properties(layout.functions_and_files_short layout.size_checker_finds_violations PROPERTIES
  LABELS layout)
