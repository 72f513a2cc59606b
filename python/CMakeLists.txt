# The Python module `amloc` (pybind11), built where Debian's python3-dev,
# pybind11-dev and python3-numpy are found; importable with PYTHONPATH=build/python.
# Debian's interpreter is preferred over one earlier on PATH (pyenv, a venv) that
# lacks the packages.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module NumPy QUIET)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python_FOUND OR NOT Python_NumPy_FOUND OR NOT pybind11_FOUND)
  message(STATUS "amloc Python module: off (needs python3-dev, python3-numpy, pybind11-dev)")
  return()
endif()
message(STATUS "amloc Python module: on (${Python_EXECUTABLE})")

# No link-time optimisation: the engine libraries are built without it.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(amloc_python module.cc py_world.cc)
set_target_properties(amloc_python PROPERTIES OUTPUT_NAME amloc
                                              LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(amloc_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(amloc_python PRIVATE amloc_app)

if(AMLOC_BUILD_TESTS)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest" RESULT_VARIABLE _no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(_no_pytest)
    message(STATUS "amloc Python tests: off (needs python3-pytest)")
    return()
  endif()
  add_test(NAME "python: pytest"
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties("python: pytest" PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};AMLOC_SOURCE_DIR=${PROJECT_SOURCE_DIR};AMLOC_TEST_WORK=${CMAKE_CURRENT_BINARY_DIR}/work")
endif()
