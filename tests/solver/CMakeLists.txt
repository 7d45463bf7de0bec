unjam_add_test(solver_tests
  SOURCES accelerated_test.cpp local_law_test.cpp single_disk_test.cpp slip_test.cpp column_test.cpp pile_test.cpp determinism_test.cpp nlgs_test.cpp sweep_test.cpp moreau_jean_test.cpp
  LIBS unjam_solver LABELS solver)

# The golden hash at -O0 too (STYLE.md: the bits must not depend on the optimisation level):
# the determinism test and every source of the layers it runs, compiled again at -O0 into one
# executable of this build, so CI needs no second build tree. Source options (the AVX kernel's
# -mavx) and definitions are taken from the libraries, whatever files they hold.
set(o0_sources determinism_test.cpp)
set(o0_definitions)
foreach(lib unjam_core unjam_model unjam_contacts unjam_solver)
  get_target_property(lib_sources ${lib} SOURCES)
  get_target_property(lib_dir ${lib} SOURCE_DIR)
  get_target_property(lib_definitions ${lib} COMPILE_DEFINITIONS)
  if(lib_definitions)
    list(APPEND o0_definitions ${lib_definitions})
  endif()
  foreach(source ${lib_sources})
    cmake_path(ABSOLUTE_PATH source BASE_DIRECTORY ${lib_dir})
    get_source_file_property(options ${source} DIRECTORY ${lib_dir} COMPILE_OPTIONS)
    if(options)
      set_source_files_properties(${source} PROPERTIES COMPILE_OPTIONS "${options}")
    endif()
    list(APPEND o0_sources ${source})
  endforeach()
endforeach()
add_executable(solver_determinism_O0 ${o0_sources})
target_compile_options(solver_determinism_O0 PRIVATE -O0)
target_compile_definitions(solver_determinism_O0 PRIVATE ${o0_definitions})
foreach(lib unjam_core unjam_model unjam_contacts unjam_solver)
  target_include_directories(solver_determinism_O0 PRIVATE
                             $<TARGET_PROPERTY:${lib},INCLUDE_DIRECTORIES>)
endforeach()
target_link_libraries(solver_determinism_O0 PRIVATE GTest::gtest_main)
gtest_discover_tests(solver_determinism_O0 DISCOVERY_TIMEOUT 60 TEST_SUFFIX .O0
                     PROPERTIES LABELS "solver;O0")

# Contact problems captured from quick-preset tilts (tests/solver/data), read through the
# problem dump of the io layer, and the Anderson mixing on them and on a column.
unjam_add_test(solver_captured_test
  SOURCES captured_step_test.cpp anderson_test.cpp
  LIBS unjam_solver unjam_hdf5 LABELS solver)
target_compile_definitions(solver_captured_test PRIVATE
                           UNJAM_SOLVER_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
