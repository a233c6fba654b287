cmake_minimum_required(VERSION 3.22)
project(rfem VERSION 0.1.0 LANGUAGES C CXX)
include(GNUInstallDirs)  # CMAKE_INSTALL_INCLUDEDIR etc., used by the libraries' include directories

# rfem: dynamics of flexible manipulator links by the Rigid Finite Element Method.
# Layout: solver/ (library, no GL), studies/ (the studies engine over it), app/ (the rfem
# executable), python/ (the Python module), tests/, bench/, scenes/.
# Installed (cmake/install.cmake), a project uses it by find_package(rfem) and rfem::solver; or
# it adds this folder with add_subdirectory, which builds the libraries alone unless asked.

option(RFEM_BUILD_APP "Build the rfem executable" ${PROJECT_IS_TOP_LEVEL})
option(RFEM_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(RFEM_BUILD_BENCHMARKS "Build the Google Benchmark executable" ${PROJECT_IS_TOP_LEVEL})
option(RFEM_INSTALL "Install rules: headers, libraries, CMake package, executables, scenes" ${PROJECT_IS_TOP_LEVEL})
option(RFEM_BUILD_PYTHON "Build the Python module rfem (python/; needs pybind11-dev)" ${PROJECT_IS_TOP_LEVEL})
option(RFEM_WERROR "Treat warnings as errors" OFF)
option(RFEM_BUILD_GRAPHICS "Build rfem-graphics (view, snapshot, bench) and the GL libraries; OFF: rfem runs 'run' only (sanitizer test builds)" ON)
option(RFEM_TEST_GL "Build the tests that render with Mesa (OSMesa, the viewer under Xvfb)" ON)
if(NOT RFEM_BUILD_GRAPHICS)
  set(RFEM_TEST_GL OFF CACHE BOOL "No GL tests without the graphics" FORCE)
endif()
option(RFEM_TEST_TIMED "Build the tests that time runs against CPU budgets (rfem bench)" ON)
set(RFEM_SANITIZE "" CACHE STRING "Sanitizers to build with: empty, 'address;undefined' or 'thread'")
set(RFEM_SANITIZE_SKIP "" CACHE STRING "Checks of RFEM_SANITIZE left out (-fno-sanitize=), e.g. 'alignment;null'")
option(RFEM_FUZZ "Build the libFuzzer target of the scene loader (clang only; preset 'fuzz')" OFF)
# The viewer's threaded hand-off once more under ThreadSanitizer, in the same build tree: it
# and its tests instrumented, linked to the uninstrumented solver (TSan checks the accesses of
# instrumented code; the solver shares nothing between threads), so no separate TSan build of
# the whole solver is needed (preset "tsan" still makes one).
option(RFEM_TSAN_TESTS "Build the hand-off tests also under ThreadSanitizer (not with RFEM_SANITIZE)" ON)
# Unity builds of the project's own libraries (preset asan, where they cut the build's time):
# the files of a library compiled in batches, so that each batch parses Eigen, SUNDIALS and the
# standard headers and instantiates their templates once. Off by default, so that the Release
# build, whose instruction counts the README quotes, keeps its inlining. The files of a library
# share a translation unit, so their names at namespace scope, anonymous ones included, must
# not clash (a helper two files need goes to a shared internal header); a file that cannot
# share one gets SKIP_UNITY_BUILD_INCLUSION (CMake already leaves out the files with compile
# definitions of their own, such as scene_loader.cpp with toml++). Batches of up to 16 files are
# known to compile; a whole library in one (batch 0) would not: DOPRI5's tableau constant c2 is
# shadowed by locals of the Newton systems.
option(RFEM_UNITY_LIBRARIES "Build the project's libraries as unity builds (preset asan)" OFF)
set(RFEM_UNITY_LIBRARY_BATCH 8 CACHE STRING "Source files per unity translation unit of a library (RFEM_UNITY_LIBRARIES)")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Position-independent code in every library, so that a shared object (a Python module, a
# plugin) can link the static libraries (tests/solver/embed_check.cpp). The static rfem
# executable loses nothing: the linker turns the GOT accesses and the dynamic TLS model of the
# thread-local scratch pools back into direct ones there.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# ... and without the optimisations PIC forgoes so that a shared object's functions can be
# interposed, which rfem never needs: 0.44 % more instructions in a spin-up run without it, 0.05 %
# with it (valgrind --tool=lackey)
add_compile_options(-fno-semantic-interposition)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# one section per function and object, so that the static rfem executable can drop what it does
# not use (app/CMakeLists.txt: --gc-sections); no effect on the code itself
add_compile_options(-ffunction-sections -fdata-sections)

add_library(rfem_warnings INTERFACE)
target_compile_options(rfem_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(RFEM_WERROR)
  target_compile_options(rfem_warnings INTERFACE -Werror)
endif()
if(RFEM_SANITIZE)
  string(REPLACE ";" "," _san "${RFEM_SANITIZE}")
  # a sanitizer report fails the test: UBSan would otherwise print and carry on
  add_compile_options(-fsanitize=${_san} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${_san} -fno-sanitize-recover=all)
  if(RFEM_SANITIZE_SKIP)
    string(REPLACE ";" "," _skip "${RFEM_SANITIZE_SKIP}")
    add_compile_options(-fno-sanitize=${_skip})
  endif()
endif()
if(RFEM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RFEM_FUZZ needs clang (libFuzzer): cmake --preset fuzz uses clang++-14")
  endif()
  # everything linked into the fuzzer reports coverage to libFuzzer and runs under ASan + UBSan
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

function(rfem_require_package name package)
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR "rfem needs ${name}: install the Debian package '${package}' (scripts/install-deps does it)")
  endif()
endfunction()

find_package(Eigen3 3.4 CONFIG QUIET)
rfem_require_package(Eigen3 libeigen3-dev)
# The solver uses the SUNDIALS 6 API (SUNContext, …), which SUNDIALS 7 changed. SUNDIALS'
# version file accepts the same major version only (6.x >= 6.0); the version check after it
# also stops a SUNDIALS 7 whose version file would accept any newer version.
find_package(SUNDIALS 6.0 CONFIG QUIET)
set(_rfem_sundials_api "rfem uses the SUNDIALS 6 API (Debian 12: libsundials-dev 6.4)")
if(SUNDIALS_FOUND AND SUNDIALS_VERSION VERSION_GREATER_EQUAL 7)
  message(FATAL_ERROR "${_rfem_sundials_api}; SUNDIALS 7 is not supported yet (found ${SUNDIALS_VERSION} in ${SUNDIALS_DIR})")
elseif(NOT SUNDIALS_FOUND AND SUNDIALS_CONSIDERED_VERSIONS)
  # found, but refused by its version: say which and why
  set(_refused "")
  foreach(_v _c IN ZIP_LISTS SUNDIALS_CONSIDERED_VERSIONS SUNDIALS_CONSIDERED_CONFIGS)
    string(APPEND _refused "\n  ${_v} (${_c})")
  endforeach()
  if(SUNDIALS_CONSIDERED_VERSIONS MATCHES "(^|;)([7-9]|[1-9][0-9]+)\\.")
    set(_why "SUNDIALS 7 is not supported yet")
  else()
    set(_why "SUNDIALS older than 6.0 lacks it")
  endif()
  message(FATAL_ERROR "${_rfem_sundials_api}; ${_why}. Refused:${_refused}")
endif()
rfem_require_package(SUNDIALS libsundials-dev)
find_package(tomlplusplus CONFIG QUIET)
rfem_require_package(tomlplusplus libtomlplusplus-dev)

add_subdirectory(solver)
add_subdirectory(studies)
if(RFEM_BUILD_APP OR RFEM_BUILD_TESTS)
  add_subdirectory(app/view)  # the viewer's GL-free logic; its tests also run without the app
endif()
if(RFEM_BUILD_APP)
  add_subdirectory(app)
endif()
if(RFEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RFEM_BUILD_TESTS OR RFEM_FUZZ)
  add_subdirectory(tests/fuzz)  # the fuzzer (RFEM_FUZZ) or its replay of the corpus (ctest)
endif()
if(RFEM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(RFEM_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(RFEM_INSTALL)
  include(cmake/install.cmake)
endif()

# RFEM_UNITY_LIBRARIES: every static library of this project (those compiled with its warnings;
# not the third-party code such as the ImGui backends or the glad loader) under dir.
function(rfem_unity_libraries dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    get_target_property(links ${target} LINK_LIBRARIES)
    if(type STREQUAL "STATIC_LIBRARY" AND "${links}" MATCHES "rfem_warnings")
      set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${RFEM_UNITY_LIBRARY_BATCH})
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdir IN LISTS subdirs)
    rfem_unity_libraries(${subdir})
  endforeach()
endfunction()
if(RFEM_UNITY_LIBRARIES)
  rfem_unity_libraries(${PROJECT_SOURCE_DIR})
endif()
