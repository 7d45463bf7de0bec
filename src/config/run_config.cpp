#include "run_config.hpp"

#include <fstream>
#include <iterator>

#include "config_check.hpp"
#include "config_limits.hpp"

namespace unjam {
namespace {

// "error: FILE:LINE: KEY: reason", leaving out the parts that are empty.
std::string error_line(const std::string& file, int line, const std::string& key,
                       const std::string& reason) {
  std::string text = "error: ";
  if (!file.empty()) text += file + (line > 0 ? ":" + std::to_string(line) : "") + ": ";
  if (!key.empty()) text += key + ": ";
  return text + reason;
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, std::string key, std::string reason)
    : std::runtime_error(error_line(file, line, key, reason)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      reason_(std::move(reason)) {}

StepSettings step_settings(const RunConfig& config, double r_min, double d_mean) {
  StepSettings s{
      config.h, config.theta, {config.alert_factor * r_min}, config.contact, config.solver};
  s.law.overlap_slop = config.overlap_slop * d_mean;
  return s;
}

std::string config_file_text(const std::filesystem::path& file) {
  std::error_code error;
  // Checked before opening: opening a FIFO blocks until a writer comes, a device never ends.
  if (!std::filesystem::is_regular_file(file, error))
    throw ConfigError(
        file.string(), 0, "",
        std::filesystem::exists(file, error) ? "not a regular file" : "cannot read the file");
  if (std::filesystem::file_size(file, error) > kMaxConfigBytes)
    throw ConfigError(file.string(), 0, "",
                      "larger than " + std::to_string(kMaxConfigBytes) + " bytes");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file.string(), 0, "", "cannot read the file");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw ConfigError(file.string(), 0, "", "cannot read the file");
  return text;
}

RunConfig load_config(const std::filesystem::path& file) {
  return parse_config(config_file_text(file), file.string());
}

void validate(const RunConfig& config) {
  const std::vector<ConfigIssue> issues = config_issues(config);
  if (!issues.empty()) throw ConfigError("", 0, issues.front().key, issues.front().reason);
}

}  // namespace unjam
