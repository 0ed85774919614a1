# Finds OMPL (1.5 or newer; tested: Debian's 1.5.2 and 2.0.2 built from source) and wraps it in
# the INTERFACE target ompl_mcoa_ompl, the one name the project's targets link.
#
# Another OMPL than the system's: configure with -DCMAKE_PREFIX_PATH=<its install prefix> (or
# -Dompl_DIR=<prefix>/share/ompl/cmake). OMPL 1.7 and newer export the target ompl::ompl, which
# carries its include directories and dependencies; it is used when it exists. Older releases
# (1.5, 1.6) only set OMPL_INCLUDE_DIRS / OMPL_LIBRARIES, which are wrapped instead. Either way
# OMPL's headers are SYSTEM includes, so that our -Wall -Wextra -Wpedantic reports our code.
#
# Sets OMPL_MCOA_OMPL_VERSION and OMPL_MCOA_OMPL_LIBRARY (the shared library linked, for the
# configure summary and the tests that check which OMPL a binary uses).

# No version in find_package: OMPL's version files accept only the same major version, and this
# project supports several.
find_package(ompl REQUIRED)
if(NOT OMPL_VERSION AND ompl_VERSION)
  set(OMPL_VERSION "${ompl_VERSION}")
endif()
if(OMPL_VERSION VERSION_LESS 1.5)
  message(FATAL_ERROR "OMPL ${OMPL_VERSION} found in ${ompl_DIR}; ompl-mcoa needs OMPL 1.5 or newer "
                      "(tested: 1.5.2 and 2.0.2). Point -DCMAKE_PREFIX_PATH at a newer OMPL's prefix.")
endif()
set(OMPL_MCOA_OMPL_VERSION "${OMPL_VERSION}")

add_library(ompl_mcoa_ompl INTERFACE)
if(TARGET ompl::ompl)
  target_link_libraries(ompl_mcoa_ompl INTERFACE ompl::ompl)
  # The library file, for the summary: IMPORTED_LOCATION or that of its first configuration.
  get_target_property(OMPL_MCOA_OMPL_LIBRARY ompl::ompl IMPORTED_LOCATION)
  get_target_property(_cfgs ompl::ompl IMPORTED_CONFIGURATIONS)
  if(NOT OMPL_MCOA_OMPL_LIBRARY AND _cfgs)
    list(GET _cfgs 0 _cfg)
    get_target_property(OMPL_MCOA_OMPL_LIBRARY ompl::ompl IMPORTED_LOCATION_${_cfg})
  endif()
  set(_ompl_mcoa_ompl_how "exported target ompl::ompl")
else()
  target_include_directories(ompl_mcoa_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  # Bookworm's omplConfig.cmake lists libboost_filesystem.so and libboost_system.so, dev links
  # that libompl-dev does not pull in (libompl.so already depends on the versioned Boost
  # libraries): drop listed absolute paths that do not exist instead of failing every link.
  set(_ompl_mcoa_ompl_libs "")
  foreach(_lib IN LISTS OMPL_LIBRARIES)
    if(IS_ABSOLUTE "${_lib}" AND NOT EXISTS "${_lib}")
      continue()
    endif()
    list(APPEND _ompl_mcoa_ompl_libs "${_lib}")
  endforeach()
  target_link_libraries(ompl_mcoa_ompl INTERFACE ${_ompl_mcoa_ompl_libs})
  list(GET _ompl_mcoa_ompl_libs 0 OMPL_MCOA_OMPL_LIBRARY)
  set(_ompl_mcoa_ompl_how "OMPL_INCLUDE_DIRS / OMPL_LIBRARIES")
endif()
set_target_properties(ompl_mcoa_ompl PROPERTIES EXPORT_NAME ompl)
if(OMPL_MCOA_OMPL_LIBRARY AND IS_ABSOLUTE "${OMPL_MCOA_OMPL_LIBRARY}")
  get_filename_component(OMPL_MCOA_OMPL_LIBRARY "${OMPL_MCOA_OMPL_LIBRARY}" REALPATH)
endif()
message(STATUS "OMPL ${OMPL_VERSION} from ${ompl_DIR} via ${_ompl_mcoa_ompl_how}: ${OMPL_MCOA_OMPL_LIBRARY}")

# An OMPL outside the linker's default directories must also be found by the installed programs
# (the build tree's binaries get an RPATH to it from CMake anyway).
if(NOT DEFINED CMAKE_INSTALL_RPATH_USE_LINK_PATH)
  set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)
endif()
