# Process-level tests of the unjam program, as a user runs it (Python unittest driving the binary).
foreach(suite test_runs test_resume test_ensembles test_columns test_trust test_everyday test_conventions
              test_visual)
  add_test(NAME cli_${suite} COMMAND /usr/bin/python3 -m unittest -v ${suite}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(cli_${suite} PROPERTIES LABELS cli TIMEOUT 900
    ENVIRONMENT "UNJAM=$<TARGET_FILE:unjam>;PYTHONPATH=${PROJECT_SOURCE_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
endforeach()

# The paper-size validation: opt-in (scripts/test.sh --long), about 5 minutes.
add_test(NAME cli_test_paper_size COMMAND /usr/bin/python3 -m unittest -v test_paper_size
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli_test_paper_size PROPERTIES LABELS "cli;long" TIMEOUT 1800
                     ENVIRONMENT "UNJAM=$<TARGET_FILE:unjam>;PYTHONDONTWRITEBYTECODE=1")
