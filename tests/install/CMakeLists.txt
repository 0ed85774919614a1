# Installs the built project into a scratch prefix, then configures, builds and runs a tiny
# consumer project that does find_package(ompl_mcoa) and links ompl_mcoa::ompl_mcoa.
add_test(NAME install.consumer_project
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
    -DCONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DCONSUMER_BUILD=${CMAKE_CURRENT_BINARY_DIR}/consumer-build
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install.consumer_project PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
