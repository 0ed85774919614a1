# The Python module's tests (pytest, Debian's python3-pytest), run from the build tree
# (PYTHONPATH=<build>/python). They compare with the C++ programs (paper_uav, mcoa_plan,
# mcoa_benchmark), whose paths they get from the environment. About 6 s in all on the 2-core VM.
set(_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "MCOA_PLAN_EXE=$<TARGET_FILE:mcoa_plan>"
         "OMPL_MCOA_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
if(OMPL_MCOA_BUILD_BENCHMARKS)
  list(APPEND _env "PAPER_UAV_EXE=$<TARGET_FILE:paper_uav>" "MCOA_BENCHMARK_EXE=$<TARGET_FILE:mcoa_benchmark>")
endif()
foreach(part optim worlds planners benchmark_db examples)
  add_test(NAME python.${part}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${part}.py)
  set_tests_properties(python.${part} PROPERTIES ENVIRONMENT "${_env}" LABELS python TIMEOUT 120)
endforeach()

# cmake --install puts the package where the interpreter finds it: into a scratch prefix here,
# then imported from <prefix>/${OMPL_MCOA_PYTHON_INSTALL_DIR} by the interpreter with nothing else
# on its path (about 2 s).
add_test(NAME install.python_module
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
          -DPYTHON=${Python_EXECUTABLE} -DSITE=${OMPL_MCOA_PYTHON_INSTALL_DIR}
          -DDEFAULT_PREFIX=${CMAKE_INSTALL_PREFIX}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_check.cmake)
set_tests_properties(install.python_module PROPERTIES LABELS "python;install" TIMEOUT 300 RUN_SERIAL TRUE)
