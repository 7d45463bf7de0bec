#include "movie.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <vector>

#include "atomic_file.hpp"
#include "child_process.hpp"
#include "run_config.hpp"
#include "run_paths.hpp"
#include "snapshot_hdf5.hpp"

namespace unjam {
namespace {

// snapshots/*.h5 in step order (their names are stepNNNNNNNNN.h5: the name order).
std::vector<std::filesystem::path> snapshot_files(const RunPaths& paths) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(paths.snapshots(), ec))
    if (entry.path().extension() == ".h5" && entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  if (files.empty())
    throw IoError(
        fmt::format("{}: no snapshots (snapshots/*.h5) to make a movie of", paths.dir.string()));
  return files;
}

std::filesystem::path ffmpeg_program(const MovieOptions& options) {
  if (!options.ffmpeg.empty()) {
    if (access(options.ffmpeg.c_str(), X_OK) != 0)
      throw IoError(fmt::format("ffmpeg {} cannot be run: {}", options.ffmpeg.string(),
                                std::strerror(errno)));
    return options.ffmpeg;
  }
  std::filesystem::path found = find_program("ffmpeg");
  if (found.empty())
    throw IoError(
        "ffmpeg not found on PATH: install Debian's ffmpeg (apt-get install ffmpeg) or give "
        "--ffmpeg PATH");
  return found;
}

// The frame all the pictures share: the highest disk top and the largest speed over the run.
PictureSettings movie_frame(const std::vector<std::filesystem::path>& files,
                            const RunConfig& config, const MovieOptions& options) {
  PictureSettings s;
  s.width_px = options.width_px;
  s.colours = options.what;
  s.measure = config.measure;
  for (const std::filesystem::path& f : files) {
    const Disks& d = read_snapshot(f).world.disks;
    for (std::size_t i = 0; i < d.size(); ++i) {
      s.top = std::max(s.top, d.y[i] + d.r[i]);
      s.speed_max = std::max(s.speed_max, std::hypot(d.vx[i], d.vy[i]));
    }
  }
  // A run at rest throughout: any positive top of the bar (all the disks have colour 0).
  if (s.speed_max == 0) s.speed_max = 1e-300;
  return s;
}

// A directory that is removed with everything in it when this goes out of scope.
class ScratchDirectory {
 public:
  explicit ScratchDirectory(const std::filesystem::path& near) {
    std::string name =
        (near.parent_path() / ("." + near.filename().string() + ".frames-XXXXXX")).string();
    if (!mkdtemp(name.data()))
      throw IoError(fmt::format("cannot make a directory beside {}: {}", near.string(),
                                std::strerror(errno)));
    path_ = name;
  }
  ~ScratchDirectory() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

std::string last_line(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  return last.empty() ? "no message" : last;
}

// ffmpeg: the PNG frames at `fps`, padded to even sizes (H.264's 4:2:0 needs them) with white,
// encoded by libx264 into an MP4 file at `out`.
void encode(const std::filesystem::path& ffmpeg, const std::filesystem::path& frames,
            const std::filesystem::path& out, int fps) {
  const std::filesystem::path log = frames / "ffmpeg.log";
  const int code = run_process({ffmpeg.string(),
                                "-hide_banner",
                                "-loglevel",
                                "error",
                                "-nostdin",
                                "-y",
                                "-framerate",
                                std::to_string(fps),
                                "-i",
                                (frames / "frame%06d.png").string(),
                                "-vf",
                                "pad=ceil(iw/2)*2:ceil(ih/2)*2:color=white",
                                "-c:v",
                                "libx264",
                                "-pix_fmt",
                                "yuv420p",
                                "-movflags",
                                "+faststart",
                                "-f",
                                "mp4",
                                out.string()},
                               {}, log);
  if (code != 0) throw IoError(fmt::format("ffmpeg failed (exit {}): {}", code, last_line(log)));
}

}  // namespace

std::filesystem::path default_movie_path(const std::filesystem::path& run_dir,
                                         PictureColours what) {
  return run_dir / (what == PictureColours::speeds ? "movie_speeds.mp4" : "movie_forces.mp4");
}

MovieResult make_movie(const std::filesystem::path& run_dir, const MovieOptions& options) {
  const RunPaths paths(run_dir);
  const RunConfig config = load_config(paths.config());
  const std::vector<std::filesystem::path> files = snapshot_files(paths);
  const std::filesystem::path ffmpeg = ffmpeg_program(options);
  const std::filesystem::path output =
      options.output.empty() ? default_movie_path(run_dir, options.what) : options.output;
  const PictureSettings frame = movie_frame(files, config, options);
  const ScratchDirectory frames(output);
  for (std::size_t k = 0; k < files.size(); ++k)
    write_pile_picture(frames.path() / fmt::format("frame{:06d}.png", k),
                       read_snapshot(files[k]).world, frame);
  // The movie is encoded into the scratch directory, then renamed over the output: a failed or
  // interrupted encoding leaves no partial file at `output`.
  const std::filesystem::path partial = frames.path() / "movie.mp4";
  encode(ffmpeg, frames.path(), partial, options.fps);
  std::error_code ec;
  std::filesystem::rename(partial, output, ec);
  if (ec)
    throw IoError(fmt::format("cannot rename the movie to {}: {}", output.string(), ec.message()));
  return {output, static_cast<int>(files.size())};
}

}  // namespace unjam
