# Writes the build identification header (include/gaitlab/version.h.in) at build time, so the
# commit recorded in every run's output is the one built, not the one configured. Run by the
# gaitlab_version target as
#   cmake -DSOURCE_DIR=<src> -DOUTPUT=<header> -DPROJECT_VERSION=... -DCOMPILER=...
#         -DBUILD_TYPE=... -P cmake/write_version.cmake
# configure_file rewrites the header only when its text changes, so an unchanged commit
# rebuilds nothing.
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE GAITLAB_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT GAITLAB_GIT_DESCRIBE)
  set(GAITLAB_GIT_DESCRIBE "unknown")
endif()
set(CMAKE_CXX_COMPILER_ID "${COMPILER_ID}")
set(CMAKE_CXX_COMPILER_VERSION "${COMPILER_VERSION}")
set(CMAKE_BUILD_TYPE "${BUILD_TYPE}")
configure_file(${SOURCE_DIR}/include/gaitlab/version.h.in ${OUTPUT} @ONLY)
