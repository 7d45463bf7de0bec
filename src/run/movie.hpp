// A movie of a run (`unjam movie`): one frame per snapshot (snapshots/*.h5, in step order), drawn
// as the run's pictures are (pile_picture.hpp, with the legend), encoded as H.264 MP4 by
// ffmpeg, a child process started without a shell (child_process.hpp).
//
// All frames share one frame: the pile area's top is the highest disk top over the snapshots,
// and in `speeds` the colour bar's top is the largest speed over them, so a colour means one
// speed throughout the movie. The frames are PNG files in a temporary directory beside the
// output, removed at the end; ffmpeg writes a temporary file, renamed to the output once it
// succeeded, so an output file is always a complete movie.
#pragma once

#include <filesystem>
#include <string>

#include "pile_picture.hpp"

namespace unjam {

struct MovieOptions {
  std::filesystem::path output;                  // the .mp4; empty = RUN_DIR/movie_WHAT.mp4
  PictureColours what = PictureColours::forces;  // force network or grain speeds
  int fps = 10;                                  // frames (snapshots) per second [1/s]
  int width_px = 1280;                           // frame width [px]
  std::filesystem::path ffmpeg;                  // the program; empty = `ffmpeg` on $PATH
};

struct MovieResult {
  std::filesystem::path file;
  int frames = 0;
};

// The default output of a run directory: RUN_DIR/movie_forces.mp4 or movie_speeds.mp4.
std::filesystem::path default_movie_path(const std::filesystem::path& run_dir, PictureColours what);

// Renders and encodes; IoError (one line) when the run has no snapshots, ffmpeg is missing or
// fails (with the last line it printed), or a file cannot be written.
MovieResult make_movie(const std::filesystem::path& run_dir, const MovieOptions& options);

}  // namespace unjam
