#include "run.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>

#include "atomic_file.hpp"
#include "one_line_sink.hpp"
#include "pile_start.hpp"
#include "run_directory.hpp"
#include "run_files.hpp"
#include "run_lock.hpp"
#include "run_loop.hpp"
#include "terminal_line.hpp"

namespace unjam {
namespace {

// One logger per run (not the global registry), so runs in threads of one process keep apart.
// Every message is one line, its control characters escaped, in log.txt and on the console.
std::shared_ptr<spdlog::logger> run_logger(const RunPaths& paths, bool quiet) {
  auto file =
      one_line_sink(std::make_shared<spdlog::sinks::basic_file_sink_mt>(paths.log().string()));
  file->set_pattern("%Y-%m-%d %H:%M:%S.%e %l %v");
  std::vector<spdlog::sink_ptr> sinks{file};
  if (!quiet) {
    // Warnings on their own line, not the status's.
    auto console = one_line_sink(status_aware_stderr_sink());
    console->set_pattern("%l: %v");
    console->set_level(spdlog::level::warn);
    sinks.push_back(console);
  }
  auto log = std::make_shared<spdlog::logger>(paths.dir.string(), sinks.begin(), sinks.end());
  log->flush_on(spdlog::level::info);
  return log;
}

std::uint64_t config_hash(const RunPaths& paths) {
  return text_hash(resolved_config_toml(load_config(paths.config())));
}

// The configuration of the run in `paths`, refused if it changed since the run was created.
RunConfig checked_config(const RunPaths& paths, const RunOptions& options) {
  RunConfig config = load_config(paths.config());
  const std::optional<std::uint64_t> stored = marker_config_hash(paths.dir);
  const std::uint64_t now = text_hash(resolved_config_toml(config));
  if (!stored || *stored == now) return config;
  if (!options.accept_changed_config)
    throw ConfigError(
        paths.config().string(), 0, "",
        "changed since the run was created (its resolved configuration differs): "
        "restore it, or pass --accept-changed-config to continue with mixed settings");
  write_directory_marker(paths.dir, "run", now);
  return config;
}

}  // namespace

bool run_is_created(const std::filesystem::path& dir) {
  return std::filesystem::exists(RunPaths(dir).provenance());
}

bool run_is_complete(const std::filesystem::path& dir) {
  const std::filesystem::path summary = RunPaths(dir).summary();
  if (!std::filesystem::exists(summary)) return false;
  const std::vector<std::uint8_t> bytes = read_file_bytes(summary);
  return std::string(bytes.begin(), bytes.end()).find("\"status\": \"complete\"") !=
         std::string::npos;
}

void create_run(const RunConfig& config, const std::filesystem::path& dir,
                const RunOptions& options) {
  validate(config);
  if (!config.pile_file.empty() && std::filesystem::path(config.pile_file).is_absolute() &&
      !std::filesystem::exists(config.pile_file))
    throw ConfigError("", 0, "pile.file", "no such file: " + config.pile_file);
  check_pile_start(config);
  std::error_code ec;
  if (std::filesystem::exists(std::filesystem::symlink_status(dir, ec))) {
    if (!options.force)
      throw IoError("run directory " + dir.string() +
                    " exists: pass --force to replace it, or `unjam resume " + dir.string() + "`");
    check_replaceable(dir);
    const DirectoryLock busy(dir, "run");  // not while another process runs there
    std::filesystem::remove_all(dir);
  }
  std::filesystem::create_directories(dir);
  const RunPaths paths(dir);
  write_directory_marker(dir, "run");
  write_file_atomically(paths.config(), resolved_config_toml(config));
  write_directory_marker(dir, "run", config_hash(paths));
  write_provenance(paths, config);
}

RunOutcome execute_run(const std::filesystem::path& dir, const RunOptions& options) {
  const RunPaths paths(dir);
  if (!std::filesystem::exists(paths.config()))
    throw IoError("not a run directory (no config.toml): " + dir.string());
  const DirectoryLock lock(dir, "run");
  if (run_is_complete(dir)) return {RunStatus::already_complete};
  RunConfig config = checked_config(paths, options);
  remove_stale_temporaries(dir);
  RunLoop loop(std::move(config), paths, options, run_logger(paths, options.quiet));
  loop.start();
  return loop.run();
}

}  // namespace unjam
