unjam_add_test(solver_tests
  SOURCES local_law_test.cpp single_disk_test.cpp column_test.cpp pile_test.cpp determinism_test.cpp nlgs_test.cpp sweep_test.cpp moreau_jean_test.cpp
  LIBS unjam_solver LABELS solver)
