# The Python analysis package (python/unjam): unittest suite on synthetic ensembles, ~30 s.
add_test(NAME python_unittest
         COMMAND /usr/bin/python3 -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}
                 -t ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_unittest PROPERTIES
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/python;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1"
  LABELS python
  TIMEOUT 300)
