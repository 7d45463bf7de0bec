unjam_add_test(core_tests SOURCES rng_test.cpp state_hash_test.cpp LIBS unjam_core LABELS core)
