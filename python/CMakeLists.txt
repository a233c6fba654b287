# The Python module `rfem` (pybind11): scenes, runs, many runs and the model itself, over the
# solver and the studies libraries (never app/). Built into build/python: PYTHONPATH=build/python.
# Debian's interpreter, which has NumPy and SciPy from apt (an interpreter earlier on PATH, such
# as a pyenv one, may have neither).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python_FOUND)
  message(STATUS "rfem: no Python module (needs pybind11-dev and python3-dev; scripts/install-deps installs them)")
  return()
endif()

pybind11_add_module(rfem_python MODULE
  src/module.cpp
  src/scene_bindings.cpp
  src/run_bindings.cpp
  src/model_bindings.cpp
  src/numpy_views.cpp
)
set_target_properties(rfem_python PROPERTIES OUTPUT_NAME rfem LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(rfem_python PRIVATE rfem_solver rfem_studies rfem_warnings)
# the type stubs beside the module, so that editors complete
add_custom_command(TARGET rfem_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/rfem.pyi ${CMAKE_BINARY_DIR}/python/rfem.pyi)
set(RFEM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)

if(RFEM_BUILD_TESTS)
  # pytest on the module (python/tests), with the scenes and the rfem executable of this build
  add_test(NAME Python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set(_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python;RFEM_SCENES_DIR=${PROJECT_SOURCE_DIR}/scenes")
  if(TARGET rfem)  # the CSV comparison runs the command line
    list(APPEND _env "RFEM_BINARY=$<TARGET_FILE:rfem>")
  endif()
  # alone: run_many is checked to take less wall time on two threads than one after another
  set_tests_properties(Python.pytest PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 600 LABELS "python;timed" RUN_SERIAL TRUE)
endif()
