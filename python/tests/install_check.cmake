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
set(code [=[
import os, sys
import ompl_mcoa as om
assert om.__file__.startswith(sys.argv[1]), om.__file__
r = om.minimize(om.test_problem("sphere", 4, -5.0, 5.0), iterations=20, seed=2)
assert r.evaluations > 0 and r.fun < 25, r
default = os.path.join(sys.argv[2], sys.argv[3])
print("imported", om.__file__, "; default site", default, "on sys.path:", default in sys.path)
if sys.argv[2] == "/usr/local" and default not in sys.path:
    sys.exit(f"{default} is not on the interpreter's sys.path {sys.path}")
]=])
run(${CMAKE_COMMAND} -E env --unset=PYTHONPATH PYTHONPATH=${PREFIX}/${SITE} ${PYTHON} -c "${code}"
    ${PREFIX} ${DEFAULT_PREFIX} ${SITE})
