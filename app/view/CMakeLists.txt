# The viewer's logic without GL or ImGui: the solver hand-off and worker, camera input, playback,
# profile edits and model checks. Built whenever the tests are, also with RFEM_BUILD_APP=OFF,
# so that sanitizer builds (e.g. -DRFEM_SANITIZE=thread) can test the threads alone.
add_library(rfem_view_logic STATIC
  solver_handoff.cpp
  solver_worker.cpp
  orbit_camera_input.cpp
  playback.cpp
  profile_editing.cpp
  model_checks.cpp
  method_step.cpp
  viewer_state.cpp
)
target_include_directories(rfem_view_logic PUBLIC ${PROJECT_SOURCE_DIR}/app)
find_package(Threads REQUIRED)
target_link_libraries(rfem_view_logic PUBLIC rfem_solver Threads::Threads PRIVATE rfem_warnings)
