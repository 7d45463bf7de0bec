unjam_add_test(model_tests SOURCES disks_test.cpp box_test.cpp LIBS unjam_model LABELS model)
