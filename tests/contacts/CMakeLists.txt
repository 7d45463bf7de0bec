unjam_add_test(contacts_tests
  SOURCES broad_phase_test.cpp warm_start_test.cpp contact_detection_test.cpp world_test.cpp
          world_check_test.cpp
  LIBS unjam_contacts LABELS contacts)
