# The rfem executable: batch runs and headless snapshots; the viewer joins here.
find_package(CLI11 CONFIG QUIET)
rfem_require_package(CLI11 libcli11-dev)

add_subdirectory(render)
add_subdirectory(plot)


# The command line of both executables, and `rfem run`.
add_library(rfem_cli STATIC command_line.cpp run_command.cpp adequacy_report.cpp advise_command.cpp modal_truncation.cpp real_time_ratio.cpp)
target_include_directories(rfem_cli PUBLIC .)
target_link_libraries(rfem_cli PUBLIC CLI11::CLI11 rfem_solver rfem_draw rfem_studies PRIVATE rfem_warnings)

# rfem, without GL, runs `rfem run` and execs rfem-graphics (below) for the subcommands that
# draw (snapshot, view, bench). So a run never loads the GL libraries (OSMesa pulls in LLVM),
# whose ~400 000 relocations alone cost ~60 ms of CPU; and rfem can be linked statically, which
# saves the dynamic loader's ~3 ms more. A spin-up run is then ~8 ms of CPU in all.
option(RFEM_STATIC_RUN "Link the rfem executable statically (fastest start)" ON)
add_executable(rfem main.cpp)
target_link_libraries(rfem PRIVATE rfem_cli rfem_warnings)
if(RFEM_STATIC_RUN AND NOT RFEM_SANITIZE)
  # without the unused sections the static image has ~17 fewer pages to fault in at start
  target_link_options(rfem PRIVATE -static -Wl,--gc-sections)
endif()

if(NOT RFEM_BUILD_GRAPHICS)
  return()  # rfem alone: `rfem run` (the sanitizer builds test it so)
endif()

# Offscreen pictures (OSMesa): the 3D view and the ImGui tip-trace panel.
add_library(rfem_offscreen STATIC offscreen_images.cpp video/video_encoder.cpp)
target_include_directories(rfem_offscreen PUBLIC .)
target_link_libraries(rfem_offscreen PUBLIC rfem_renderer rfem_headless rfem_plot rfem_imgui_opengl3
                                     PRIVATE rfem_warnings)

# The charts of rfem bench (its study is in studies/).
add_library(rfem_bench_charts STATIC bench/bench_charts.cpp)
target_link_libraries(rfem_bench_charts PUBLIC rfem_studies rfem_offscreen PRIVATE rfem_warnings)

# rfem sweep: its chart, and its spread over MPI ranks when CMake finds MPI (Debian:
# libopenmpi-dev); only rfem-sweep (below) links it, so `rfem run` never loads MPI.
option(RFEM_WITH_MPI "rfem sweep across MPI ranks, when MPI is found" ON)
if(RFEM_WITH_MPI)
  find_package(MPI COMPONENTS C QUIET)
endif()
if(MPI_C_FOUND)
  add_library(rfem_sweep_mpi STATIC sweep/sweep_mpi.cpp)
  target_link_libraries(rfem_sweep_mpi PUBLIC rfem_studies MPI::MPI_C PRIVATE rfem_warnings)
  # the C API from C++: without the deprecated C++ bindings its header would pull in
  target_compile_definitions(rfem_sweep_mpi PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  message(STATUS "rfem sweep: with MPI (${MPI_C_LIBRARIES})")
  set(RFEM_SWEEP_WITH_MPI ON CACHE INTERNAL "rfem sweep was built with MPI (for the tests)")
else()
  add_library(rfem_sweep_mpi STATIC sweep/sweep_mpi_absent.cpp)
  target_link_libraries(rfem_sweep_mpi PUBLIC rfem_studies PRIVATE rfem_warnings)
  message(STATUS "rfem sweep: without MPI (libopenmpi-dev not found)")
  set(RFEM_SWEEP_WITH_MPI OFF CACHE INTERNAL "rfem sweep was built with MPI (for the tests)")
endif()
target_include_directories(rfem_sweep_mpi PUBLIC .)
add_library(rfem_sweep_charts STATIC sweep/sweep_charts.cpp)
target_link_libraries(rfem_sweep_charts PUBLIC rfem_studies rfem_offscreen PRIVATE rfem_warnings)

# The interactive viewer (rfem view): GLFW window + Dear ImGui over the shared renderer and
# plot widget. Its GL-free logic, rfem_view_logic, lives in view/CMakeLists.txt.
find_package(glfw3 CONFIG QUIET)
rfem_require_package(glfw3 libglfw3-dev)
# Dear ImGui's GLFW backend (third-party code: compiled without our warning flags)
add_library(rfem_imgui_glfw STATIC /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_glfw.cpp)
target_include_directories(rfem_imgui_glfw PUBLIC /usr/include/imgui/backends)
target_link_libraries(rfem_imgui_glfw PUBLIC PkgConfig::IMGUI glfw)

add_library(rfem_view_ui STATIC
  view/viewer_app.cpp
  view/traces_panel.cpp
  view/profile_editor.cpp
  view/model_panel.cpp
  view/advisor_panel.cpp
  view/scene_files.cpp
)
target_include_directories(rfem_view_ui PUBLIC .)
target_link_libraries(rfem_view_ui
  PUBLIC rfem_view_logic rfem_renderer rfem_plot rfem_studies rfem_imgui_opengl3 rfem_imgui_glfw
  PRIVATE rfem_draw rfem_warnings)

# rfem-graphics: the subcommands that draw, with the GL libraries.
add_executable(rfem-graphics graphics_main.cpp snapshot_command.cpp view_command.cpp bench_command.cpp
                             verify_command.cpp)
# assets/: what the viewer and the snapshots load at run time, found relative to the executable
# as ../share/rfem/assets, where cmake --install puts them (cmake/install.cmake) and where they
# are copied in the build tree
add_custom_target(rfem_assets ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/assets ${PROJECT_BINARY_DIR}/share/rfem/assets
  COMMENT "Copying assets/ beside the binaries")
add_dependencies(rfem-graphics rfem_assets)
target_link_libraries(rfem-graphics PRIVATE rfem_cli rfem_offscreen rfem_view_ui rfem_bench_charts rfem_warnings)
add_dependencies(rfem rfem-graphics)  # `rfem` is complete only with its drawing half

# rfem-sweep: `rfem sweep`, which draws its chart offscreen and links MPI when built with it. An
# executable of its own, so that neither `rfem run` nor rfem-graphics (snapshot, view, bench)
# loads MPI's libraries at start (they add ~4 M instructions, 13 %, to rfem-graphics' start).
add_executable(rfem-sweep sweep_main.cpp sweep_command.cpp)
target_link_libraries(rfem-sweep PRIVATE rfem_cli rfem_sweep_charts rfem_sweep_mpi rfem_warnings)
add_dependencies(rfem rfem-sweep)
