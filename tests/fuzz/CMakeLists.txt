# Fuzz targets (tests/fuzz/README.md): the case-document reader, the synchronous runs (the engine
# on the Theodorsen cases POST /v1/run takes), the scaling request reader and the HTTP request path. Each target is one LLVMFuzzerTestOneInput in fuzz_<name>.cpp.
#
# FLUTTERLAB_FUZZ=OFF (the normal g++ build): each target is linked with replay_main.cpp into
# fuzz_<name>_replay, a plain program that feeds the seed corpus and every committed crash input
# (tests/fuzz/regressions/<name>/) to the target once: ctest label `fuzz`.
# FLUTTERLAB_FUZZ=ON (clang only, its own build tree, scripts/fuzz): everything of ours is built with
# -fsanitize=fuzzer-no-link,address,undefined and the targets are libFuzzer programs fuzz_<name>;
# ctest label `fuzz` then runs each for a short fixed budget and replays the regressions under ASan.
option(FLUTTERLAB_FUZZ "Build the libFuzzer targets with ASan and UBSan (clang; a separate build tree)" OFF)
set(FLUTTERLAB_FUZZ_SECONDS 20 CACHE STRING "Budget of each fuzz.<target>.run test (seconds)")

set(fuzz_targets case run scaling http)
set(fuzz_libs_case flutterlab_json)
set(fuzz_libs_run flutterlab_jobs flutterlab_json)
set(fuzz_libs_scaling flutterlab_json)
set(fuzz_libs_http flutterlab_app flutterlab_json)
set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(fuzz_work ${PROJECT_BINARY_DIR}/fuzz)  # generated seeds, working corpora, crash artifacts

if(FLUTTERLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FLUTTERLAB_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14")
  endif()
  # Every target of ours links flutterlab_warnings, so this instruments all of engine, scaling and
  # server; the Debian libraries (httplib, sqlite) stay uninstrumented. Options are read at
  # generation time, so adding them here reaches targets defined earlier.
  # The engine's numerical folders are linked (the server's production runner and the Slurm
  # executor refer to them); of the targets only `run` runs them (the Theodorsen model, the
  # structure, the controller and the analyses). Their Eigen code is most of the build time under
  # UBSan at -O1 (damping.cpp: 67 s against 17 s), so they are built at -O0 with ASan and coverage
  # only: `run` finds memory errors, aborts and crashes there, not undefined behaviour. The rest
  # (engine/core, geometry, case, simulation, runs, scaling, server) has all three sanitizers.
  foreach(folder mesh flow structure linear_aero control analysis)
    if(TARGET flutterlab_${folder})
      set_property(TARGET flutterlab_${folder} PROPERTY FLUTTERLAB_FUZZ_UNREACHED ON)
    endif()
  endforeach()
  set(unreached "$<BOOL:$<TARGET_PROPERTY:FLUTTERLAB_FUZZ_UNREACHED>>")
  target_compile_options(flutterlab_warnings INTERFACE
    -fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer -gline-tables-only
    "$<$<NOT:${unreached}>:-fsanitize=undefined;-fno-sanitize-recover=undefined>"
    "$<${unreached}:-O0>")
  target_link_options(flutterlab_warnings INTERFACE -fsanitize=address,undefined)
endif()

# The seed corpus generator: presets (as {"preset": NAME} and as canonical cases), the scaling
# requests of api_spec/examples, HTTP requests built from both, and a dictionary of case fields.
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE flutterlab_json flutterlab_warnings)
add_test(NAME fuzz.seeds
         COMMAND fuzz_make_seeds ${PROJECT_SOURCE_DIR} ${fuzz_work})
set_tests_properties(fuzz.seeds PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_seeds TIMEOUT 120)

foreach(t ${fuzz_targets})
  set(corpora ${fuzz_work}/seeds/${t} ${fuzz_dir}/seeds/${t} ${fuzz_dir}/regressions/${t})
  if(FLUTTERLAB_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE ${fuzz_libs_${t}} flutterlab_warnings)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    # A short fixed budget from the seeds; new inputs go to a working corpus kept between runs.
    add_test(NAME fuzz.${t}.run
             COMMAND ${fuzz_dir}/run-fuzzer fuzz $<TARGET_FILE:fuzz_${t}> ${t} ${FLUTTERLAB_FUZZ_SECONDS}
                     ${fuzz_work} ${fuzz_dir})
    # Every committed crash input, once each, under the sanitizers.
    add_test(NAME fuzz.${t}.regressions
             COMMAND ${fuzz_dir}/run-fuzzer regress $<TARGET_FILE:fuzz_${t}> ${t} 0 ${fuzz_work} ${fuzz_dir})
    set_tests_properties(fuzz.${t}.run PROPERTIES TIMEOUT 300)
    set_tests_properties(fuzz.${t}.run fuzz.${t}.regressions PROPERTIES LABELS fuzz FIXTURES_REQUIRED fuzz_seeds)
  else()
    add_executable(fuzz_${t}_replay fuzz_${t}.cpp replay_main.cpp)
    target_link_libraries(fuzz_${t}_replay PRIVATE ${fuzz_libs_${t}} flutterlab_warnings)
    add_test(NAME fuzz.${t}.replay COMMAND fuzz_${t}_replay ${corpora})
    set_tests_properties(fuzz.${t}.replay PROPERTIES LABELS fuzz FIXTURES_REQUIRED fuzz_seeds TIMEOUT 300)
  endif()
endforeach()
