# The rfem executable: batch runs now; the viewer and snapshots join here.
find_package(CLI11 CONFIG QUIET)
rfem_require_package(CLI11 libcli11-dev)

add_executable(rfem
  main.cpp
  run_command.cpp
  atomic_file.cpp
  trace_csv.cpp
)
target_include_directories(rfem PRIVATE .)
target_link_libraries(rfem PRIVATE rfem_solver rfem_warnings CLI11::CLI11)
