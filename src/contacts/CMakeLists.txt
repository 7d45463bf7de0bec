add_library(unjam_contacts broad_phase.cpp contact_detection.cpp warm_start.cpp world.cpp
                           world_check.cpp)
target_include_directories(unjam_contacts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(unjam_contacts PUBLIC unjam_model)
