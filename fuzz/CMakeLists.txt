# Fuzz targets of every reader of user files: the configuration parsers, the checkpoint reader,
# the checksum header of HDF5 files (the gate before libhdf5), the HDF5 snapshot and
# contact-problem readers (fed valid files written from a fuzzed script, hdf5_script.hpp). With
# UNJAM_FUZZ=ON (clang, scripts/fuzz.sh) they are libFuzzer programs with AddressSanitizer and
# UBSan; otherwise each replays the seed corpus (fuzz/corpus/<target>) once, as the ctest
# fuzz_replay_<target> (label fuzz). fuzz_seeds writes the HDF5 targets' seeds from pile files.
option(UNJAM_FUZZ "Build the fuzz targets with libFuzzer (clang; see scripts/fuzz.sh)" OFF)
set(fuzz_targets config checkpoint hdf5_header snapshot problem_dump)
set(fuzz_libs_config unjam_config)
set(fuzz_libs_checkpoint unjam_restart)
set(fuzz_libs_hdf5_header unjam_hdf5)
set(fuzz_libs_snapshot unjam_hdf5)
set(fuzz_libs_problem_dump unjam_hdf5)
foreach(target ${fuzz_targets})
  if(UNJAM_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${target} fuzz_${target}.cpp replay_main.cpp)
    add_test(NAME fuzz_replay_${target}
             COMMAND fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz_replay_${target} PROPERTIES LABELS fuzz TIMEOUT 60)
  endif()
  target_link_libraries(fuzz_${target} PRIVATE ${fuzz_libs_${target}} unjam_files)
endforeach()
add_executable(fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(fuzz_seeds PRIVATE unjam_hdf5)
if(NOT UNJAM_FUZZ)
  # The HDF5 targets' script writer gives back the pile it was made from (fuzz_seeds checks).
  add_test(NAME fuzz_seeds_round_trip
           COMMAND fuzz_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds
                   ${PROJECT_SOURCE_DIR}/tests/io/data/legacy_three_disks.h5)
  set_tests_properties(fuzz_seeds_round_trip PROPERTIES LABELS fuzz TIMEOUT 60)
endif()
