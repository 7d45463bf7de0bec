add_library(unjam_measure
  surface.cpp energy.cpp contact_geometry.cpp critical_fraction.cpp correlation_length.cpp
  stress.cpp fabric.cpp networks.cpp coordination.cpp force_columns.cpp sample.cpp series_columns.cpp
  accumulated_slip.cpp)
target_include_directories(unjam_measure PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(unjam_measure PUBLIC unjam_solver)
