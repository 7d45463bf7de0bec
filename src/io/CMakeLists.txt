add_library(unjam_io
  atomic_file.cpp
  config_check.cpp
  config_parse.cpp
  config_presets.cpp
  config_text.cpp
  config_write.cpp
  byte_stream.cpp
  checkpoint.cpp
  contact_table_hdf5.cpp
  force_columns.cpp
  hdf5_file.cpp
  pile_exchange.cpp
  pile_picture.cpp
  problem_dump.cpp
  run_config.cpp
  raster_image.cpp
  round_trip_text.cpp
  series_writer.cpp
  snapshot_hdf5.cpp
  vtk_writer.cpp
  world_bytes.cpp
)
target_include_directories(unjam_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(unjam_io PUBLIC unjam_solver unjam_measure HDF5::HDF5 PNG::PNG fmt::fmt)

# Run configuration: TOML via toml++, presets/*.toml embedded as string literals in a generated
# header (re-generated when a preset changes) so a run needs no source tree.
target_link_libraries(unjam_io PUBLIC unjam_protocols PkgConfig::TOMLPP)
foreach(preset paper quick)
  set(preset_file ${PROJECT_SOURCE_DIR}/presets/${preset}.toml)
  file(READ ${preset_file} UNJAM_PRESET_${preset})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${preset_file})
endforeach()
configure_file(config_presets_data.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/config_presets_data.hpp @ONLY)
target_include_directories(unjam_io PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
