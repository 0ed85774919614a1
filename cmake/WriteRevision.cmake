# Script mode (cmake -DSOURCE_DIR=... -DOUTPUT=... -P WriteRevision.cmake), run at every build by
# the target ompl_mcoa_revision (src/programs/CMakeLists.txt): writes the source tree's git
# revision ("git describe --always --dirty", or "unknown" outside a git checkout) into OUTPUT as
# a C string literal, and touches OUTPUT only when the text changed, so that only Revision.cpp
# recompiles after a commit or an edit. Why at build time, not at configure time: a configure-time
# revision goes stale at the first commit after cmake ran.
execute_process(COMMAND git -C "${SOURCE_DIR}" describe --always --dirty
                OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE status ERROR_QUIET)
if(NOT status EQUAL 0 OR revision STREQUAL "")
  set(revision "unknown")
endif()
set(text "\"${revision}\"\n")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
else()
  set(old "")
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUTPUT}" "${text}")
endif()
