# Fuzz targets (label fuzz): the map/image reader, the world-file reader, the .scen reader,
# parameter parsing and the programs' option parsing (fuzz_cli). With OMPL_MCOA_FUZZ=ON (clang, the --sanitize build) they are libFuzzer
# programs: ctest runs each for OMPL_MCOA_FUZZ_SECONDS on a copy of its seed corpus, and once over
# its regression inputs. Otherwise (GCC) a replay main() runs them over the seeds and the
# regression inputs. scripts/fuzz.sh SECONDS runs longer campaigns.
set(OMPL_MCOA_FUZZ_SECONDS 5 CACHE STRING "Seconds of each fuzz target's ctest run")
set(_fuzz_libs_map ompl_mcoa_grid ompl_mcoa_images)
set(_fuzz_libs_world ompl_mcoa_uav)
set(_fuzz_libs_scen ompl_mcoa_programs)
set(_fuzz_libs_params ompl_mcoa_planners)
set(_fuzz_libs_cli ompl_mcoa_programs)
foreach(t map world scen params cli)
  set(src ${CMAKE_CURRENT_SOURCE_DIR})
  if(OMPL_MCOA_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${t} fuzz_${t}.cpp replay_main.cpp)
  endif()
  target_link_libraries(fuzz_${t} PRIVATE ${_fuzz_libs_${t}} ompl_mcoa_warnings)
  file(GLOB _regressions LIST_DIRECTORIES false ${src}/regressions/${t}/*)
  list(FILTER _regressions EXCLUDE REGEX "(README|\.keep)$")
  if(OMPL_MCOA_FUZZ)
    set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus-${t})
    add_test(NAME fuzz.${t}.short
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:fuzz_${t}>
                     ${OMPL_MCOA_FUZZ_SECONDS} ${corpus} ${src}/seeds/${t})
    math(EXPR _fuzz_timeout "${OMPL_MCOA_FUZZ_SECONDS} + 300")
    set_tests_properties(fuzz.${t}.short PROPERTIES LABELS fuzz TIMEOUT ${_fuzz_timeout})
    if(_regressions)
      add_test(NAME fuzz.${t}.regressions COMMAND fuzz_${t} ${_regressions})
      set_tests_properties(fuzz.${t}.regressions PROPERTIES LABELS fuzz)
    endif()
  else()
    add_test(NAME fuzz.${t}.replay COMMAND fuzz_${t} ${src}/seeds/${t} ${_regressions})
    set_tests_properties(fuzz.${t}.replay PROPERTIES LABELS fuzz)
  endif()
endforeach()
