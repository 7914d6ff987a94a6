# One GoogleTest executable per area; every *_test.cpp of the area's folder is in it.
# Labels: unit (engine, scaling), api (server), validation (paper mesh, reference data), slow (fine
# meshes, long closed-loop runs), and regression beside any of them for a test named *Regression*
# (a value the project produced or tuned, not a published one). The default suite (scripts/test)
# runs all but slow.
option(FLUTTERLAB_UNITY_TESTS "Compile each test suite in unity batches of 6 files" ON)
function(flutterlab_test_suite name label)
  cmake_parse_arguments(ARG "" "" "DIRS;LIBS" ${ARGN})
  set(sources)
  foreach(dir ${ARG_DIRS})
    file(GLOB found CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
    list(APPEND sources ${found})
  endforeach()
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  # Unity batches of 6 test files (FLUTTERLAB_UNITY_TESTS): gtest, nlohmann-json, httplib and Eigen
  # are parsed once a batch instead of once a file. A helper of the same name in two files' anonymous
  # namespaces then collides: share it (a header beside the tests) or give each its own name.
  # GCC's -Wsubobject-linkage takes a file the batch includes for a header, and warns about test
  # fixtures in its anonymous namespace; in a batch that is no header, so it is off there.
  if(FLUTTERLAB_UNITY_TESTS)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
    target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-subobject-linkage>)
  endif()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE FLUTTERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             FLUTTERLAB_BINARY_DIR="${PROJECT_BINARY_DIR}")
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main flutterlab_warnings)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 120)
  # A test whose suite or name says Regression asserts a value the project produced or tuned (its
  # comment gives the command that recorded it): it gets the label `regression` besides its own.
  # This runs in ctest after the discovered tests are added (gtest_discover_tests lists them in
  # ${name}_TESTS), so `ctest -L regression` selects them whatever their folder.
  set(relabel ${CMAKE_CURRENT_BINARY_DIR}/${name}_regression_labels.cmake)
  file(WRITE ${relabel}
       "foreach(t IN LISTS ${name}_TESTS)\n"
       "  if(t MATCHES \"Regression\")\n"
       "    set_tests_properties(\"\${t}\" PROPERTIES LABELS \"${label};regression\")\n"
       "  endif()\n"
       "endforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${relabel})
endfunction()

flutterlab_test_suite(common_tests unit DIRS common LIBS flutterlab_common)
flutterlab_test_suite(equations_tests unit DIRS equations LIBS flutterlab_equations)
foreach(folder core geometry mesh structure linear_aero control rom case simulation analysis runs)
  flutterlab_test_suite(engine_${folder}_tests unit DIRS engine/${folder} LIBS flutterlab_engine)
endforeach()
# The flow's tests also run the solver on server/parallel's thread pool (the same bits for any count).
flutterlab_test_suite(engine_flow_tests unit DIRS engine/flow LIBS flutterlab_engine flutterlab_parallel)
flutterlab_test_suite(scaling_tests unit DIRS scaling LIBS flutterlab_scaling)
# The server's tests talk to it over HTTP with httplib's client (flutterlab_httplib, as server/http does).
flutterlab_test_suite(server_tests api DIRS server
                      LIBS flutterlab_cli flutterlab_app flutterlab_json flutterlab_parallel flutterlab_httplib)
flutterlab_test_suite(validation_tests validation DIRS validation LIBS flutterlab_engine)
# A hostile client against a real `flutterlab serve` (raw sockets; issue 15): label hostile, in the default suite.
flutterlab_test_suite(hostile_tests hostile DIRS hostile LIBS flutterlab_app flutterlab_httplib)
flutterlab_test_suite(slow_tests slow DIRS slow LIBS flutterlab_engine)

# docs/validation.md: flutterlab_validate runs the validation cases and writes its tables
# (scripts/validate); the tests fail when the committed file is not what the code gives now.
add_executable(flutterlab_validate validation/report/validation_report.cpp)
target_include_directories(flutterlab_validate PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(flutterlab_validate PRIVATE FLUTTERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(flutterlab_validate PRIVATE flutterlab_engine flutterlab_scaling flutterlab_warnings)
add_test(NAME validation.report_is_current
         COMMAND flutterlab_validate --check ${PROJECT_SOURCE_DIR}/docs/validation.md)
set_tests_properties(validation.report_is_current PROPERTIES LABELS validation TIMEOUT 900)
add_test(NAME validation.report_slow_is_current
         COMMAND flutterlab_validate --slow --check ${PROJECT_SOURCE_DIR}/docs/validation.md)
set_tests_properties(validation.report_slow_is_current PROPERTIES LABELS slow TIMEOUT 7200)

# The CLI end to end: the executable on real documents (exit codes and JSON on stderr).
add_test(NAME cli.rejects_unknown_field
         COMMAND ${CMAKE_COMMAND} -DFLUTTERLAB=$<TARGET_FILE:flutterlab>
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/rejects_unknown_field.cmake)
set_tests_properties(cli.rejects_unknown_field PROPERTIES LABELS unit)
add_test(NAME cli.rejects_bad_mesh
         COMMAND ${CMAKE_COMMAND} -DFLUTTERLAB=$<TARGET_FILE:flutterlab> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/rejects_bad_mesh.cmake)
set_tests_properties(cli.rejects_bad_mesh PROPERTIES LABELS unit)

# flutterlab scale: the scaling module's JSON in and out, exit codes and errors naming the field.
add_test(NAME cli.scale_command
         COMMAND ${CMAKE_COMMAND} -DFLUTTERLAB=$<TARGET_FILE:flutterlab> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/scale_command.cmake)
set_tests_properties(cli.scale_command PROPERTIES LABELS unit)
add_test(NAME cli.full_scale_command
         COMMAND ${CMAKE_COMMAND} -DFLUTTERLAB=$<TARGET_FILE:flutterlab> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/full_scale_command.cmake)
set_tests_properties(cli.full_scale_command PROPERTIES LABELS unit)
# The server with a controllable computation in place of the engine (tests/server/fake_engine.hpp),
# started as a child process by the crash-recovery test and the OpenAPI live check; and those.
add_executable(flutterlab_test_server server/test_server_main.cpp)
target_include_directories(flutterlab_test_server PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(flutterlab_test_server PRIVATE flutterlab_cli flutterlab_warnings)
if(TARGET hostile_tests)
  add_dependencies(hostile_tests flutterlab)
  target_compile_definitions(hostile_tests PRIVATE FLUTTERLAB_EXECUTABLE="$<TARGET_FILE:flutterlab>")
endif()
if(TARGET server_tests)
  add_dependencies(server_tests flutterlab_test_server flutterlab)
  target_compile_definitions(server_tests PRIVATE FLUTTERLAB_TEST_SERVER="$<TARGET_FILE:flutterlab_test_server>"
                                                  FLUTTERLAB_EXECUTABLE="$<TARGET_FILE:flutterlab>")
endif()
# The OpenAPI contract: Redocly lints it; live responses of the test server validate against it
# (node project in api_spec/, installed by scripts/install-deps test).
add_test(NAME api.openapi_lint
         COMMAND node ${PROJECT_SOURCE_DIR}/api_spec/node_modules/@redocly/cli/bin/cli.js lint
                 ${PROJECT_SOURCE_DIR}/api_spec/openapi.yaml --format=stylish)
add_test(NAME api.openapi_live_responses
         COMMAND node ${PROJECT_SOURCE_DIR}/api_spec/tests/live_responses.mjs $<TARGET_FILE:flutterlab_test_server>)
set_tests_properties(api.openapi_lint api.openapi_live_responses PROPERTIES LABELS api TIMEOUT 120)

# The browser pages in Debian's headless Chromium (playwright-core from npm, installed with the web
# pages by scripts/build) against a real `flutterlab serve` on an ephemeral loopback port. Label
# browser; screenshots go to build/test-artifacts/browser/.
find_program(FLUTTERLAB_NODE node)
if(FLUTTERLAB_NODE)
  foreach(page calculator console results)
    add_test(NAME browser.${page}
             COMMAND ${FLUTTERLAB_NODE} --test --test-concurrency=1 ${CMAKE_CURRENT_SOURCE_DIR}/browser/${page}.test.mjs
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/browser)
    set_tests_properties(browser.${page} PROPERTIES LABELS browser TIMEOUT 600
      ENVIRONMENT "FLUTTERLAB=$<TARGET_FILE:flutterlab>;FLUTTERLAB_WEB=${PROJECT_SOURCE_DIR}/web;FLUTTERLAB_ARTIFACTS=${PROJECT_BINARY_DIR}/test-artifacts/browser")
  endforeach()
  # Lighthouse (npm) on the results page of a coarse-mesh fig4 Euler closed loop: the median of 3
  # runs scores >= 90 with a total blocking time < 200 ms; the reports and a one-line summary go to
  # build/test-artifacts/browser/lighthouse-results.*. Alone, as timing on a shared machine is noisy.
  add_test(NAME browser.lighthouse_results
           COMMAND ${FLUTTERLAB_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/lighthouse_results.mjs
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/browser)
  set_tests_properties(browser.lighthouse_results PROPERTIES LABELS browser TIMEOUT 900 RUN_SERIAL TRUE
    ENVIRONMENT "FLUTTERLAB=$<TARGET_FILE:flutterlab>;FLUTTERLAB_WEB=${PROJECT_SOURCE_DIR}/web;FLUTTERLAB_ARTIFACTS=${PROJECT_BINARY_DIR}/test-artifacts/browser")
endif()

# The Slurm executor against a real local Slurm (label slurm): the daemons are started by
# tests/slurm/with-local-slurm.sh around the test binary and stopped by PID afterwards.
file(GLOB slurm_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slurm/*_test.cpp)
add_executable(slurm_tests ${slurm_test_sources})
target_include_directories(slurm_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(slurm_tests PRIVATE flutterlab_app flutterlab_json flutterlab_httplib GTest::gtest GTest::gtest_main
                                          flutterlab_warnings)
target_compile_definitions(slurm_tests PRIVATE FLUTTERLAB_EXECUTABLE="$<TARGET_FILE:flutterlab>")
add_dependencies(slurm_tests flutterlab)
add_test(NAME slurm.executor
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/with-local-slurm.sh $<TARGET_FILE:slurm_tests>)
set_tests_properties(slurm.executor PROPERTIES LABELS slurm TIMEOUT 600 RUN_SERIAL TRUE)

# The examples/ clients (stdlib Python and curl) against a live `flutterlab serve` (label examples).
add_test(NAME examples.clients
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/examples/run_examples.sh $<TARGET_FILE:flutterlab> ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(examples.clients PROPERTIES LABELS examples TIMEOUT 600)

# Every fenced shell and JSON example of README.md and docs/*.md, run against a live server (label docs).
add_test(NAME docs.commands
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_doc_commands.py ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.commands PROPERTIES LABELS docs TIMEOUT 900)
# Every option of `flutterlab serve --help` has a row (default, unit, range) in docs/service.md or docs/cluster.md.
add_test(NAME docs.serve_options
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/serve_options_documented.py $<TARGET_FILE:flutterlab> ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.serve_options PROPERTIES LABELS docs)

# flutterlab run --out writes the flow field as VTK beside the JSON and CSV.
add_test(NAME cli.writes_vtk
         COMMAND ${CMAKE_COMMAND} -DFLUTTERLAB=$<TARGET_FILE:flutterlab> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/writes_vtk.cmake)
set_tests_properties(cli.writes_vtk PROPERTIES LABELS unit)

# The layers the build enforces: no target but the one that links it may include a header of
# cpp-httplib, SQLite or OpenSSL (tests/layers/CMakeLists.txt).
add_subdirectory(layers)

# The fuzz targets (tests/fuzz/README.md): replay drivers here, libFuzzer programs with -DFLUTTERLAB_FUZZ=ON.
add_subdirectory(fuzz)

# flutterlab run --out writes flow.pvd and a .vts per flow snapshot (ParaView's animation).
if(FLUTTERLAB_NODE)
  add_test(NAME cli.writes_pvd
           COMMAND ${FLUTTERLAB_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/writes_pvd.mjs $<TARGET_FILE:flutterlab> ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cli.writes_pvd PROPERTIES LABELS unit TIMEOUT 300)
endif()

# The same output to the bit (issue 20): a fixed set of runs, scaling requests and refused inputs
# against the canonical answers recorded under tests/golden/ (golden.py says how they were recorded
# and what is left out). Label golden and regression; in the default suite.
add_test(NAME golden.ResultsUnchangedRegression
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden.py check $<TARGET_FILE:flutterlab>
                 ${CMAKE_CURRENT_SOURCE_DIR}/golden)
set_tests_properties(golden.ResultsUnchangedRegression PROPERTIES LABELS "golden;regression" TIMEOUT 600)

# One format (issue 20): every tracked C++ file as .clang-format says. A check, never a rewrite
# (scripts/check-format --fix formats them).
add_test(NAME format.clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format)
set_tests_properties(format.clang_format PROPERTIES LABELS unit TIMEOUT 300)
