cmake_minimum_required(VERSION 3.22)
project(gaitlab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GAITLAB_BUILD_TESTS "Build the test suite" ON)
option(GAITLAB_BUILD_BENCH "Build the benchmarks" ON)
option(GAITLAB_WERROR "Treat warnings as errors" OFF)
# The Python package (python/): on by default when pybind11, Python 3's headers and numpy are
# found for Debian's /usr/bin/python3 (not whatever python3 is first on PATH).
option(GAITLAB_PYTHON "Build the Python package gaitlab (pybind11)" ON)

# The fuzz build (bench/fuzz/run, in its own build folder): clang, every object instrumented
# for libFuzzer's coverage and checked by ASan and UBSan (undefined behaviour aborts).
option(GAITLAB_FUZZ "Build the libFuzzer targets of bench/fuzz (clang; sanitizes the build)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(GAITLAB_WERROR)
  add_compile_options(-Werror)
endif()
if(GAITLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GAITLAB_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++), not "
                        "${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# Sanitizers for every target, e.g. -DGAITLAB_SANITIZE=address,undefined (scripts/sanitize):
# any report aborts the process, so a test that triggers one fails.
set(GAITLAB_SANITIZE "" CACHE STRING "Sanitizers to build with (-fsanitize=...), empty for none")
if(GAITLAB_SANITIZE)
  # -O1 and no flatten (sim/flatten.h): instrumenting -O3's flattened steps takes GCC tens of
  # minutes per file.
  add_compile_options(-fsanitize=${GAITLAB_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g -O1)
  add_compile_definitions(GAITLAB_NO_FLATTEN)
  # Under ASan, Eigen stops trusting malloc's 16-byte alignment and frees its dynamic
  # matrices by its own aligned scheme, while the uninstrumented libpagmo allocates the same
  # matrices (pagmo::cmaes's members) with plain malloc: destroying one here read outside
  # the block (a heap-buffer-overflow in every CMA-ES run). ASan's malloc is 16-byte aligned
  # on x86-64 (checked), so the sanitized build keeps Debian's libraries' allocation.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_link_options(-fsanitize=${GAITLAB_SANITIZE})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
# MuJoCo 2.2.2 for the 3D walkers: found by library and header, because Debian's CMake config
# for it also demands OpenGL and qhull development files that gaitlab does not use. pagmo
# for policy search, OpenMPI for evaluation across machines; NLopt only for the tests, whose
# Nelder–Mead the simplex is checked against (optimization/nelder_mead.h).
find_library(GAITLAB_MUJOCO_LIBRARY mujoco REQUIRED)
find_path(GAITLAB_MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
add_library(mujoco::mujoco UNKNOWN IMPORTED)
set_target_properties(mujoco::mujoco PROPERTIES IMPORTED_LOCATION ${GAITLAB_MUJOCO_LIBRARY}
                                                INTERFACE_INCLUDE_DIRECTORIES ${GAITLAB_MUJOCO_INCLUDE_DIR})
find_package(NLopt 2.7 REQUIRED)
find_package(Pagmo 2.18 REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)
# LCM (Debian liblcm-dev, liblcm-bin): the hardware bridge's middleware. No CMake package is
# shipped, so the library and lcm-gen are found directly.
find_library(LCM_LIBRARY lcm REQUIRED)
find_path(LCM_INCLUDE_DIR lcm/lcm-cpp.hpp REQUIRED)
find_program(LCM_GEN lcm-gen REQUIRED)
add_library(lcm::lcm UNKNOWN IMPORTED)
set_target_properties(lcm::lcm PROPERTIES IMPORTED_LOCATION ${LCM_LIBRARY}
                                          INTERFACE_INCLUDE_DIRECTORIES ${LCM_INCLUDE_DIR})
if(GAITLAB_PYTHON)
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYTHON_EXECUTABLE ${Python_EXECUTABLE})  # for pybind11's own lookup
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module NumPy)
  if(Python_FOUND AND Python_Development.Module_FOUND AND Python_NumPy_FOUND)
    find_package(pybind11 2.10 CONFIG)
  endif()
  if(NOT pybind11_FOUND)
    message(STATUS "GAITLAB_PYTHON off: needs pybind11 (pybind11-dev), python3-dev and numpy "
                   "for ${Python_EXECUTABLE} (scripts/install-deps installs them)")
    set(GAITLAB_PYTHON OFF)
  endif()
endif()
# Whether the module is built (scripts/setup reads it from the cache).
set(GAITLAB_PYTHON_ENABLED ${GAITLAB_PYTHON} CACHE INTERNAL "The Python module is built")

# The version recorded in every run's output: the project version plus the git commit, written
# at build time (cmake/write_version.cmake), so it names the commit built.
set(GAITLAB_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/gaitlab/version.h)
add_custom_target(gaitlab_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${GAITLAB_VERSION_HEADER}
          -DPROJECT_VERSION=${PROJECT_VERSION} -DCOMPILER_ID=${CMAKE_CXX_COMPILER_ID}
          -DCOMPILER_VERSION=${CMAKE_CXX_COMPILER_VERSION} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          -P ${CMAKE_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${GAITLAB_VERSION_HEADER}
  COMMENT "Recording the git commit in version.h"
  VERBATIM)

# The library, in layers; the link interface is the layering rule. Each layer is an object
# library compiled once (position-independent: a Python extension will link core), packed into
# a static library for the program, tests and benchmarks, and into a shared "link check"
# library linked with --no-undefined against only the layer's declared dependencies, so that a
# layer calling into a layer it does not depend on fails to link. cmake/check_layers.cmake
# (a test) checks the same rule on #include lines.
#   gaitlab_core          sim, analysis, control, util, parallel_for.h and the analytic models
#                         (every folder of models/ but toddler/): Eigen and threads only
#   gaitlab_io            io/, and the readers and writers of a model folder (files named
#                         *config.* or *outputs.*): core, toml++, nlohmann_json
#   gaitlab_mujoco        mujoco/ and models/toddler/: core, io, MuJoCo
#   gaitlab_optimization  optimization/ and parallel/mpi: core, io, pagmo, MPI
#   gaitlab_experiments   experiments/: all of the above
#   gaitlab_report        report/: experiments
#   gaitlab_bridge        bridge/: the LCM hardware bridge: mujoco, io, core, LCM
add_library(gaitlab_headers INTERFACE)
add_dependencies(gaitlab_headers gaitlab_version)
target_include_directories(gaitlab_headers INTERFACE ${CMAKE_SOURCE_DIR}/include
                                                     ${CMAKE_BINARY_DIR}/generated)
# Experiments find their TOML files, figure package (python/gaitlab/plot) and data in the source tree.
add_library(gaitlab_source_dir INTERFACE)
target_compile_definitions(gaitlab_source_dir INTERFACE GAITLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# gaitlab_layer(<name> SOURCES <files...> DEPENDS <targets...>): the object library
# <name>_objects, the static library <name> and the shared link check <name>_linkcheck.
function(gaitlab_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(${name}_objects OBJECT ${L_SOURCES})
  target_link_libraries(${name}_objects PUBLIC gaitlab_headers ${L_DEPENDS})
  add_library(${name} STATIC $<TARGET_OBJECTS:${name}_objects>)
  target_link_libraries(${name} PUBLIC gaitlab_headers ${L_DEPENDS})
  add_library(${name}_linkcheck SHARED $<TARGET_OBJECTS:${name}_objects>)
  target_link_libraries(${name}_linkcheck PRIVATE ${L_DEPENDS})
  target_link_options(${name}_linkcheck PRIVATE LINKER:--no-undefined)
  set_target_properties(${name}_objects ${name} ${name}_linkcheck PROPERTIES
                        POSITION_INDEPENDENT_CODE ON)
endfunction()

# The readers and writers that live in a model folder belong to the io layer.
set(GAITLAB_MODEL_IO_REGEX "/src/models/[a-z_]+/[a-z_]*(config|outputs)\\.cc$")
file(GLOB_RECURSE GAITLAB_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/src/sim/*.cc ${CMAKE_SOURCE_DIR}/src/analysis/*.cc
     ${CMAKE_SOURCE_DIR}/src/control/*.cc ${CMAKE_SOURCE_DIR}/src/util/*.cc
     ${CMAKE_SOURCE_DIR}/src/models/*.cc)
list(FILTER GAITLAB_CORE_SOURCES EXCLUDE REGEX "/src/models/toddler/")
set(GAITLAB_MODEL_IO_SOURCES ${GAITLAB_CORE_SOURCES})
list(FILTER GAITLAB_CORE_SOURCES EXCLUDE REGEX "${GAITLAB_MODEL_IO_REGEX}")
list(FILTER GAITLAB_MODEL_IO_SOURCES INCLUDE REGEX "${GAITLAB_MODEL_IO_REGEX}")
file(GLOB_RECURSE GAITLAB_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/io/*.cc)
file(GLOB_RECURSE GAITLAB_MUJOCO_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/mujoco/*.cc
     ${CMAKE_SOURCE_DIR}/src/models/toddler/*.cc)
file(GLOB_RECURSE GAITLAB_OPTIMIZATION_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/src/optimization/*.cc ${CMAKE_SOURCE_DIR}/src/parallel/*.cc)
file(GLOB_RECURSE GAITLAB_EXPERIMENTS_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/src/experiments/*.cc)
file(GLOB_RECURSE GAITLAB_BRIDGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/bridge/*.cc)
file(GLOB_RECURSE GAITLAB_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/report/*.cc)

# The hopper network's AVX2/FMA build (include/gaitlab/models/hopper/network_kernel.h): one file
# compiled for AVX2, called only where the CPU has it (a run-time check), on x86-64 only.
set(GAITLAB_NETWORK_AVX2_SOURCE ${CMAKE_SOURCE_DIR}/src/models/hopper/network_kernel_avx2.cc)
list(REMOVE_ITEM GAITLAB_CORE_SOURCES ${GAITLAB_NETWORK_AVX2_SOURCE})
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  list(APPEND GAITLAB_CORE_SOURCES ${GAITLAB_NETWORK_AVX2_SOURCE})
  set_source_files_properties(${GAITLAB_NETWORK_AVX2_SOURCE} PROPERTIES COMPILE_OPTIONS
                              "-mavx2;-mfma")
  set_source_files_properties(${CMAKE_SOURCE_DIR}/src/models/hopper/network_kernel.cc
                              PROPERTIES COMPILE_DEFINITIONS GAITLAB_NETWORK_AVX2)
endif()
gaitlab_layer(gaitlab_core SOURCES ${GAITLAB_CORE_SOURCES}
              DEPENDS Eigen3::Eigen Threads::Threads)
gaitlab_layer(gaitlab_io SOURCES ${GAITLAB_IO_SOURCES} ${GAITLAB_MODEL_IO_SOURCES}
              DEPENDS gaitlab_core nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
gaitlab_layer(gaitlab_mujoco SOURCES ${GAITLAB_MUJOCO_SOURCES}
              DEPENDS gaitlab_io gaitlab_core mujoco::mujoco)
gaitlab_layer(gaitlab_optimization SOURCES ${GAITLAB_OPTIMIZATION_SOURCES}
              DEPENDS gaitlab_io gaitlab_core Pagmo::pagmo MPI::MPI_CXX)
# The bridge's message types, generated from lcm/*.lcm into <build>/generated/gaitlab_lcm/.
file(GLOB GAITLAB_LCM_TYPES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lcm/*.lcm)
set(GAITLAB_LCM_HEADERS "")
foreach(type IN LISTS GAITLAB_LCM_TYPES)
  get_filename_component(stem ${type} NAME_WE)
  list(APPEND GAITLAB_LCM_HEADERS ${CMAKE_BINARY_DIR}/generated/gaitlab_lcm/${stem}.hpp)
endforeach()
add_custom_command(OUTPUT ${GAITLAB_LCM_HEADERS}
                   COMMAND ${LCM_GEN} -x --cpp-hpath ${CMAKE_BINARY_DIR}/generated
                           ${GAITLAB_LCM_TYPES}
                   DEPENDS ${GAITLAB_LCM_TYPES}
                   COMMENT "Generating the LCM message types (lcm-gen)"
                   VERBATIM)
add_custom_target(gaitlab_lcm_types DEPENDS ${GAITLAB_LCM_HEADERS})
gaitlab_layer(gaitlab_bridge SOURCES ${GAITLAB_BRIDGE_SOURCES}
              DEPENDS gaitlab_mujoco gaitlab_io gaitlab_core lcm::lcm)
add_dependencies(gaitlab_bridge_objects gaitlab_lcm_types)
if(GAITLAB_SANITIZE MATCHES "undefined|vptr" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 miscompiles -fsanitize=vptr's check of a call through a pointer to member function
  # with arguments, the form of LCM's subscription callback (lcm-cpp-impl.hpp): the check reads
  # a wrong address, reports "member access within null pointer" or crashes. cmake/gcc12_vptr_pmf.cc
  # reproduces it without LCM; clang and GCC without vptr run it clean.
  set_source_files_properties(src/bridge/learner_node.cc src/bridge/remote_controller.cc
                              PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
gaitlab_layer(gaitlab_experiments SOURCES ${GAITLAB_EXPERIMENTS_SOURCES}
              DEPENDS gaitlab_optimization gaitlab_mujoco gaitlab_io gaitlab_core
                      gaitlab_source_dir)
gaitlab_layer(gaitlab_report SOURCES ${GAITLAB_REPORT_SOURCES}
              DEPENDS gaitlab_experiments gaitlab_io gaitlab_core)

# The walker viewer: three.js (pinned in viewer/package-lock.json) and viewer/src/main.js
# bundled by esbuild into one script that `gaitlab animate` and the report inline into pages.
# It lives at run time in <build>/viewer/viewer.js (beside the executable; see io/viewer.h).
set(GAITLAB_VIEWER_JS ${CMAKE_BINARY_DIR}/viewer/viewer.js)
# Without npm (or without the registry), scripts/build-viewer falls back to the committed
# viewer/prebuilt/viewer.js, built from the same lock file.
add_custom_command(
  OUTPUT ${GAITLAB_VIEWER_JS}
  COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/build-viewer ${GAITLAB_VIEWER_JS}
  DEPENDS ${CMAKE_SOURCE_DIR}/viewer/src/main.js ${CMAKE_SOURCE_DIR}/viewer/package.json
          ${CMAKE_SOURCE_DIR}/viewer/package-lock.json ${CMAKE_SOURCE_DIR}/scripts/build-viewer
          ${CMAKE_SOURCE_DIR}/viewer/prebuilt/viewer.js
  COMMENT "Bundling the walker viewer (three.js, esbuild)"
  VERBATIM)
add_custom_target(gaitlab_viewer ALL DEPENDS ${GAITLAB_VIEWER_JS})
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/io/viewer.cc PROPERTIES COMPILE_DEFINITIONS
                            GAITLAB_VIEWER_BUNDLE="${GAITLAB_VIEWER_JS}")

# The program.
file(GLOB GAITLAB_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*.cc)
add_executable(gaitlab ${GAITLAB_APP_SOURCES})
target_link_libraries(gaitlab PRIVATE gaitlab_report gaitlab_experiments gaitlab_bridge
                                      CLI11::CLI11)

if(GAITLAB_PYTHON)
  add_subdirectory(python)
endif()
if(GAITLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GAITLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(GAITLAB_FUZZ)
  add_subdirectory(bench/fuzz)
endif()
