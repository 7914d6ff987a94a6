# The server: one static library per folder, flutterlab_<folder>, of every .cpp in it, linking
# what it uses and no more (docs/design.md 1 draws the graph). Third-party libraries go through the
# wrappers of the top-level CMakeLists.txt, PRIVATE to the one folder that uses each: cpp-httplib
# to http, SQLite to store, OpenSSL to jobs and http; an include of one of their headers anywhere
# else fails to compile (cmake/layer_guards, checked by tests/layers).
#
# flutterlab_server_library(<folder> [PUBLIC targets...] [PRIVATE targets...])
function(flutterlab_server_library folder)
  cmake_parse_arguments(ARG "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  set(target flutterlab_${folder})
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE} flutterlab_warnings)
endfunction()

# The thread pool the engine's loops split on (engine/core/parallel_rows.hpp); the engine's flow
# tests link it without the rest of the server.
flutterlab_server_library(parallel PUBLIC flutterlab_core PRIVATE Threads::Threads)
# The job record, the result cache and the cluster arrays in SQLite.
flutterlab_server_library(store PRIVATE flutterlab_sqlite nlohmann_json::nlohmann_json)
# The scaling operations on typed requests and answers, beside the job service; no JSON.
flutterlab_server_library(scaling_service PUBLIC flutterlab_scaling flutterlab_core)
# The case and result documents, CSV and full scale as JSON; the scaling requests and answers
# translated to and from the scaling service's types.
flutterlab_server_library(json PUBLIC flutterlab_engine nlohmann_json::nlohmann_json
                               PRIVATE flutterlab_scaling_service)
# The job service, the executor interface and the local worker pool; the case hash.
flutterlab_server_library(jobs PUBLIC flutterlab_store flutterlab_engine
                               PRIVATE flutterlab_json flutterlab_parallel flutterlab_openssl Threads::Threads)
# The Slurm executor: job arrays followed through squeue and the shared folder.
flutterlab_server_library(slurm PUBLIC flutterlab_jobs PRIVATE flutterlab_json Threads::Threads)
# The routes and the hardened HTTP server over the job service; the CLI's small HTTP client.
flutterlab_server_library(http PUBLIC flutterlab_jobs nlohmann_json::nlohmann_json
                               PRIVATE flutterlab_json flutterlab_httplib flutterlab_openssl Threads::Threads)
# The composition root: store, executor, service and HTTP wired together; serve and worker.
flutterlab_server_library(app PUBLIC flutterlab_http flutterlab_jobs flutterlab_slurm PRIVATE Threads::Threads)
# The subcommands.
flutterlab_server_library(cli PUBLIC flutterlab_app
                              PRIVATE flutterlab_http flutterlab_json flutterlab_jobs flutterlab_parallel)

add_executable(flutterlab main.cpp)
target_link_libraries(flutterlab PRIVATE flutterlab_cli flutterlab_warnings)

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
target_include_directories(flutterlab_store PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The OpenAPI contract, embedded so GET /v1/openapi.yaml answers without the source tree.
set(openapi_file ${PROJECT_SOURCE_DIR}/api_spec/openapi.yaml)
# As raw string literals of at most 32,768 characters each (the length every compiler must accept),
# joined at run time (catalog_routes.cpp).
file(READ ${openapi_file} openapi_text)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${openapi_file})
string(LENGTH "${openapi_text}" openapi_length)
set(openapi_pieces "")
set(openapi_offset 0)
while(openapi_offset LESS openapi_length)
  string(SUBSTRING "${openapi_text}" ${openapi_offset} 32768 openapi_piece)
  string(APPEND openapi_pieces "R\"flutterlab_yaml(${openapi_piece})flutterlab_yaml\",\n")
  math(EXPR openapi_offset "${openapi_offset} + 32768")
endwhile()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/server/http/openapi_embedded.inc
     CONTENT "@openapi_pieces@" @ONLY)
target_include_directories(flutterlab_http PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
