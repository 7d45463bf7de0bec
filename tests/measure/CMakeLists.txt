unjam_add_test(measure_tests
  SOURCES fabric_test.cpp stress_test.cpp surface_test.cpp critical_test.cpp networks_test.cpp
          coordination_test.cpp sample_test.cpp accumulated_slip_test.cpp
  LIBS unjam_measure LABELS measure)
# Settles a 300-disk pile with the engine (a few seconds): needs the protocols layer's placement.
unjam_add_test(measure_pile_tests SOURCES real_pile_test.cpp
  LIBS unjam_measure unjam_protocols unjam_solver LABELS measure)
