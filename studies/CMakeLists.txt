# The studies engine and the outputs every front end writes (atomic files, the trace CSV and its
# exact fast decimal formatting: the command line, the viewer and Python write the same bytes).
# The studies: runs of a scene under CPU budgets, their tip traces and errors, the
# reference solutions, records and reports, and the planners over them (rfem bench's
# work-precision study). No GL, no console output: the app prints what it returns.
find_package(Threads REQUIRED)
add_library(rfem_studies STATIC
  src/atomic_file.cpp
  src/decimal_format.cpp
  src/trace_csv.cpp
  src/sha256.cpp
  src/provenance.cpp
  src/record.cpp
  src/plan.cpp
  src/tip_series.cpp
  src/run_spec.cpp
  src/thread_executor.cpp
  src/reference.cpp
  src/report.cpp
  src/convergence.cpp
  src/progress.cpp
  src/family_run.cpp
  src/work_precision.cpp
  src/sweep_plan.cpp
  src/sweep_metrics.cpp
  src/sweep_csv.cpp
  src/sweep_study.cpp
  src/sweep_store.cpp
  src/sweep_local.cpp
  src/error_budget.cpp
  src/advisor.cpp
  src/scene_edit.cpp
  src/verify.cpp
)
target_include_directories(rfem_studies PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rfem_studies PUBLIC rfem_solver Threads::Threads PRIVATE $<BUILD_INTERFACE:rfem_warnings>)
target_compile_definitions(rfem_studies PRIVATE RFEM_VERSION="${PROJECT_VERSION}")
add_library(rfem::studies ALIAS rfem_studies)
