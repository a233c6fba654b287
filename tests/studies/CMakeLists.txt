# The studies engine (studies/): records and their CSV, the sweep plan, the thread pool and
# the work-precision planner (over a fake executor).
rfem_test(studies_record_test LIBS rfem_studies)
rfem_test(bench_report_test LIBS rfem_studies)  # the summary: the reference floor, predicted instability
# what made an output: version, scene hash, overrides, settings (provenance.hpp)
rfem_test(provenance_test LIBS rfem_studies)
rfem_test(studies_executor_test LIBS rfem_studies)
rfem_test(studies_work_precision_test LIBS rfem_studies)
# the outputs: the trace CSV, its number formatting, and the pre-flight estimate measured against runs and their CSV
rfem_test(decimal_format_test LIBS rfem_studies)
rfem_test(trace_csv_test LIBS rfem_studies)
rfem_test(preflight_test LIBS rfem_studies)
# rfem sweep's engine: specs, the [*] key, metrics, resuming
rfem_test(sweep_test LIBS rfem_studies)
# the error budget and rfem advise (its long cases: the paper's maneuvers over 30-60 s)
rfem_test(advisor_test LIBS rfem_studies LONG "^AdvisorLong\\.")
rfem_test(verify_test LIBS rfem_studies)
