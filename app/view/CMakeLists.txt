# The viewer's logic without GL or ImGui: the solver hand-off and worker, camera input, playback,
# profile edits and model checks. Built whenever the tests are, also with RFEM_BUILD_APP=OFF,
# so that sanitizer builds (e.g. -DRFEM_SANITIZE=thread) can test the threads alone.
set(_view_logic_sources
  solver_handoff.cpp
  solver_worker.cpp
  orbit_camera_input.cpp
  playback.cpp
  profile_editing.cpp
  model_checks.cpp
  method_step.cpp
  viewer_state.cpp
)
find_package(Threads REQUIRED)
add_library(rfem_view_logic STATIC ${_view_logic_sources})
target_include_directories(rfem_view_logic PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(rfem_view_logic PUBLIC rfem_solver Threads::Threads PRIVATE rfem_warnings)

# The same, instrumented by ThreadSanitizer, for the hand-off tests (CMakeLists.txt, RFEM_TSAN_TESTS)
if(RFEM_TSAN_TESTS AND NOT RFEM_SANITIZE AND RFEM_BUILD_TESTS)
  add_library(rfem_view_logic_tsan STATIC ${_view_logic_sources})
  target_include_directories(rfem_view_logic_tsan PUBLIC ${PROJECT_SOURCE_DIR}/app)
  target_compile_options(rfem_view_logic_tsan PUBLIC -fsanitize=thread -fno-omit-frame-pointer -g)
  target_link_options(rfem_view_logic_tsan PUBLIC -fsanitize=thread)
  target_link_libraries(rfem_view_logic_tsan PUBLIC rfem_solver Threads::Threads PRIVATE rfem_warnings)
endif()
