add_library(unjam_run child_process.cpp movie.cpp ensemble.cpp ensemble_plan.cpp ensemble_progress.cpp interrupt.cpp one_line_sink.cpp pile_start.cpp progress.cpp run.cpp run_directory.cpp run_events.cpp run_files.cpp run_lock.cpp run_loop.cpp run_state.cpp terminal_line.cpp)
target_include_directories(unjam_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(unjam_run PUBLIC unjam_config unjam_io spdlog::spdlog fmt::fmt)
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE UNJAM_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
target_compile_definitions(unjam_run PRIVATE UNJAM_VERSION="${PROJECT_VERSION}"
  UNJAM_GIT_REVISION="${UNJAM_GIT_REVISION}"
  UNJAM_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type}} -ffp-contract=off")
