cmake_minimum_required(VERSION 3.22)
project(amloc VERSION 0.1.0 LANGUAGES CXX C)

# One Release build runs on any x86-64: Highway dispatches at run time, so no -march.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(AMLOC_BUILD_TESTS "Build the Catch2 test suite" ON)
option(AMLOC_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(AMLOC_BUILD_PYTHON "Build the Python module where Python, NumPy and pybind11 are found" ON)
option(AMLOC_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(hwy REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
# libzip through pkg-config: Debian 12's CMake config of libzip-dev names the
# zipcmp tool of another package and fails without it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
find_package(CLI11 REQUIRED)

add_compile_options(-Wall -Wextra)

# The Vulkan compute backend: on by default where the Vulkan SDK pieces are found.
find_package(Vulkan QUIET)
find_program(AMLOC_GLSLANG_VALIDATOR glslangValidator)
if(Vulkan_FOUND AND AMLOC_GLSLANG_VALIDATOR)
  set(_amloc_vulkan_default ON)
else()
  set(_amloc_vulkan_default OFF)
endif()
option(AMLOC_WITH_VULKAN "Build the Vulkan compute backend (needs Vulkan and glslangValidator)"
       ${_amloc_vulkan_default})
if(AMLOC_WITH_VULKAN)
  if(NOT Vulkan_FOUND OR NOT AMLOC_GLSLANG_VALIDATOR)
    message(FATAL_ERROR "AMLOC_WITH_VULKAN needs the Vulkan headers/loader and glslangValidator")
  endif()
  add_subdirectory(shaders)
endif()

add_subdirectory(kernels)
add_subdirectory(engine)
add_subdirectory(cli)

if(AMLOC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AMLOC_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(AMLOC_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
