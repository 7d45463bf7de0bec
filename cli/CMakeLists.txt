add_executable(unjam main.cpp run_commands.cpp inspect_command.cpp measure_command.cpp)
target_link_libraries(unjam PRIVATE unjam_run CLI11::CLI11 fmt::fmt)
