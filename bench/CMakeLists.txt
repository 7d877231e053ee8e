find_package(benchmark REQUIRED)
find_package(Boost 1.74 REQUIRED)

# Our simulator and analyses against the strong C++ peer (Boost.Odeint) in one binary; the
# scipy peer (peers/scipy_vdp.py) runs beside it from bench/run.
file(GLOB GAITLAB_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/peers/*.cc)
if(GAITLAB_BENCH_SOURCES)
  add_executable(gaitlab_bench ${GAITLAB_BENCH_SOURCES})
  target_include_directories(gaitlab_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(gaitlab_bench PRIVATE GAITLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(gaitlab_bench PRIVATE gaitlab_experiments benchmark::benchmark Boost::boost)
endif()

# The work–precision table of issue 15 (bench/README.md): a program printing a table, not a
# Google Benchmark (so not in the glob above).
add_executable(gaitlab_work_precision ${CMAKE_CURRENT_SOURCE_DIR}/work_precision/work_precision_bench.cc)
target_include_directories(gaitlab_work_precision PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitlab_work_precision PRIVATE gaitlab_core Boost::boost)

# The C++ peer of bench/python/python_overhead.py (core only, beside the Python module).
if(GAITLAB_PYTHON)
  add_executable(gaitlab_python_bench_peer ${CMAKE_CURRENT_SOURCE_DIR}/python/cpp_peer.cc)
  target_link_libraries(gaitlab_python_bench_peer PRIVATE gaitlab_core)
  set_target_properties(gaitlab_python_bench_peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                             ${CMAKE_BINARY_DIR})
endif()
