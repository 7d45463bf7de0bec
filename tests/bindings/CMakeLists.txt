# The Python engine (python/bindings + python/unjam) against the program of the same build:
# unittest by Debian's python3, label python, a few tens of seconds on tiny piles.
if(TARGET unjam_python)
  add_test(NAME python_engine
           COMMAND /usr/bin/python3 -m unittest discover -v -s ${CMAKE_CURRENT_SOURCE_DIR}
                   -t ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_engine PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/python;UNJAM_BUILD_DIR=${PROJECT_BINARY_DIR};UNJAM=$<TARGET_FILE:unjam>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1"
    LABELS python TIMEOUT 600)
endif()
