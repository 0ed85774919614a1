# cmake -P script (install.python_module): cmake --install of the component python into a scratch
# prefix, the package imported from there and used; and the prefix cmake --install uses by default
# is one whose site directory the interpreter reads without PYTHONPATH.
file(REMOVE_RECURSE "${PREFIX}")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${PREFIX}" --component python)
run(${CMAKE_COMMAND} -E env --unset=PYTHONPATH PYTHONPATH=${PREFIX}/${SITE} ${PYTHON}
    ${CMAKE_CURRENT_LIST_DIR}/install_check.py ${PREFIX} ${DEFAULT_PREFIX} ${SITE})
