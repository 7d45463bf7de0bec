unjam_add_test(measure_tests
  SOURCES fabric_test.cpp stress_test.cpp surface_test.cpp critical_test.cpp networks_test.cpp
          coordination_test.cpp sample_test.cpp
  LIBS unjam_measure LABELS measure)
