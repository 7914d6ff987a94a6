cmake_minimum_required(VERSION 3.25)
project(flutterlab VERSION 0.1.0 LANGUAGES CXX)

# --- build options -------------------------------------------------------------------------------
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(FLUTTERLAB_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(FLUTTERLAB_WERROR "Treat warnings as errors" OFF)
option(FLUTTERLAB_NATIVE "Optimise for this machine's processor (-march=native)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# --- third-party packages (all from Debian) ------------------------------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
# Debian's cpp-httplib ships no CMake package; its pkg-config file carries the -D flags that every
# translation unit including httplib.h must see (docs/design.md 7).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# --- layers the build enforces (docs/design.md 1) ------------------------------------------------
# cpp-httplib, SQLite and OpenSSL are used through these wrappers, each linked PRIVATE by the one
# folder that may use it. cmake/layer_guards/ holds a stand-in for each library's headers, on every
# target's include path ahead of the system's: it passes the real header on only where the wrapper's
# FLUTTERLAB_USES_* is defined, so an include anywhere else fails to compile.
# tests/layers checks this for every library target.
include_directories(SYSTEM ${PROJECT_SOURCE_DIR}/cmake/layer_guards)
add_library(flutterlab_httplib INTERFACE)  # server/http/ (httplib.h pulls in OpenSSL's headers)
target_link_libraries(flutterlab_httplib INTERFACE PkgConfig::HTTPLIB)
target_compile_definitions(flutterlab_httplib INTERFACE FLUTTERLAB_USES_HTTPLIB FLUTTERLAB_USES_OPENSSL)
add_library(flutterlab_sqlite INTERFACE)  # server/store/
target_link_libraries(flutterlab_sqlite INTERFACE SQLite::SQLite3)
target_compile_definitions(flutterlab_sqlite INTERFACE FLUTTERLAB_USES_SQLITE)
add_library(flutterlab_openssl INTERFACE)  # server/jobs/ (SHA-256), server/http/ (constant-time compare)
target_link_libraries(flutterlab_openssl INTERFACE OpenSSL::Crypto)
target_compile_definitions(flutterlab_openssl INTERFACE FLUTTERLAB_USES_OPENSSL)

# --- warnings and sanitizers: attached to our own targets only ----------------------------------
add_library(flutterlab_warnings INTERFACE)
target_compile_options(flutterlab_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual
  $<$<BOOL:${FLUTTERLAB_WERROR}>:-Werror>)
if(FLUTTERLAB_SANITIZE)
  target_compile_options(flutterlab_warnings INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(flutterlab_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(FLUTTERLAB_NATIVE)
  target_compile_options(flutterlab_warnings INTERFACE -march=native)
endif()
# std::sqrt without errno: the same results, but the compiler may inline and vectorise it (the flow
# residual's sound speeds; measured 10 % of a dual-time step spent waiting on the errno check).
# No fused multiply-adds formed by the compiler: a build for a processor with FMA
# (FLUTTERLAB_NATIVE, or a clone with AVX-512) gives the same bits as the portable build.
target_compile_options(flutterlab_warnings INTERFACE -fno-math-errno -ffp-contract=off)

# The engine version (stamped into every result and the cache key) is written by engine/CMakeLists.txt
# at configure and at every build (cmake/engine_version.cmake).

enable_testing()
include(GoogleTest)

add_subdirectory(common)
add_subdirectory(equations)
add_subdirectory(engine)
add_subdirectory(scaling)
add_subdirectory(server)
add_subdirectory(bench)
add_subdirectory(tests)
