add_library(unjam_core rng.cpp round_trip_text.cpp state_hash.cpp)
target_include_directories(unjam_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
