add_executable(unjam main.cpp)
target_link_libraries(unjam PRIVATE unjam_solver CLI11::CLI11 fmt::fmt)
