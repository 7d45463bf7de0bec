add_library(unjam_model disks.cpp box.cpp)
target_include_directories(unjam_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(unjam_model PUBLIC unjam_core)
