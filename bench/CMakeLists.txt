# Benchmarks: timed programs, not tests (never run by ctest). See bench/README.md.
if(TARGET unjam_io AND TARGET unjam_protocols)
  add_executable(engine_bench engine_bench.cpp bench_pile.cpp)
  target_link_libraries(engine_bench PRIVATE unjam_io unjam_protocols unjam_solver CLI11::CLI11
                                             fmt::fmt)
  target_compile_definitions(engine_bench PRIVATE UNJAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
if(TARGET unjam_io AND TARGET unjam_protocols)
  add_executable(hard_problems hard_problems.cpp bench_pile.cpp)
  target_link_libraries(hard_problems PRIVATE unjam_io unjam_protocols unjam_solver CLI11::CLI11
                                              fmt::fmt)
  target_compile_definitions(hard_problems PRIVATE UNJAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
