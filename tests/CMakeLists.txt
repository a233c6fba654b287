# GoogleTest suites, one folder per library they test; each source file is one executable whose
# test cases ctest runs one by one. Shared helpers stay here (test_support.hpp,
# image_compare.hpp, free_link_modes.hpp).
#   solver/   the solver library: model, integrators, scene files (no GL)
#   app/      the executables and their libraries: command line, CSV, plot, drawing, rendering
#   view/     the viewer: its GL-free logic and threads, and the real window
#   studies/  the studies library, when there is one
# (consumer/ is a project of its own that uses the installed rfem: scripts/test-consumer; fuzz/
# is added by the top level, also for the fuzzer alone.)
#
# Labels (ctest -L / -LE), one set per test case:
#   unit   the default
#   long   long runs that repeat code the short ones cover (left out under ASan, preset "asan")
#   gl     renders with Mesa (OSMesa, or the viewer under Xvfb)
#   timed  asserts a time budget (flaky on a loaded machine, meaningless under sanitizers)
find_package(GTest CONFIG QUIET)
rfem_require_package(GTest libgtest-dev)
include(GoogleTest)

# The compile settings every test executable shares (rfem_test_settings), and one precompiled
# header of the third-party and standard headers they all include, built once by
# rfem_test_pch_host and reused by each test (REUSE_FROM needs the same settings): parsing
# GoogleTest and Eigen was ~10-15 % of every test's compile, twice in scripts/test.
function(rfem_test_settings name)
  target_link_libraries(${name} PRIVATE rfem_solver rfem_warnings GTest::gtest_main)
  # The tests' own code at -O1 in Release (after the config's -O3, so it wins): it checks, the
  # libraries it calls compute at -O3; a quarter less compile time for each test.
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/solver/src ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE RFEM_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
  if(TARGET rfem)  # absent with RFEM_BUILD_APP=OFF (e.g. sanitizer builds of the solver)
    target_compile_definitions(${name} PRIVATE RFEM_BINARY="$<TARGET_FILE:rfem>")
  endif()
endfunction()
add_executable(rfem_test_pch_host pch_host.cpp)
rfem_test_settings(rfem_test_pch_host)
target_precompile_headers(rfem_test_pch_host PRIVATE
  <gtest/gtest.h> <Eigen/Dense>
  <algorithm> <cmath> <functional> <map> <memory> <random> <sstream> <string> <vector>)

# rfem_test(name [LIBS target...] [LABELS label...] [LONG regex] [TIMED regex]
#           [PROPERTIES property value...])
# name.cpp of the calling folder, linked to rfem_solver and LIBS. Its test cases get LABELS
# (default: unit); those whose ctest name matches LONG are labelled long instead of unit, and
# those matching TIMED timed. gtest_discover_tests only learns the names when ctest runs (they
# come from the built executable), so the labels are set then too: a script of our own, run by
# ctest after the discovered tests' (TEST_INCLUDE_FILES), labels the names gtest_discover_tests
# leaves in TEST_LIST. It matches the names ctest shows (…/40, …/"spinup.toml"), which
# gtest_discover_tests' TEST_FILTER cannot: that filter sees gtest's own names (…/2, …/1).
function(rfem_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "LONG;TIMED" "LIBS;LABELS;PROPERTIES")
  add_executable(${name} ${name}.cpp)
  rfem_test_settings(${name})
  target_link_libraries(${name} PRIVATE ${arg_LIBS})
  target_precompile_headers(${name} REUSE_FROM rfem_test_pch_host)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_LIST ${name}_TESTS PROPERTIES ${arg_PROPERTIES})

  if(NOT arg_LABELS)
    set(arg_LABELS unit)
  endif()
  set(script "# Labels of ${name}'s test cases (tests/CMakeLists.txt, rfem_test)\n")
  string(APPEND script "foreach(_rfem_test IN LISTS ${name}_TESTS)\n"
                       "  set(_rfem_labels [==[${arg_LABELS}]==])\n")
  foreach(kind long timed)
    string(TOUPPER ${kind} KIND)
    if(arg_${KIND})
      string(APPEND script "  if(_rfem_test MATCHES [==[${arg_${KIND}}]==])\n"
                           "    list(REMOVE_ITEM _rfem_labels unit)\n"
                           "    list(APPEND _rfem_labels ${kind})\n"
                           "  endif()\n")
    endif()
  endforeach()
  string(APPEND script "  set_tests_properties(\"\${_rfem_test}\" PROPERTIES LABELS \"\${_rfem_labels}\")\n"
                       "endforeach()\n")
  set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${labels_file} "${script}")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})  # after the discovery's
endfunction()

add_subdirectory(solver)
add_subdirectory(app)
add_subdirectory(view)
if(TARGET rfem_studies AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/studies/CMakeLists.txt)
  add_subdirectory(studies)  # rfem_studies' tests, e.g. rfem_test(x_test LIBS rfem_studies)
endif()
