// The run configuration: everything a run needs, read from one TOML file (toml++), every key
// checked before any computation starts. The tables and keys are listed once, with their
// meaning, unit and allowed range, in config_schema.hpp; default_config_toml() prints them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "deposition.hpp"
#include "measure_settings.hpp"
#include "moreau_jean.hpp"
#include "protocol.hpp"

namespace unjam {

// What a run writes, and how often (SPEC §8).
struct OutputSettings {
  int sample_every = 10;                // steps between two sample rows
  std::vector<double> snapshot_angles;  // θ_g where a snapshot and a picture are taken [°]
  std::int64_t snapshot_every = 0;      // steps between periodic snapshots; 0 = none
  bool pictures = true;                 // a PNG of the pile with each snapshot
  double checkpoint_minutes = 5;        // wall-clock time between two checkpoints [min]
  double progress_seconds = 5;          // wall-clock time between two progress lines [s]
  bool vtk_lab_frame = false;           // ParaView files drawn tilted by θ_g (gravity down)
  bool include_deposition = true;       // series.csv: also the rows of the run's own deposition
  int unconverged_problems = 0;         // contact problems of the first unconverged steps kept
};

struct RunConfig {
  std::string name = "run";         // name of the run (its directory name)
  DepositionSettings pile;          // the deposited pile (unused when pile_file is set)
  std::string pile_file;            // empty: deposit a pile; else start from this saved pile
  std::string pile_start = "auto";  // from pile_file: new | continue | auto (run_loop.cpp)
  double gravity = 9.81;            // |g| [m/s²]
  ContactLaw contact;               // friction coefficients
  double alert_factor = 0.1;        // alert distance = alert_factor × r_min [-]
  double overlap_slop = 1e-4;       // overlaps kept up to this depth (gap_term) [d̄]
  double h = 2e-4;                  // time step [s]
  double theta = 0.5;               // θ of the θ-method [-]
  SolverSettings solver;
  ProtocolSettings protocol;
  DetectorSettings detector;
  MeasureSettings measure;
  OutputSettings output;
};

// A configuration error. what() is one line: "error: FILE:LINE: KEY: reason", where KEY is the
// dotted path of the key ("solver.tol", "protocol.segments[1].rate"). Parts that do not apply
// are left out: no FILE:LINE for a configuration built in code ("error: KEY: reason"), no LINE
// and KEY when the file cannot be read.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, std::string key, std::string reason);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 1-based; 0 = none
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string reason_;
};

// The defaults (the `paper` preset).
inline RunConfig default_config() {
  return {};
}

// The text of a configuration file; throws ConfigError when it cannot be read.
std::string config_file_text(const std::filesystem::path& file);
// Reads and checks a configuration file. A key that is absent takes its default, or the value
// of the preset named by a top-level `preset = "..."`. Throws ConfigError.
RunConfig load_config(const std::filesystem::path& file);
// The same from text; `file_name` is only used in the error messages.
RunConfig parse_config(std::string_view toml_text, std::string_view file_name);
// Checks a configuration built in code with the same rules; throws ConfigError.
void validate(const RunConfig& config);

// The settings of the time step, derived once where a run starts, when its pile is known: the
// alert distance is alert_factor × r_min [m], r_min the smallest radius of the pile; the overlap
// slop is overlap_slop × d_mean [m], d_mean the pile's mean diameter.
StepSettings step_settings(const RunConfig& config, double r_min, double d_mean);

// The complete default configuration (the `paper` preset): every key with a comment giving its
// meaning and unit. parse_config of this text gives default_config() back exactly.
std::string default_config_toml();
// Every value of `config` written out (doubles in their shortest round-trip form), for the run
// directory: parse_config of this text gives `config` back exactly.
std::string resolved_config_toml(const RunConfig& config);

}  // namespace unjam
