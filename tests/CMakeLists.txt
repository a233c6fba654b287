# Tests mirror the solver's sources; each file is one GoogleTest executable run by ctest.
find_package(GTest CONFIG QUIET)
rfem_require_package(GTest libgtest-dev)
include(GoogleTest)

function(rfem_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE rfem_solver rfem_warnings GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/solver/src .)
  target_compile_definitions(${name} PRIVATE RFEM_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
  if(TARGET rfem)  # absent with RFEM_BUILD_APP=OFF (e.g. sanitizer builds of the solver)
    target_compile_definitions(${name} PRIVATE RFEM_BINARY="$<TARGET_FILE:rfem>")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${ARGN})
endfunction()

rfem_test(link_division_test)
rfem_test(joint_profile_test)
rfem_test(base_motion_test)
rfem_test(kinetic_terms_test)
rfem_test(elastic_terms_test)
rfem_test(rotation_vector_test)
rfem_test(exact_sde_test)
rfem_test(exact_dynamics_test)
# a few seconds: label "long", so that `ctest -LE long` leaves it out
rfem_test(exact_convergence_test LABELS long)
rfem_test(equations_of_motion_test)
rfem_test(statics_test)
rfem_test(frequencies_test)
rfem_test(rotating_beam_test)
rfem_test(dynamics_test)
rfem_test(newton_system_test)
rfem_test(integrators_test)
rfem_test(integrator_collocation_test)
rfem_test(real_complex_eigen_test)
rfem_test(scene_loader_test)
rfem_test(toml_shield_test)
# toml++'s own tables, header-only as in the solver (solver/CMakeLists.txt)
target_include_directories(toml_shield_test SYSTEM PRIVATE $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(toml_shield_test PRIVATE TOML_HEADER_ONLY=1)
if(TARGET rfem)  # the command line end to end; absent with RFEM_BUILD_APP=OFF
  rfem_test(cli_test)
  add_dependencies(cli_test rfem)
endif()

if(TARGET rfem_draw)  # the app's libraries; absent with RFEM_BUILD_APP=OFF
rfem_test(nice_ticks_test)
target_link_libraries(nice_ticks_test PRIVATE rfem_plot)
rfem_test(manipulator_draw_list_test)
target_link_libraries(manipulator_draw_list_test PRIVATE rfem_draw)
endif()
if(TARGET rfem_draw AND RFEM_TEST_GL)
# Rendering: run under OSMesa, so they pass with DISPLAY unset.
rfem_test(renderer_test)
target_link_libraries(renderer_test PRIVATE rfem_renderer rfem_headless)
rfem_test(snapshot_scene_test)
target_link_libraries(snapshot_scene_test PRIVATE rfem_offscreen)
target_compile_definitions(snapshot_scene_test PRIVATE RFEM_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
add_dependencies(snapshot_scene_test rfem)
rfem_test(snapshot_cli_test)
target_link_libraries(snapshot_cli_test PRIVATE rfem_headless)
add_dependencies(snapshot_cli_test rfem)
endif()

# The viewer's logic (app/view, no GL): hand-off between threads, camera, playback, editing.
foreach(view_test solver_handoff_test solver_handoff_stress_test orbit_camera_input_test profile_editor_test
                  viewer_logic_test)
  rfem_test(${view_test})
  target_link_libraries(${view_test} PRIVATE rfem_view_logic)
endforeach()

# The hand-off tests once more under ThreadSanitizer (ctest -R ThreadSanitizer): a race or a
# lock-order inversion in the viewer's threads fails them.
if(TARGET rfem_view_handoff_tsan)
  foreach(view_test solver_handoff_test solver_handoff_stress_test)
    add_executable(${view_test}_tsan ${view_test}.cpp)
    target_link_libraries(${view_test}_tsan PRIVATE rfem_view_handoff_tsan rfem_warnings GTest::gtest_main)
    target_include_directories(${view_test}_tsan PRIVATE ${PROJECT_SOURCE_DIR}/solver/src .)
    target_compile_definitions(${view_test}_tsan PRIVATE RFEM_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
    gtest_discover_tests(${view_test}_tsan TEST_PREFIX "ThreadSanitizer." DISCOVERY_TIMEOUT 60
                         PROPERTIES ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1 second_deadlock_stack=1")
  endforeach()
endif()

# The viewer in a real window (needs xvfb-run; the test skips itself without it).
if(TARGET rfem_view_ui AND RFEM_TEST_GL)
  rfem_test(viewer_window_test TIMEOUT 600)
  target_link_libraries(viewer_window_test PRIVATE rfem_headless)
  add_dependencies(viewer_window_test rfem)
endif()

# The CSV and its number formatting (the app's output library).
if(TARGET rfem_app_io)
  rfem_test(decimal_format_test)
  target_link_libraries(decimal_format_test PRIVATE rfem_app_io)
  rfem_test(trace_csv_test)
  target_link_libraries(trace_csv_test PRIVATE rfem_app_io)
endif()

# The studies engine (studies/): records and their CSV, the sweep plan, the thread pool and
# the work-precision planner (over a fake executor).
foreach(studies_test studies_record_test studies_executor_test studies_work_precision_test)
  rfem_test(${studies_test})
  target_link_libraries(${studies_test} PRIVATE rfem_studies)
endforeach()

# rfem bench: the log axis of its charts, the command end to end.
if(TARGET rfem_plot)
  rfem_test(log_axis_test)
  target_link_libraries(log_axis_test PRIVATE rfem_plot)
  if(RFEM_TEST_GL AND RFEM_TEST_TIMED)  # it renders the charts and times CPU budgets
    rfem_test(bench_cli_test)
    target_link_libraries(bench_cli_test PRIVATE rfem_headless)
    add_dependencies(bench_cli_test rfem)
  endif()
endif()
