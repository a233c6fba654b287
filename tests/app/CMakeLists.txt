# The executables and their libraries (app/): the command line end to end, the CSV and its
# number formatting, plot axes, drawing, rendering, rfem bench.
if(TARGET rfem)  # the command line end to end; absent with RFEM_BUILD_APP=OFF
  rfem_test(real_time_ratio_test LIBS rfem_cli)  # the run summary's speed in words
  # long: the modal truncation report (two stiff DOPRI5 runs); timed: the memory estimate against
  # the peak resident set (a measurement, which ASan inflates)
  rfem_test(cli_test LONG "^Cli\\.ModalRunReportsItsTruncationError$" TIMED "^Cli\\.PreflightMemoryMatchesThePeakResidentSet$"
            DEPENDS rfem)
  rfem_test(advise_cli_test DEPENDS rfem)  # rfem advise end to end, and the run's adequacy warnings
  rfem_test(static_cli_test DEPENDS rfem)  # solver.method = "static" end to end
endif()

if(TARGET rfem_draw)  # the app's libraries; absent with RFEM_BUILD_APP=OFF
  rfem_test(nice_ticks_test LIBS rfem_plot)
  rfem_test(manipulator_draw_list_test LIBS rfem_draw)
  rfem_test(camera_frames_test LIBS rfem_draw)  # framing at any n and length; the camera's frames
  rfem_test(link_fields_test LIBS rfem_draw)  # the colour fields from the SDE forces
endif()
if(TARGET rfem_headless)  # absent with RFEM_BUILD_GRAPHICS=OFF (e.g. the asan preset)
  # the provenance text chunks of every PNG, checked against zlib's CRC
  find_package(ZLIB REQUIRED)
  rfem_test(png_text_test LIBS rfem_headless ZLIB::ZLIB)
endif()
if(TARGET rfem_draw AND RFEM_TEST_GL)
  # Rendering: run under OSMesa, so they pass with DISPLAY unset.
  rfem_test(renderer_test LIBS rfem_renderer rfem_headless LABELS gl)
  rfem_test(snapshot_scene_test LIBS rfem_offscreen LABELS gl TIMED "^SnapshotPerformance\\."
            DEFINITIONS RFEM_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden" DEPENDS rfem)
  rfem_test(snapshot_cli_test LIBS rfem_headless LABELS gl DEPENDS rfem)
  # the work-precision chart by its pixels: legend, floor, predicted instability, caption
  rfem_test(bench_charts_test LIBS rfem_bench_charts LABELS gl)
  rfem_test(snapshot_video_test LIBS rfem_headless LABELS gl DEPENDS rfem)  # --video through ffmpeg (skips without it)
endif()

# rfem sweep end to end: rows against single runs, bad specs, MPI ranks against one thread (it
# draws its chart: gl)
if(TARGET rfem AND RFEM_TEST_GL)
  set(sweep_mpi "")
  if(RFEM_SWEEP_WITH_MPI)
    set(sweep_mpi RFEM_SWEEP_MPI)
  endif()
  rfem_test(sweep_cli_test LIBS rfem_studies LABELS gl DEFINITIONS ${sweep_mpi} DEPENDS rfem)
  rfem_test(verify_cli_test LABELS gl DEPENDS rfem)  # rfem verify: its chart is rendered offscreen
endif()

# The CSV and its number formatting (the app's output library).

# rfem bench: the log axis of its charts, the command end to end (its engine: tests/studies).
if(TARGET rfem_plot)
  rfem_test(log_axis_test LIBS rfem_plot)
  if(RFEM_TEST_GL AND RFEM_TEST_TIMED)  # it renders the charts and times CPU budgets
    rfem_test(bench_cli_test LIBS rfem_headless rfem_studies LABELS gl timed DEPENDS rfem)
  endif()
endif()
