# The layering rule of CMakeLists.txt checked on #include lines: a file of a layer may include
# only its own layer and the layers beneath it. Run by CTest (layering.includes) as
#   cmake -DGAITLAB_SOURCE_DIR=<source dir> -P cmake/check_layers.cmake
# and fails listing every offending line.
#
# A file's layer comes from its path under include/gaitlab/ or src/ (the first matching rule):
#   models/toddler/, mujoco/ (Toddler's readers too: its model is MuJoCo's)   mujoco
#   models/<system>/*config.* and *outputs.* (a model's readers and writers)  io
#   optimization/, parallel/mpi                                               optimization
#   sim/, analysis/, control/, util/, parallel/, models/                      core
#   io/                                                                       io
#   experiments/                                                              experiments
#   report/                                                                   report
#   bridge/                                                                   bridge
#   python/ (the binding helpers, include/gaitlab/python/bind.h)              python
cmake_minimum_required(VERSION 3.22)
if(NOT GAITLAB_SOURCE_DIR)
  message(FATAL_ERROR "set -DGAITLAB_SOURCE_DIR=<the gaitlab source tree>")
endif()

set(model_io "models/[a-z_]+/[a-z_]*(config|outputs)\\.(h|cc)$")

function(layer_of path out)
  if(path MATCHES "^(models/toddler|mujoco)/")
    set(layer mujoco)
  elseif(path MATCHES "^${model_io}")
    set(layer io)
  elseif(path MATCHES "^(optimization/|parallel/mpi)")
    set(layer optimization)
  elseif(path MATCHES "^(sim|analysis|control|util|parallel|models)/")
    set(layer core)
  elseif(path MATCHES "^io/")
    set(layer io)
  elseif(path MATCHES "^experiments/")
    set(layer experiments)
  elseif(path MATCHES "^report/")
    set(layer report)
  elseif(path MATCHES "^bridge/")
    set(layer bridge)
  elseif(path MATCHES "^python/")
    set(layer python)
  else()
    set(layer unknown)
  endif()
  set(${out} ${layer} PARENT_SCOPE)
endfunction()

# The layers each layer may include (itself and those beneath it), and the third-party
# headers that belong to a layer (a core file including <toml++/...> is as wrong as one
# including "gaitlab/io/...").
set(allowed_core core)
set(allowed_io core io)
set(allowed_mujoco core io mujoco)
set(allowed_optimization core io optimization)
set(allowed_experiments core io mujoco optimization experiments)
set(allowed_report core io mujoco optimization experiments report)
set(allowed_bridge core io mujoco bridge)
set(allowed_python core io mujoco python)
set(external_io "toml\\+\\+/|nlohmann/")
set(external_mujoco "mujoco/")
set(external_optimization "nlopt|pagmo/|mpi\\.h")
set(external_bridge "lcm/|gaitlab_lcm/")

set(violations "")
file(GLOB_RECURSE files RELATIVE ${GAITLAB_SOURCE_DIR}
     ${GAITLAB_SOURCE_DIR}/include/gaitlab/*.h ${GAITLAB_SOURCE_DIR}/src/*.h
     ${GAITLAB_SOURCE_DIR}/src/*.cc)
foreach(file IN LISTS files)
  string(REGEX REPLACE "^(include/gaitlab|src)/" "" path "${file}")
  layer_of("${path}" layer)
  if(layer STREQUAL "unknown")
    if(NOT path MATCHES "^version\\.h")
      list(APPEND violations "${file}: in no layer (add a rule to cmake/check_layers.cmake)")
    endif()
    continue()
  endif()
  file(STRINGS ${GAITLAB_SOURCE_DIR}/${file} lines REGEX "^[ \t]*#[ \t]*include")
  foreach(line IN LISTS lines)
    if(line MATCHES "#[ \t]*include[ \t]*\"gaitlab/([^\"]+)\"")
      set(target "${CMAKE_MATCH_1}")
      if(target STREQUAL "version.h")
        set(target_layer experiments)
      else()
        layer_of("${target}" target_layer)
      endif()
      if(NOT target_layer IN_LIST allowed_${layer})
        list(APPEND violations
             "${file} (${layer}) includes \"gaitlab/${target}\" (${target_layer})")
      endif()
    elseif(line MATCHES "#[ \t]*include[ \t]*<([^>]+)>")
      set(header "${CMAKE_MATCH_1}")
      foreach(owner io mujoco optimization bridge)
        if(header MATCHES "^(${external_${owner}})" AND NOT owner IN_LIST allowed_${layer})
          list(APPEND violations "${file} (${layer}) includes <${header}> (${owner})")
        endif()
      endforeach()
    endif()
  endforeach()
endforeach()

if(violations)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "Layering violations:\n  ${text}")
endif()
list(LENGTH files count)
message(STATUS "Layering: ${count} files, no violations")
