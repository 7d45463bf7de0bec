add_library(unjam_run child_process.cpp movie.cpp ensemble.cpp ensemble_plan.cpp ensemble_progress.cpp interrupt.cpp one_line_sink.cpp pile_start.cpp progress.cpp run.cpp run_directory.cpp run_events.cpp run_files.cpp run_lock.cpp run_loop.cpp run_state.cpp terminal_line.cpp)
target_include_directories(unjam_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(unjam_run PUBLIC unjam_config unjam_io spdlog::spdlog fmt::fmt)
# git_revision.hpp (UNJAM_GIT_REVISION) is rewritten at every build when the revision changed.
set(UNJAM_REVISION_DIR ${CMAKE_BINARY_DIR}/generated CACHE INTERNAL "git_revision.hpp's directory")
add_custom_target(unjam_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${UNJAM_REVISION_DIR}/git_revision.hpp -P ${PROJECT_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${UNJAM_REVISION_DIR}/git_revision.hpp)
add_dependencies(unjam_run unjam_git_revision)
target_include_directories(unjam_run PRIVATE ${UNJAM_REVISION_DIR})
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
target_compile_definitions(unjam_run PRIVATE UNJAM_VERSION="${PROJECT_VERSION}"
  UNJAM_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type}} -ffp-contract=off")
