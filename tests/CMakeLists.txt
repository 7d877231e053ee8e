find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable for the whole suite; tests/ mirrors src/.
file(GLOB_RECURSE GAITLAB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(gaitlab_tests ${GAITLAB_TEST_SOURCES})
target_link_libraries(gaitlab_tests PRIVATE gaitlab_report gaitlab_experiments gaitlab_bridge GTest::gtest
                                            GTest::gtest_main)
target_compile_definitions(gaitlab_tests PRIVATE GAITLAB_BINARY="$<TARGET_FILE:gaitlab>"
                           GAITLAB_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/test-screenshots")
add_dependencies(gaitlab_tests gaitlab)
if(TARGET gaitlab_viewer)
  add_dependencies(gaitlab_tests gaitlab_viewer)  # the report and animate tests inline it
endif()
gtest_discover_tests(gaitlab_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600)

# The layering of CMakeLists.txt on #include lines: a lower layer including a higher one fails.
add_test(NAME layering.includes
         COMMAND ${CMAKE_COMMAND} -DGAITLAB_SOURCE_DIR=${CMAKE_SOURCE_DIR} -P
                 ${CMAKE_SOURCE_DIR}/cmake/check_layers.cmake)

# docs/results.md: generated from the stored full run (docs/results/), which must match the
# committed experiment files; the fast experiments are rerun in full and must give its numbers.
add_test(NAME docs.results
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/results-doc --check
                 $<TARGET_FILE:gaitlab>)
set_tests_properties(docs.results PROPERTIES TIMEOUT 600)
