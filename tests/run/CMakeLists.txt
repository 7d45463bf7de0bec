# The run layer's pure parts: the plan of an ensemble and its index, the ensemble's ETA.
unjam_add_test(run_tests SOURCES ensemble_plan_test.cpp ensemble_progress_test.cpp
               run_directory_test.cpp one_line_sink_test.cpp run_state_test.cpp LIBS unjam_run
               LABELS run)
