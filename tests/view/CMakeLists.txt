# The viewer (app/view): its logic without GL (hand-off between threads, camera, playback,
# editing), and the real window.
foreach(view_test solver_handoff_test solver_handoff_stress_test orbit_camera_input_test profile_editor_test
                  viewer_logic_test text_wrap_test run_overlays_test)
  rfem_test(${view_test} LIBS rfem_view_logic)
endforeach()

# The hand-off tests once more under ThreadSanitizer (ctest -R ThreadSanitizer): a race or a
# lock-order inversion in the viewer's threads fails them.
if(TARGET rfem_view_handoff_tsan)
  foreach(view_test solver_handoff_test solver_handoff_stress_test)
    add_executable(${view_test}_tsan ${view_test}.cpp)
    target_link_libraries(${view_test}_tsan PRIVATE rfem_view_handoff_tsan rfem_warnings GTest::gtest_main)
    target_include_directories(${view_test}_tsan PRIVATE ${PROJECT_SOURCE_DIR}/solver/src ${PROJECT_SOURCE_DIR}/tests)
    target_compile_definitions(${view_test}_tsan PRIVATE RFEM_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
    gtest_discover_tests(${view_test}_tsan TEST_PREFIX "ThreadSanitizer." DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS unit ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1 second_deadlock_stack=1")
  endforeach()
endif()

# The viewer in a real window (needs xvfb-run; the test skips itself without it).
if(TARGET rfem_view_ui AND RFEM_TEST_GL)
  rfem_test(viewer_window_test LIBS rfem_headless LABELS gl PROPERTIES TIMEOUT 600 DEPENDS rfem)
endif()
