# Google Benchmark executable: build/bin/rfem_benchmarks (not run by ctest: timings are
# measured, not asserted).
find_package(benchmark CONFIG QUIET)
rfem_require_package(benchmark libbenchmark-dev)
add_executable(rfem_benchmarks rfem_benchmarks.cpp)
target_link_libraries(rfem_benchmarks PRIVATE rfem_solver rfem_warnings benchmark::benchmark)
target_include_directories(rfem_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)  # the Newton systems
target_compile_definitions(rfem_benchmarks PRIVATE RFEM_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
