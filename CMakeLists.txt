cmake_minimum_required(VERSION 3.25)
project(richmap VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
# RelWithDebInfo defaults to -O2 -g -DNDEBUG; keep asserts off but optimise fully.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# The fuzz build (clang): every library instrumented for libFuzzer, AddressSanitizer and
# UBSan, and only the libraries the fuzz targets need. The normal build makes it in
# build/fuzz as an external project (below), so `make test` runs the fuzzers too.
option(RICHMAP_FUZZ "build the libFuzzer targets only (clang, ASan + UBSan)" OFF)
if(RICHMAP_FUZZ)
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d objdetect)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.81 REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)

include_directories(${CMAKE_SOURCE_DIR})

# Each folder is a library that links only what it may use (see each folder's README).
add_subdirectory(mapping)
add_subdirectory(codec)
add_subdirectory(drivers)
add_subdirectory(server)
if(RICHMAP_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(cli)

include(CTest)
if(BUILD_TESTING)
  find_program(CLANG_CXX NAMES clang++ clang++-14)
  if(CLANG_CXX)
    include(ExternalProject)
    ExternalProject_Add(richmap_fuzzers
      SOURCE_DIR ${CMAKE_SOURCE_DIR}
      BINARY_DIR ${CMAKE_BINARY_DIR}/fuzz
      CMAKE_GENERATOR Ninja
      CMAKE_ARGS -DRICHMAP_FUZZ=ON -DCMAKE_CXX_COMPILER=${CLANG_CXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
      INSTALL_COMMAND ""
      BUILD_ALWAYS ON)
    set(RICHMAP_FUZZ_BIN ${CMAKE_BINARY_DIR}/fuzz/tests/fuzz)
  else()
    message(WARNING "fuzz tests disabled: clang++ is not installed (make test installs it)")
  endif()
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
