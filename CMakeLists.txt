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

add_compile_options(-Wall -Wextra -Wpedantic)
if(GAITLAB_WERROR)
  add_compile_options(-Werror)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
# MuJoCo 2.2.2 for the 3D walkers: found by library and header, because Debian's CMake config
# for it also demands OpenGL and qhull development files that gaitlab does not use. NLopt and
# pagmo for policy search, OpenMPI for evaluation across machines.
find_library(GAITLAB_MUJOCO_LIBRARY mujoco REQUIRED)
find_path(GAITLAB_MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
add_library(mujoco::mujoco UNKNOWN IMPORTED)
set_target_properties(mujoco::mujoco PROPERTIES IMPORTED_LOCATION ${GAITLAB_MUJOCO_LIBRARY}
                                                INTERFACE_INCLUDE_DIRECTORIES ${GAITLAB_MUJOCO_INCLUDE_DIR})
find_package(NLopt 2.7 REQUIRED)
find_package(Pagmo 2.18 REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)

# The version recorded in every run's output: the project version plus the git commit.
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE GAITLAB_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT GAITLAB_GIT_DESCRIBE)
  set(GAITLAB_GIT_DESCRIBE "unknown")
endif()
configure_file(include/gaitlab/version.h.in ${CMAKE_BINARY_DIR}/generated/gaitlab/version.h @ONLY)

# The library: every source under src/, one concept per file.
file(GLOB_RECURSE GAITLAB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cc)
add_library(gaitlab_lib STATIC ${GAITLAB_SOURCES})
set_target_properties(gaitlab_lib PROPERTIES OUTPUT_NAME gaitlab)
target_include_directories(gaitlab_lib PUBLIC ${CMAKE_SOURCE_DIR}/include
                                              ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(gaitlab_lib PUBLIC Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json
                                         tomlplusplus::tomlplusplus mujoco::mujoco
                                         NLopt::nlopt Pagmo::pagmo MPI::MPI_CXX)
target_compile_definitions(gaitlab_lib PUBLIC
  GAITLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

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
target_link_libraries(gaitlab PRIVATE gaitlab_lib CLI11::CLI11)

if(GAITLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GAITLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
