find_package(Catch2 2 REQUIRED)
include(Catch)

# One compiled Catch2 main shared by every test program (it is slow to compile).
add_library(amloc_catch_main STATIC catch_main.cc)
target_link_libraries(amloc_catch_main PUBLIC Catch2::Catch2)

# Folder of small real and hand-made inputs that tests read.
set(AMLOC_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# amloc_add_test(NAME SOURCES … LIBS …): a Catch2 program whose test cases CTest lists.
function(amloc_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE amloc_catch_main ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE AMLOC_TEST_DATA_DIR="${AMLOC_TEST_DATA_DIR}")
  catch_discover_tests(${name} TEST_PREFIX "${name}: ")
endfunction()

foreach(area common map log kernels io engine entropy nav cli vulkan sim net study bad_inputs fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
