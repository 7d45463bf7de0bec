unjam_add_test(protocols_test SOURCES deposition_test.cpp protocol_runner_test.cpp
               LIBS unjam_protocols LABELS protocols)
