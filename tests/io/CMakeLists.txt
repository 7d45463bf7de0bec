# Output formats: atomic files, byte streams, series, snapshots, VTK, pictures, checkpoints,
# problem dumps. The Python checks run /usr/bin/python3 (Debian's, with numpy and h5py).
unjam_add_test(io_output_test
  SOURCES io_test_support.cpp atomic_file_test.cpp byte_stream_test.cpp series_writer_test.cpp
          snapshot_hdf5_test.cpp vtk_writer_test.cpp pile_picture_test.cpp text_test.cpp
          checkpoint_test.cpp
          problem_dump_test.cpp hdf5_header_test.cpp
  LIBS unjam_io
  LABELS io)
target_compile_definitions(io_output_test PRIVATE UNJAM_IO_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
