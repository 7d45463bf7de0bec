# Fuzz targets of every reader of user files: the configuration parsers, the HDF5 snapshot
# reader, the checkpoint reader. With UNJAM_FUZZ=ON (clang, scripts/fuzz.sh) they are libFuzzer
# programs with AddressSanitizer and UBSan; otherwise each replays the seed corpus
# (fuzz/corpus/<target>) once, as the ctest fuzz_replay_<target> (label fuzz).
option(UNJAM_FUZZ "Build the fuzz targets with libFuzzer (clang; see scripts/fuzz.sh)" OFF)
set(fuzz_libs_config unjam_config)
set(fuzz_libs_snapshot unjam_hdf5)
set(fuzz_libs_checkpoint unjam_restart)
foreach(target config snapshot checkpoint)
  if(UNJAM_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${target} fuzz_${target}.cpp replay_main.cpp)
  endif()
  target_link_libraries(fuzz_${target} PRIVATE ${fuzz_libs_${target}} unjam_files)
  if(UNJAM_FUZZ)
    # A bounded run: new inputs go to the build tree, the seed corpus is only read.
    set(found ${CMAKE_CURRENT_BINARY_DIR}/found-${target})
    file(MAKE_DIRECTORY ${found})
    add_test(NAME fuzz_run_${target}
             COMMAND fuzz_${target} -max_total_time=20 -print_final_stats=1 ${found}
                     ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz_run_${target} PROPERTIES LABELS fuzz TIMEOUT 120)
  else()
    add_test(NAME fuzz_replay_${target}
             COMMAND fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz_replay_${target} PROPERTIES LABELS fuzz TIMEOUT 60)
  endif()
endforeach()
