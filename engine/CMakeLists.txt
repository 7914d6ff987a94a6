# One static library per engine folder; sources are every .cpp of the folder.
# flutterlab_engine_library(<folder> DEPS <targets...>) makes flutterlab_<folder>.
function(flutterlab_engine_library folder)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  set(target flutterlab_${folder})
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${target} PUBLIC ${ARG_DEPS} PRIVATE flutterlab_warnings)
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${target} INTERFACE ${ARG_DEPS})
  endif()
endfunction()

# The engine version header: project version + git commit, written at configure (so it exists for
# the first build) and again at every build, so that a build after new commits stamps them into
# its results and cache keys without a new configure (the file changes only with the commit).
set(version_header ${CMAKE_CURRENT_BINARY_DIR}/generated/engine/core/version.hpp)
set(version_args -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DPROJECT_VERSION=${PROJECT_VERSION}
    -DIN=${CMAKE_CURRENT_SOURCE_DIR}/core/version.hpp.in -DOUT=${version_header}
    -P ${PROJECT_SOURCE_DIR}/cmake/engine_version.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${version_args})
add_custom_target(flutterlab_engine_version COMMAND ${CMAKE_COMMAND} ${version_args}
  BYPRODUCTS ${version_header} COMMENT "Engine version" VERBATIM)

flutterlab_engine_library(core        DEPS Eigen3::Eigen flutterlab_common)
target_include_directories(flutterlab_core PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_dependencies(flutterlab_core flutterlab_engine_version)
flutterlab_engine_library(geometry    DEPS flutterlab_core)
flutterlab_engine_library(mesh        DEPS flutterlab_geometry)
flutterlab_engine_library(flow        DEPS flutterlab_mesh)
flutterlab_engine_library(structure   DEPS flutterlab_core)
flutterlab_engine_library(linear_aero DEPS flutterlab_structure)
flutterlab_engine_library(control     DEPS flutterlab_core)
flutterlab_engine_library(rom         DEPS flutterlab_flow flutterlab_structure)
flutterlab_engine_library(case        DEPS flutterlab_flow flutterlab_structure)
flutterlab_engine_library(simulation  DEPS flutterlab_case flutterlab_flow flutterlab_structure flutterlab_linear_aero
                                           flutterlab_control flutterlab_rom)
flutterlab_engine_library(analysis    DEPS flutterlab_simulation flutterlab_equations)
flutterlab_engine_library(runs        DEPS flutterlab_analysis flutterlab_simulation)

# Everything the server and the tests need of the engine.
add_library(flutterlab_engine INTERFACE)
target_link_libraries(flutterlab_engine INTERFACE flutterlab_runs flutterlab_analysis flutterlab_simulation)
