#include "inspect_ensemble.hpp"

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "ensemble_config.hpp"
#include "ensemble_progress.hpp"
#include "run.hpp"
#include "run_paths.hpp"

namespace unjam::cli {
namespace {

std::string read_text(const std::filesystem::path& p) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(p);
  return std::string(bytes.begin(), bytes.end());
}

// The value of "key": in one line of JSON written by JsonObject (a string without escapes, a
// number or null); "" when absent.
std::string json_field(const std::string& text, const std::string& key) {
  const std::string tag = "\"" + key + "\": ";
  const std::size_t at = text.find(tag);
  if (at == std::string::npos) return "";
  std::size_t from = at + tag.size();
  if (text[from] == '"') {
    const std::size_t end = text.find('"', from + 1);
    return text.substr(from + 1, end - from - 1);
  }
  const std::size_t end = text.find_first_of(",}\n", from);
  return text.substr(from, end - from);
}

struct IndexEntry {
  std::string name, protocol, dir;
};

// ensemble.json: one run a line.
std::vector<IndexEntry> read_index(const std::filesystem::path& file) {
  std::vector<IndexEntry> runs;
  std::istringstream in(read_text(file));
  for (std::string line; std::getline(in, line);)
    if (line.find("\"name\": ") != std::string::npos)
      runs.push_back(
          {json_field(line, "name"), json_field(line, "protocol"), json_field(line, "dir")});
  return runs;
}

// The last row of series.csv as column → text.
std::map<std::string, std::string> last_row(const std::filesystem::path& series) {
  std::ifstream in(series);
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::map<std::string, std::string> row;
  std::stringstream h(header), v(last);
  for (std::string name, value; std::getline(h, name, ',') && std::getline(v, value, ',');)
    row[name] = value;
  return row;
}

std::string number(const std::string& text, int decimals) {
  if (text.empty() || text == "null" || text == "nan") return "-";
  return fmt::format("{:.{}f}", std::stod(text), decimals);
}

struct RunView {
  std::string state, steps = "-", theta_g = "-", theta_a = "-", theta_r = "-", c = "-", z = "-";
};

// A run whose log changed within this long is running; older, it was interrupted [s].
constexpr double kRunningSeconds = 120;

RunView view_run(const std::filesystem::path& dir) {
  RunView v;
  const RunPaths paths(dir);
  if (!std::filesystem::exists(paths.config())) return {"pending"};
  if (run_is_complete(dir)) {
    const std::string s = read_text(paths.summary());
    v.state = "complete";
    v.steps = json_field(s, "steps");
    v.theta_a = number(json_field(s, "theta_a"), 2);
    v.theta_r = number(json_field(s, "theta_r"), 2);
    v.c = number(json_field(s, "solid_fraction"), 4);
    v.z = number(json_field(s, "coordination"), 3);
  } else {
    const double done = run_fraction_done(dir);
    bool recent = false;
    if (std::filesystem::exists(paths.log())) {
      const auto age = std::filesystem::file_time_type::clock::now() -
                       std::filesystem::last_write_time(paths.log());
      recent = std::chrono::duration<double>(age).count() < kRunningSeconds;
    }
    v.state = fmt::format("{} {:.0f}%", recent ? "running" : "interrupted", 100 * done);
  }
  if (std::filesystem::exists(paths.series())) {
    const auto row = last_row(paths.series());
    if (v.steps == "-" && row.count("step")) v.steps = number(row.at("step"), 0);
    if (row.count("theta_g")) v.theta_g = number(row.at("theta_g"), 3);
  }
  return v;
}

}  // namespace

bool is_ensemble_dir(const std::filesystem::path& dir) {
  return std::filesystem::exists(dir / "ensemble.toml") &&
         std::filesystem::exists(dir / "ensemble.json");
}

void inspect_ensemble(const std::filesystem::path& dir) {
  const EnsembleSpec spec =
      parse_ensemble_spec(read_text(dir / "ensemble.toml"), (dir / "ensemble.toml").string());
  const std::vector<IndexEntry> runs = read_index(dir / "ensemble.json");
  std::vector<RunView> views;
  std::map<std::string, int> states;
  for (const IndexEntry& r : runs) {
    views.push_back(view_run(dir / r.dir));
    ++states[views.back().state.substr(0, views.back().state.find(' '))];
  }
  std::string protocols;
  for (const std::string& p : spec.protocols) protocols += " " + p;
  fmt::print("ensemble    {}\n", dir.string());
  fmt::print("base        {}\npiles       {}\nmaster_seed {}\nprotocols  {}\n", spec.base,
             spec.piles, spec.master_seed, protocols);
  fmt::print("runs        {} of {} complete, {} running, {} interrupted, {} pending\n",
             states["complete"], runs.size(), states["running"], states["interrupted"],
             states["pending"]);
  fmt::print("\n{:<28} {:<16} {:>8} {:>8} {:>7} {:>7} {:>7} {:>6}\n", "run", "state", "step",
             "θg[°]", "θa[°]", "θr[°]", "C", "Z");
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const RunView& v = views[k];
    fmt::print("{:<28} {:<16} {:>8} {:>8} {:>7} {:>7} {:>7} {:>6}\n", runs[k].name, v.state,
               v.steps, v.theta_g, v.theta_a, v.theta_r, v.c, v.z);
  }
}

}  // namespace unjam::cli
