# Writes the engine version header (engine/core/version.hpp.in): the project version and the git
# commit of SOURCE_DIR. Run at configure and again at every build (engine/CMakeLists.txt), so a
# build after new commits carries them; the file is rewritten only when its text changes, so an
# unchanged commit recompiles nothing.
#   cmake -DSOURCE_DIR=... -DPROJECT_VERSION=... -DIN=version.hpp.in -DOUT=version.hpp -P engine_version.cmake
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE FLUTTERLAB_GIT_SHA
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT FLUTTERLAB_GIT_SHA)
  set(FLUTTERLAB_GIT_SHA "unknown")
endif()
set(FLUTTERLAB_ENGINE_VERSION "${PROJECT_VERSION}+${FLUTTERLAB_GIT_SHA}")
configure_file(${IN} ${OUT} @ONLY)
