add_executable(unjam main.cpp run_commands.cpp inspect_command.cpp measure_command.cpp
                     ensemble_commands.cpp columns_command.cpp
                     convert_command.cpp)
target_link_libraries(unjam PRIVATE unjam_run CLI11::CLI11 fmt::fmt MPI::MPI_CXX)
target_compile_definitions(unjam PRIVATE UNJAM_PYTHON_DIR="${PROJECT_SOURCE_DIR}/python")
