# flutterlab_parallel: the thread pool the engine's loops split on (engine/core/parallel_rows.hpp);
# a library of its own so the engine's flow tests link it without the rest of the server.
file(GLOB parallel_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/parallel/*.cpp)
add_library(flutterlab_parallel STATIC ${parallel_sources})
target_include_directories(flutterlab_parallel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flutterlab_parallel PUBLIC flutterlab_core Threads::Threads PRIVATE flutterlab_warnings)

# flutterlab_server_lib: everything of the executable but main.cpp, so tests link it.
file(GLOB_RECURSE server_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM server_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${parallel_sources})
add_library(flutterlab_server_lib STATIC ${server_sources})
target_include_directories(flutterlab_server_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(flutterlab_server_lib PUBLIC FLUTTERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(flutterlab_server_lib
  PUBLIC flutterlab_engine flutterlab_parallel flutterlab_scaling nlohmann_json::nlohmann_json PkgConfig::HTTPLIB
         SQLite::SQLite3 OpenSSL::Crypto Threads::Threads
  PRIVATE flutterlab_warnings)

add_executable(flutterlab main.cpp)
target_link_libraries(flutterlab PRIVATE flutterlab_server_lib flutterlab_warnings)

# Numbered SQL migrations (store/migrations/NNN_name.sql), embedded into the binary in order.
file(GLOB migration_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/store/migrations/*.sql)
list(SORT migration_files)
set(embedded_migrations "")
foreach(file ${migration_files})
  get_filename_component(name ${file} NAME)
  file(READ ${file} sql)
  string(APPEND embedded_migrations "  {\"${name}\", R\"flutterlab_sql(${sql})flutterlab_sql\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/server/store/migrations_embedded.inc
     CONTENT "${embedded_migrations}" @ONLY)
target_include_directories(flutterlab_server_lib PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The OpenAPI contract, embedded so GET /v1/openapi.yaml answers without the source tree.
set(openapi_file ${PROJECT_SOURCE_DIR}/api_spec/openapi.yaml)
file(READ ${openapi_file} openapi_text)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${openapi_file})
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/server/http/openapi_embedded.inc
     CONTENT "R\"flutterlab_yaml(@openapi_text@)flutterlab_yaml\"\n" @ONLY)
