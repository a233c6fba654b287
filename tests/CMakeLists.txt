# GoogleTest suites, one folder per library they test; the files of a folder are built into a few
# executables (rfem_test below), whose test cases ctest runs one by one. Shared helpers stay here
# (test_support.hpp, image_compare.hpp, free_link_modes.hpp).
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
#           [PROPERTIES property value...] [DEFINITIONS def...] [DEPENDS target...] [GROUP group])
# name.cpp of the calling folder, linked to rfem_solver and LIBS, compiled with DEFINITIONS and
# built after DEPENDS. Its test cases get LABELS (default: unit); those whose ctest name matches
# LONG are labelled long instead of unit, and those matching TIMED timed.
#
# The files of one folder with the same LABELS and PROPERTIES share one executable, the group
# (default: <folder>[_<labels>]_tests, e.g. solver_tests, app_gl_tests; GROUP names another),
# compiled as a unity build in batches of RFEM_TEST_UNITY_BATCH files: the tests instantiate the
# same GoogleTest and Eigen templates, and instantiating them once per batch instead of once per
# file halves the tests' compile time (measured: five solver tests 25 s of CPU together against
# 51 s apart), which was half of each of scripts/test's two builds. So names at a test file's
# namespace scope must be unique in its folder (an anonymous namespace does not separate them):
# helpers that two files need go to a shared header (test_support.hpp, cli_process.hpp, …), and a
# file with many helpers of its own may keep them in a namespace of its own (snapshot_cli_test).
# DEFINITIONS and LIBS apply to the whole group.
#
# gtest_discover_tests only learns the names when ctest runs (they come from the built
# executable), so the labels are set then too: a script of our own, run by ctest after the
# discovered tests' (TEST_INCLUDE_FILES), labels the names gtest_discover_tests leaves in
# TEST_LIST. It matches the names ctest shows (…/40, …/"spinup.toml"), which
# gtest_discover_tests' TEST_FILTER cannot: that filter sees gtest's own names (…/2, …/1). The
# LONG and TIMED patterns of a group's files apply to all its cases (they name their suites).
set(RFEM_TEST_UNITY_BATCH 8 CACHE STRING "Test files per unity translation unit (tests/CMakeLists.txt)")
function(rfem_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "LONG;TIMED;GROUP" "LIBS;LABELS;PROPERTIES;DEFINITIONS;DEPENDS")
  if(NOT arg_LABELS)
    set(arg_LABELS unit)
  endif()
  set(group ${arg_GROUP})
  if(NOT group)
    get_filename_component(folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
    set(group ${folder})
    if(NOT arg_LABELS STREQUAL "unit")
      list(JOIN arg_LABELS _ joined)
      string(APPEND group _${joined})
    endif()
    string(APPEND group _tests)
  endif()

  if(NOT TARGET ${group})
    add_executable(${group})
    rfem_test_settings(${group})
    target_precompile_headers(${group} REUSE_FROM rfem_test_pch_host)
    set_target_properties(${group} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${RFEM_TEST_UNITY_BATCH}
                                              RFEM_TEST_LABELS "${arg_LABELS}" RFEM_TEST_PROPERTIES "${arg_PROPERTIES}")
    gtest_discover_tests(${group} DISCOVERY_TIMEOUT 60 TEST_LIST ${group}_TESTS PROPERTIES ${arg_PROPERTIES})
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/${group}_labels.cmake)
  else()
    get_target_property(labels ${group} RFEM_TEST_LABELS)
    get_target_property(properties ${group} RFEM_TEST_PROPERTIES)
    if(NOT "${labels}" STREQUAL "${arg_LABELS}" OR NOT "${properties}" STREQUAL "${arg_PROPERTIES}")
      message(FATAL_ERROR "rfem_test(${name}): group ${group} has LABELS '${labels}' and PROPERTIES "
                          "'${properties}'; give ${name} a GROUP of its own")
    endif()
  endif()
  target_sources(${group} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(${group} PRIVATE ${arg_LIBS})
  target_compile_definitions(${group} PRIVATE ${arg_DEFINITIONS})
  if(arg_DEPENDS)
    add_dependencies(${group} ${arg_DEPENDS})
  endif()

  # the labels script, rewritten with each file's patterns: the last call leaves the whole group's
  foreach(kind long timed)
    string(TOUPPER ${kind} KIND)
    if(arg_${KIND})
      set_property(TARGET ${group} APPEND PROPERTY RFEM_TEST_${KIND} "${arg_${KIND}}")
    endif()
  endforeach()
  set(script "# Labels of ${group}'s test cases (tests/CMakeLists.txt, rfem_test)\n")
  string(APPEND script "foreach(_rfem_test IN LISTS ${group}_TESTS)\n"
                       "  set(_rfem_labels [==[${arg_LABELS}]==])\n")
  foreach(kind long timed)
    string(TOUPPER ${kind} KIND)
    get_target_property(patterns ${group} RFEM_TEST_${KIND})
    if(patterns)
      foreach(pattern IN LISTS patterns)
        string(APPEND script "  if(_rfem_test MATCHES [==[${pattern}]==])\n"
                             "    list(REMOVE_ITEM _rfem_labels unit)\n"
                             "    list(APPEND _rfem_labels ${kind})\n"
                             "  endif()\n")
      endforeach()
    endif()
  endforeach()
  string(APPEND script "  list(REMOVE_DUPLICATES _rfem_labels)\n"
                       "  set_tests_properties(\"\${_rfem_test}\" PROPERTIES LABELS \"\${_rfem_labels}\")\n"
                       "endforeach()\n")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${group}_labels.cmake "${script}")
endfunction()

add_subdirectory(solver)
add_subdirectory(app)
add_subdirectory(view)
if(TARGET rfem_studies AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/studies/CMakeLists.txt)
  add_subdirectory(studies)  # rfem_studies' tests, e.g. rfem_test(x_test LIBS rfem_studies)
endif()
