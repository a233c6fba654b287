# Google Benchmark executable: build/bin/rfem_benchmarks (not run by ctest: timings are
# measured, not asserted).
find_package(benchmark CONFIG QUIET)
rfem_require_package(benchmark libbenchmark-dev)
add_executable(rfem_benchmarks rfem_benchmarks.cpp)
target_link_libraries(rfem_benchmarks PRIVATE rfem_solver rfem_warnings benchmark::benchmark)
target_include_directories(rfem_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)  # the Newton systems
target_compile_definitions(rfem_benchmarks PRIVATE RFEM_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")

# rfem sweep: a point against its bare run (the per-point overhead)
if(TARGET rfem_studies)
  add_executable(rfem_sweep_benchmarks sweep_benchmarks.cpp)
  target_link_libraries(rfem_sweep_benchmarks PRIVATE rfem_studies rfem_warnings benchmark::benchmark)
  target_compile_definitions(rfem_sweep_benchmarks PRIVATE RFEM_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
endif()
