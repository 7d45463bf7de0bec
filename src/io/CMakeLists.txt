# Output formats, one library per concept (a subfolder each), so a format that reaches into
# another fails to build:
#   files    atomic writes, reading files back      (everything below writes through it)
#   series   series.csv and timing.csv
#   restart  byte streams, World bytes, checkpoints (exact restart)
#   hdf5     HDF5 files: snapshots, piles, contact tables, contact-problem dumps
#   render   pictures (PNG) and ParaView files (VTM of binary VTP blocks, PVD)
#   exchange piles and contact networks as CSV and LAMMPS data files (other codes)
# unjam_io gathers them for the run layer.
add_library(unjam_files files/atomic_file.cpp files/json_writer.cpp)
target_include_directories(unjam_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/files)
target_link_libraries(unjam_files PUBLIC unjam_core fmt::fmt)

add_library(unjam_series series/series_writer.cpp)
target_include_directories(unjam_series PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/series)
target_link_libraries(unjam_series PUBLIC unjam_files)

add_library(unjam_restart restart/byte_stream.cpp restart/world_bytes.cpp restart/checkpoint.cpp)
target_include_directories(unjam_restart PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/restart)
target_link_libraries(unjam_restart PUBLIC unjam_files unjam_contacts)

find_package(ZLIB REQUIRED)
add_library(unjam_hdf5
  hdf5/hdf5_header.cpp hdf5/hdf5_file.cpp hdf5/snapshot_hdf5.cpp hdf5/contact_table_hdf5.cpp
  hdf5/problem_dump.cpp hdf5/hdf5_rehash.cpp)
target_include_directories(unjam_hdf5 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/hdf5)
target_link_libraries(unjam_hdf5 PUBLIC unjam_files unjam_solver unjam_measure HDF5::HDF5
                                        ZLIB::ZLIB)

add_library(unjam_render render/raster_image.cpp render/text.cpp render/pile_picture.cpp
                         render/picture_legend.cpp render/vtk_writer.cpp)
target_include_directories(unjam_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/render)
target_link_libraries(unjam_render PUBLIC unjam_files unjam_measure PNG::PNG ZLIB::ZLIB)

add_library(unjam_exchange exchange/pile_exchange.cpp)
target_include_directories(unjam_exchange PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/exchange)
target_link_libraries(unjam_exchange PUBLIC unjam_files unjam_measure)

add_library(unjam_io INTERFACE)
target_link_libraries(unjam_io INTERFACE unjam_files unjam_series unjam_restart unjam_hdf5
                                         unjam_render unjam_exchange)
