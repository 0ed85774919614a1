# cmake -P script: the program BINARY loads the OMPL shared library CMake configured against
# (EXPECTED), not another one that happens to be on the system (e.g. Debian's 1.5.2 while the
# build chose 2.0.2). Usage: cmake -DBINARY=... -DEXPECTED=... -P check_linked_ompl.cmake
execute_process(COMMAND ldd "${BINARY}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ldd ${BINARY} failed (${rc}): ${err}")
endif()
string(REGEX MATCH "libompl\\.so[^ \t]* => ([^ \t\n]+)" line "${out}")
if(NOT line)
  message(FATAL_ERROR "${BINARY} does not load libompl:\n${out}")
endif()
get_filename_component(loaded "${CMAKE_MATCH_1}" REALPATH)
get_filename_component(expected "${EXPECTED}" REALPATH)
if(NOT loaded STREQUAL expected)
  message(FATAL_ERROR "${BINARY} loads ${loaded}, but the build was configured against ${expected}")
endif()
message(STATUS "${BINARY} loads ${loaded}")
