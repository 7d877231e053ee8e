find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable for the whole suite; tests/ mirrors src/.
file(GLOB_RECURSE GAITLAB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
# The fuzz targets' bodies (bench/fuzz/targets.cc), for the replay of their corpora.
add_executable(gaitlab_tests ${GAITLAB_TEST_SOURCES} ${CMAKE_SOURCE_DIR}/bench/fuzz/targets.cc
                             ${CMAKE_SOURCE_DIR}/bench/fuzz/io_targets.cc)
target_include_directories(gaitlab_tests PRIVATE ${CMAKE_SOURCE_DIR}/bench)
target_link_libraries(gaitlab_tests PRIVATE gaitlab_report gaitlab_experiments gaitlab_bridge GTest::gtest
                                            GTest::gtest_main NLopt::nlopt)
target_compile_definitions(gaitlab_tests PRIVATE GAITLAB_BINARY="$<TARGET_FILE:gaitlab>"
                           GAITLAB_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/test-screenshots"
                           GAITLAB_FUZZ_CORPUS_DIR="${CMAKE_SOURCE_DIR}/bench/fuzz/corpus")
add_dependencies(gaitlab_tests gaitlab)
if(TARGET gaitlab_viewer)
  add_dependencies(gaitlab_tests gaitlab_viewer)  # the report and animate tests inline it
endif()
gtest_discover_tests(gaitlab_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600)
if(GAITLAB_SANITIZE)
  # Instrumented, GCC 12's -Wmaybe-uninitialized misfires inside <regex> (the std::function of
  # its NFA states), which the report tests use.
  set_source_files_properties(report/browser_test.cc report/report_test.cc PROPERTIES
                              COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()

# Under sanitizers (scripts/sanitize), the tests of the layers below MuJoCo and the optimizers
# (the simulator, analysis, control, the analytic models and the readers of gaitlab_core and
# gaitlab_io) also form one small executable, quick to build and run sanitized; the whole
# suite is gaitlab_tests as usual.
if(GAITLAB_SANITIZE)
  set(GAITLAB_SANITIZED_DIRS sim analysis control util parallel io models)
  set(GAITLAB_SANITIZED_SOURCES "")
  foreach(dir ${GAITLAB_SANITIZED_DIRS})
    file(GLOB_RECURSE found CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cc)
    list(APPEND GAITLAB_SANITIZED_SOURCES ${found})
  endforeach()
  list(FILTER GAITLAB_SANITIZED_SOURCES EXCLUDE REGEX "/tests/models/toddler/")
  add_executable(gaitlab_sanitized_tests ${GAITLAB_SANITIZED_SOURCES})
  target_link_libraries(gaitlab_sanitized_tests PRIVATE gaitlab_io gaitlab_core gaitlab_source_dir
                                                        GTest::gtest GTest::gtest_main)
  # test_support.h names the program; none of these tests runs it.
  target_compile_definitions(gaitlab_sanitized_tests PRIVATE GAITLAB_BINARY="$<TARGET_FILE:gaitlab>")
  if(TARGET gaitlab_viewer)
    add_dependencies(gaitlab_sanitized_tests gaitlab_viewer)  # the viewer tests read it
  endif()
  gtest_discover_tests(gaitlab_sanitized_tests TEST_PREFIX "sanitized." WORKING_DIRECTORY
                       ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

  # CI's sanitized tier (scripts/sanitize --ci): the tests of the io layer, where hostile input
  # arrives (configuration text, run folders and their atomic writes, animation.json, STL, the
  # viewer's pages), of util and parallel, and the replay of the io readers' fuzz corpora. It
  # compiles the io layer's sources itself, so that neither the models nor anything above
  # gaitlab_io is built: a few CPU-minutes, where the tier above takes 27.
  set(GAITLAB_SANITIZED_CI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/io_corpus_replay_test.cc
                                   ${CMAKE_SOURCE_DIR}/bench/fuzz/io_targets.cc ${GAITLAB_IO_SOURCES}
                                   ${CMAKE_SOURCE_DIR}/src/sim/status.cc)
  foreach(dir io util parallel sim)
    file(GLOB found CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cc)
    list(APPEND GAITLAB_SANITIZED_CI_SOURCES ${found})
  endforeach()
  file(GLOB found CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/util/*.cc)
  list(APPEND GAITLAB_SANITIZED_CI_SOURCES ${found})
  add_executable(gaitlab_sanitized_ci_tests ${GAITLAB_SANITIZED_CI_SOURCES})
  target_include_directories(gaitlab_sanitized_ci_tests PRIVATE ${CMAKE_SOURCE_DIR}/bench)
  target_link_libraries(gaitlab_sanitized_ci_tests PRIVATE gaitlab_headers gaitlab_source_dir
                        Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json
                        tomlplusplus::tomlplusplus GTest::gtest GTest::gtest_main)
  target_compile_definitions(gaitlab_sanitized_ci_tests PRIVATE GAITLAB_BINARY="$<TARGET_FILE:gaitlab>"
                             GAITLAB_VIEWER_BUNDLE="${GAITLAB_VIEWER_JS}"
                             GAITLAB_FUZZ_CORPUS_DIR="${CMAKE_SOURCE_DIR}/bench/fuzz/corpus")
  if(TARGET gaitlab_viewer)
    add_dependencies(gaitlab_sanitized_ci_tests gaitlab_viewer)  # the viewer tests read it
  endif()
  gtest_discover_tests(gaitlab_sanitized_ci_tests TEST_PREFIX "sanitized_ci." WORKING_DIRECTORY
                       ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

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
# The same reruns with glibc's libm choosing its baseline code paths, as on a CPU without FMA
# and AVX2 (README, "What is reproducible"): every number within 1% (or 1e-9, for residuals)
# of the stored run's, but fig5-2's contact-rich passive cycle, which moves by up to 7%.
add_test(NAME docs.results.baseline_libm
         COMMAND ${CMAKE_COMMAND} -E env GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,-AVX512F
                 /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/results-doc --check
                 $<TARGET_FILE:gaitlab> --rtol 1e-2 --atol 1e-9 --skip fig5-2)
set_tests_properties(docs.results.baseline_libm PROPERTIES TIMEOUT 600)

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
