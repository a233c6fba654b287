# The rfem executable: batch runs and headless snapshots; the viewer joins here.
find_package(CLI11 CONFIG QUIET)
rfem_require_package(CLI11 libcli11-dev)

add_subdirectory(render)
add_subdirectory(plot)

# Output plumbing shared by the subcommands (and tests): atomic files, trace CSV.
add_library(rfem_app_io STATIC atomic_file.cpp trace_csv.cpp)
target_include_directories(rfem_app_io PUBLIC .)
target_link_libraries(rfem_app_io PUBLIC rfem_solver PRIVATE rfem_warnings)

# Offscreen pictures (OSMesa): the 3D view and the ImGui tip-trace panel.
add_library(rfem_offscreen STATIC offscreen_images.cpp)
target_include_directories(rfem_offscreen PUBLIC .)
target_link_libraries(rfem_offscreen PUBLIC rfem_renderer rfem_headless rfem_plot rfem_imgui_opengl3
                                     PRIVATE rfem_warnings)

add_executable(rfem
  main.cpp
  run_command.cpp
  snapshot_command.cpp
)
target_include_directories(rfem PRIVATE .)
target_link_libraries(rfem PRIVATE rfem_solver rfem_app_io rfem_offscreen rfem_draw rfem_warnings CLI11::CLI11)
