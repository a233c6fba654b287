# The viewer's logic without GL or ImGui: the solver hand-off and worker, camera input, playback,
# profile edits and model checks. Built whenever the tests are, also with RFEM_BUILD_APP=OFF,
# so that sanitizer builds (e.g. -DRFEM_SANITIZE=thread) can test the threads alone.
# Pure pieces (no threads): model figures and warnings, profile edits, camera input.
add_library(rfem_view_figures STATIC model_checks.cpp profile_editing.cpp orbit_camera_input.cpp text_wrap.cpp)
target_include_directories(rfem_view_figures PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(rfem_view_figures PUBLIC rfem_solver PRIVATE rfem_warnings)

# The threaded hand-off and the state around it
set(_view_handoff_sources solver_handoff.cpp solver_worker.cpp)
find_package(Threads REQUIRED)
add_library(rfem_view_logic STATIC ${_view_handoff_sources} playback.cpp run_overlays.cpp viewer_state.cpp)
target_include_directories(rfem_view_logic PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(rfem_view_logic PUBLIC rfem_view_figures rfem_solver Threads::Threads PRIVATE rfem_warnings)

# The hand-off instrumented by ThreadSanitizer, for its tests (CMakeLists.txt, RFEM_TSAN_TESTS)
if(RFEM_TSAN_TESTS AND NOT RFEM_SANITIZE AND RFEM_BUILD_TESTS)
  add_library(rfem_view_handoff_tsan STATIC ${_view_handoff_sources})
  target_include_directories(rfem_view_handoff_tsan PUBLIC ${PROJECT_SOURCE_DIR}/app)
  target_compile_options(rfem_view_handoff_tsan PUBLIC -fsanitize=thread -fno-omit-frame-pointer -g)
  target_link_options(rfem_view_handoff_tsan PUBLIC -fsanitize=thread)
  target_link_libraries(rfem_view_handoff_tsan PUBLIC rfem_view_figures rfem_solver Threads::Threads PRIVATE rfem_warnings)
endif()
