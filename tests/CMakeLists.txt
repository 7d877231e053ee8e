find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable for the whole suite; tests/ mirrors src/.
file(GLOB_RECURSE GAITLAB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
# The fuzz targets' bodies (bench/fuzz/targets.cc), for the replay of their corpora.
add_executable(gaitlab_tests ${GAITLAB_TEST_SOURCES} ${CMAKE_SOURCE_DIR}/bench/fuzz/targets.cc)
target_include_directories(gaitlab_tests PRIVATE ${CMAKE_SOURCE_DIR}/bench)
target_link_libraries(gaitlab_tests PRIVATE gaitlab_report gaitlab_experiments gaitlab_bridge GTest::gtest
                                            GTest::gtest_main)
target_compile_definitions(gaitlab_tests PRIVATE GAITLAB_BINARY="$<TARGET_FILE:gaitlab>"
                           GAITLAB_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/test-screenshots"
                           GAITLAB_FUZZ_CORPUS_DIR="${CMAKE_SOURCE_DIR}/bench/fuzz/corpus")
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

# The Python suite (tests/python/): one CTest test per file, run by the interpreter the module
# was built for, with the package assembled in <build>/python. A file whose every test needs an
# absent optional package (gymnasium) exits 77 and is reported skipped.
if(GAITLAB_PYTHON)
  file(GLOB GAITLAB_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test_file ${GAITLAB_PYTHON_TESTS})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python.${test_name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(python.${test_name} PROPERTIES
                         ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;GAITLAB_BINARY_DIR=${CMAKE_BINARY_DIR}"
                         SKIP_RETURN_CODE 77 TIMEOUT 900)
  endforeach()
endif()
