add_library(unjam_solver nlgs.cpp contact_packet.cpp moreau_jean.cpp)
target_include_directories(unjam_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(unjam_solver PUBLIC unjam_contacts)
