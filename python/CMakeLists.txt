# The Python module ompl_mcoa (docs/python.md): the pybind11 extension ompl_mcoa._core (python/src)
# and the pure-Python package around it (python/ompl_mcoa), assembled in <build>/python/ompl_mcoa so
# that the tests and the README run it from the build tree (PYTHONPATH=<build>/python), and installed
# by `cmake --install` into the interpreter's site-packages.
#
# The interpreter is /usr/bin/python3 (Debian's, with python3-numpy) unless Python_EXECUTABLE says
# otherwise: the python3 first on PATH may be another one (pyenv), without NumPy or of another ABI.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)  # pybind11-dev (Debian: /usr/lib/cmake/pybind11)
endif()
# A sanitizer build's extension could not be loaded into an uninstrumented interpreter.
set(_python_default OFF)
if(Python_FOUND AND pybind11_FOUND AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(_python_default ON)
endif()
option(OMPL_MCOA_PYTHON "Build the Python module ompl_mcoa (pybind11)" ${_python_default})
if(NOT OMPL_MCOA_PYTHON)
  message(STATUS "Python module: off (OMPL_MCOA_PYTHON; needs pybind11-dev and python3-dev)")
  return()
endif()
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "OMPL_MCOA_PYTHON=ON needs pybind11 (Debian: apt-get install pybind11-dev python3-pybind11)")
endif()
message(STATUS "Python module: ${Python_EXECUTABLE} (${Python_VERSION}), pybind11 ${pybind11_VERSION}")

# Relative to the install prefix: Debian's interpreter reads <prefix>/lib/python3.X/dist-packages
# for the prefix /usr/local (the default), others <prefix>/lib/python3.X/site-packages.
execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE _platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
set(_site site-packages)
if(_platlib MATCHES "dist-packages$")
  set(_site dist-packages)
endif()
set(OMPL_MCOA_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/${_site}"
    CACHE STRING "Where cmake --install puts the package ompl_mcoa (relative to the prefix, or absolute)")

set(OMPL_MCOA_PYTHON_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/ompl_mcoa)
pybind11_add_module(ompl_mcoa_python MODULE
  src/Module.cpp
  src/Common.cpp
  src/PyProblem.cpp
  src/ProblemBindings.cpp
  src/AlgorithmBindings.cpp
  src/UavBindings.cpp
  src/PaperCostBindings.cpp
  src/GridBindings.cpp
  src/PlanBindings.cpp
  src/PlanRun.cpp
)
set_target_properties(ompl_mcoa_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${OMPL_MCOA_PYTHON_PACKAGE})
target_link_libraries(ompl_mcoa_python PRIVATE ompl_mcoa_programs ompl_mcoa_warnings)
target_compile_definitions(ompl_mcoa_python PRIVATE OMPL_MCOA_VERSION="${PROJECT_VERSION}")

# The pure-Python files, copied beside the extension at every build (only when changed).
set(_package_files __init__.py _optimize.py _planning.py _results.py benchmark_db.py)
set(_copied)
foreach(f ${_package_files})
  add_custom_command(OUTPUT ${OMPL_MCOA_PYTHON_PACKAGE}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/ompl_mcoa/${f}
            ${OMPL_MCOA_PYTHON_PACKAGE}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ompl_mcoa/${f} VERBATIM)
  list(APPEND _copied ${OMPL_MCOA_PYTHON_PACKAGE}/${f})
endforeach()
add_custom_target(ompl_mcoa_python_package ALL DEPENDS ${_copied})
add_dependencies(ompl_mcoa_python ompl_mcoa_python_package)

install(TARGETS ompl_mcoa_python LIBRARY DESTINATION ${OMPL_MCOA_PYTHON_INSTALL_DIR}/ompl_mcoa COMPONENT python)
install(FILES ${_copied} DESTINATION ${OMPL_MCOA_PYTHON_INSTALL_DIR}/ompl_mcoa COMPONENT python)

if(OMPL_MCOA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
