# The Python package `gaitlab`: the compiled module gaitlab._gaitlab (pybind11) and the pure
# Python modules beside it. The package is assembled in <build>/python/gaitlab, so that
# PYTHONPATH=<build>/python imports it from the build tree (the tests do), and installed into
# the site directory of Debian's /usr/bin/python3 (component `python`).
file(GLOB GAITLAB_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
# NO_EXTRAS: no link-time optimisation (a serial LTO link of minutes, and its warnings).
pybind11_add_module(_gaitlab NO_EXTRAS ${GAITLAB_PYTHON_SOURCES})
target_link_libraries(_gaitlab PRIVATE gaitlab_mujoco gaitlab_io gaitlab_core)
target_compile_definitions(_gaitlab PRIVATE GAITLAB_PYTHON_VERSION="${PROJECT_VERSION}")
set(GAITLAB_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/gaitlab)
set_target_properties(_gaitlab PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${GAITLAB_PYTHON_PACKAGE_DIR})

# Where Debian's python3 looks for packages installed by hand (/usr/local/lib/python3.X/
# dist-packages): the first of site.getsitepackages() of that interpreter.
if(NOT GAITLAB_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import site; print(site.getsitepackages()[0])"
                  OUTPUT_VARIABLE GAITLAB_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(GAITLAB_PYTHON_INSTALL_DIR ${GAITLAB_PYTHON_SITE} CACHE PATH
      "Where `cmake --install --component python` puts the gaitlab package")
endif()
# The pure-Python files (gaitlab/*.py and the subpackage gaitlab/plot), copied (not linked) so
# that an installed copy is what the tests saw.
file(GLOB GAITLAB_PYTHON_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/gaitlab
     ${CMAKE_CURRENT_SOURCE_DIR}/gaitlab/*.py ${CMAKE_CURRENT_SOURCE_DIR}/gaitlab/plot/*.py)
set(GAITLAB_PYTHON_COPIES)
foreach(name ${GAITLAB_PYTHON_FILES})
  get_filename_component(subdir ${name} DIRECTORY)
  add_custom_command(OUTPUT ${GAITLAB_PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E make_directory ${GAITLAB_PYTHON_PACKAGE_DIR}/${subdir}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different
                             ${CMAKE_CURRENT_SOURCE_DIR}/gaitlab/${name}
                             ${GAITLAB_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gaitlab/${name} VERBATIM)
  list(APPEND GAITLAB_PYTHON_COPIES ${GAITLAB_PYTHON_PACKAGE_DIR}/${name})
  install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/gaitlab/${name}
          DESTINATION ${GAITLAB_PYTHON_INSTALL_DIR}/gaitlab/${subdir} COMPONENT python)
endforeach()
add_custom_target(gaitlab_python_files ALL DEPENDS ${GAITLAB_PYTHON_COPIES})
add_dependencies(_gaitlab gaitlab_python_files)

# The walker viewer's bundle travels with the package (gaitlab.viz finds it there).
if(TARGET gaitlab_viewer)
  add_custom_command(OUTPUT ${GAITLAB_PYTHON_PACKAGE_DIR}/viewer.js
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${GAITLAB_VIEWER_JS}
                             ${GAITLAB_PYTHON_PACKAGE_DIR}/viewer.js
                     DEPENDS ${GAITLAB_VIEWER_JS} VERBATIM)
  add_custom_target(gaitlab_python_viewer ALL DEPENDS ${GAITLAB_PYTHON_PACKAGE_DIR}/viewer.js)
  add_dependencies(gaitlab_python_viewer gaitlab_viewer)
endif()

install(TARGETS _gaitlab LIBRARY DESTINATION ${GAITLAB_PYTHON_INSTALL_DIR}/gaitlab
        COMPONENT python)
install(FILES ${GAITLAB_PYTHON_PACKAGE_DIR}/viewer.js
        DESTINATION ${GAITLAB_PYTHON_INSTALL_DIR}/gaitlab COMPONENT python OPTIONAL)

# The worked example of binding a user's own model (docs/python.md), built with the tests.
if(GAITLAB_BUILD_TESTS)
  pybind11_add_module(gaitlab_example_user_model NO_EXTRAS
                      ${CMAKE_SOURCE_DIR}/examples/python/user_model/damped_oscillator.cc)
  target_link_libraries(gaitlab_example_user_model PRIVATE gaitlab_core)
  set_target_properties(gaitlab_example_user_model PROPERTIES OUTPUT_NAME damped_oscillator
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
endif()
