add_library(unjam_core rng.cpp state_hash.cpp)
target_include_directories(unjam_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
