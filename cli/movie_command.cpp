// unjam movie RUN_DIR: a movie of a run's snapshots (force network or grain speeds) by ffmpeg.
#include <fmt/core.h>

#include "commands.hpp"
#include "movie.hpp"

namespace unjam::cli {
namespace {

struct MovieArgs {
  std::string dir, output, what = "forces", ffmpeg;
  int fps = 10, width = 1280;
};

}  // namespace

void add_movie_command(CLI::App& app) {
  auto a = std::make_shared<MovieArgs>();
  CLI::App* cmd = app.add_subcommand(
      "movie", "a movie of a run: one frame per snapshot, with its legend (needs ffmpeg)");
  cmd->add_option("RUN_DIR", a->dir, "run directory")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("-o,--output", a->output, "the MP4 file (default: RUN_DIR/movie_WHAT.mp4)");
  cmd->add_option("--what", a->what, "forces (the force network) or speeds (grain speeds)")
      ->check(CLI::IsMember({"forces", "speeds"}))
      ->capture_default_str();
  cmd->add_option("--fps", a->fps, "frames (snapshots) per second")
      ->check(CLI::Range(1, 120))
      ->capture_default_str();
  cmd->add_option("--width", a->width, "frame width [px]")
      ->check(CLI::Range(64, 7680))
      ->capture_default_str();
  cmd->add_option("--ffmpeg", a->ffmpeg, "the ffmpeg program (default: ffmpeg on PATH)");
  cmd->callback([a] {
    MovieOptions options;
    options.output = a->output;
    options.what = a->what == "speeds" ? PictureColours::speeds : PictureColours::forces;
    options.fps = a->fps;
    options.width_px = a->width;
    options.ffmpeg = a->ffmpeg;
    const MovieResult movie = make_movie(a->dir, options);
    fmt::print("{}: {} frames at {} fps\n", movie.file.string(), movie.frames, a->fps);
  });
}

}  // namespace unjam::cli
