#include "ensemble.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <toml++/toml.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

#include "atomic_file.hpp"
#include "config_presets.hpp"
#include "config_text.hpp"
#include "interrupt.hpp"
#include "rng.hpp"

extern char** environ;

namespace unjam {
namespace {

const std::vector<std::string> kProtocols{"tilt",    "cycle10", "cycle18", "large_cycle", "relax03",
                                          "relax11", "relax16", "relax18", "relax20"};
constexpr std::string_view kSpecKeys[] = {"base", "piles", "master_seed", "protocols"};

[[noreturn]] void spec_error(const std::string& file, const toml::source_region& where,
                             const std::string& key, const std::string& reason) {
  throw ConfigError(file, static_cast<int>(where.begin.line), key, reason);
}

void check_protocol_names(const std::string& file, const toml::array& list, EnsembleSpec& spec) {
  std::vector<std::string_view> names(kProtocols.begin(), kProtocols.end());
  for (const toml::node& item : list) {
    const auto name = item.value<std::string>();
    if (!name) spec_error(file, item.source(), "protocols", "expected a list of strings");
    if (std::find(kProtocols.begin(), kProtocols.end(), *name) == kProtocols.end())
      spec_error(file, item.source(), "protocols",
                 "unknown protocol '" + *name + "'; " + suggestion(*name, names));
    spec.protocols.push_back(*name);
  }
}

std::string read_text(const std::filesystem::path& p) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(p);
  return std::string(bytes.begin(), bytes.end());
}

// Runs `unjam resume DIR -q` as a child process and waits for it; returns its exit status.
int run_child(const std::filesystem::path& program, const std::filesystem::path& dir) {
  std::vector<std::string> args{program.string(), "resume", dir.string(), "--quiet"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ) != 0)
    throw IoError("cannot start " + program.string());
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}


// One run of a chain: skipped when complete, created when new, then executed (or resumed).
// Returns false when it was interrupted or failed, which ends the chain.
bool execute_member(const EnsembleRun& run, const std::filesystem::path& root,
                    const EnsembleOptions& o, EnsembleOutcome& outcome, std::mutex& mutex) {
  const std::filesystem::path dir = root / run.dir;
  if (run_is_complete(dir)) {
    std::lock_guard lock(mutex);
    ++outcome.skipped;
    return true;
  }
  if (!std::filesystem::exists(dir / "config.toml")) create_run(run.config, dir, {true, o.quiet});
  RunStatus status = RunStatus::complete;
  if (o.jobs > 1) {
    const int code = run_child(o.program, dir);
    status = code == 0 ? RunStatus::complete
             : code == kExitResumable
                 ? RunStatus::interrupted
                 : throw IoError(fmt::format("run {} failed (exit {})", dir.string(), code));
  } else {
    status = execute_run(dir, {false, o.quiet}).status;
  }
  std::lock_guard lock(mutex);
  if (status == RunStatus::interrupted)
    outcome.interrupted = true;
  else
    ++outcome.completed;
  return status != RunStatus::interrupted;
}

}  // namespace

std::vector<std::string> standard_protocol_names() {
  return kProtocols;
}

ProtocolSettings standard_protocol(const std::string& name, const ProtocolSettings& base) {
  ProtocolSettings p = base;
  p.final_avalanche = false;
  if (name == "tilt") {
    p.preset = "tilt";
  } else if (name == "cycle10" || name == "cycle18") {
    p.preset = "cycle";
    p.theta_rev = name == "cycle10" ? 10.0 : 18.0;
    p.cycles = 2;
  } else if (name == "large_cycle") {
    const double rate = base.rate_deg_per_step;
    p.preset = "custom";
    p.segments = {{SegmentKind::rotate, 18.0, rate, 0},
                  {SegmentKind::rotate, -18.0, rate, 0},
                  {SegmentKind::avalanche, base.theta_max, rate, 0}};
  } else if (name.rfind("relax", 0) == 0) {
    p.preset = "relax";
    p.theta_stop = std::stod(name.substr(5));
  } else {
    throw std::invalid_argument("unknown protocol " + name);
  }
  return p;
}

EnsembleSpec load_ensemble_spec(const std::filesystem::path& file) {
  const std::string name = file.string();
  toml::table table;
  try {
    table = toml::parse_file(name);
  } catch (const toml::parse_error& e) {
    spec_error(name, e.source(), "", std::string(e.description()));
  }
  EnsembleSpec spec;
  spec.protocols.clear();
  for (const auto& [key, node] : table) {
    const std::string k(key.str());
    if (std::find(std::begin(kSpecKeys), std::end(kSpecKeys), k) == std::end(kSpecKeys))
      spec_error(name, node.source(), k, "unknown key; " + suggestion(k, kSpecKeys));
    if (k == "base" && !node.value<std::string>())
      spec_error(name, node.source(), k, "expected a string");
    if (k == "base") spec.base = *node.value<std::string>();
    if ((k == "piles" || k == "master_seed") && !node.is_integer())
      spec_error(name, node.source(), k, "expected an integer");
    if (k == "piles" && (spec.piles = static_cast<int>(*node.value<std::int64_t>())) < 1)
      spec_error(name, node.source(), k, "must be >= 1");
    if (k == "master_seed")
      spec.master_seed = static_cast<std::uint64_t>(*node.value<std::int64_t>());
    if (k == "protocols" && !node.is_array())
      spec_error(name, node.source(), k, "expected a list of strings");
    if (k == "protocols") check_protocol_names(name, *node.as_array(), spec);
  }
  if (spec.protocols.empty()) spec.protocols = kProtocols;
  ensemble_base_config(spec);  // an unknown base fails here, before any run
  return spec;
}

std::string ensemble_spec_toml(const EnsembleSpec& spec) {
  std::string protocols;
  for (const std::string& p : spec.protocols)
    protocols += (protocols.empty() ? "" : ", ") + toml_string(p);
  return fmt::format(
      "# unjam ensemble: K piles x protocols (see ARCHITECTURE.md, ensembles)\n"
      "base = {}         # run preset name or run configuration file\n"
      "piles = {}             # K, number of piles\n"
      "master_seed = {}       # pile k is deposited with seed mix_seed(master_seed, k)\n"
      "protocols = [{}]\n",
      toml_string(spec.base), spec.piles, spec.master_seed, protocols);
}

RunConfig ensemble_base_config(const EnsembleSpec& spec) {
  if (const auto text = preset_toml(spec.base)) return parse_config(*text, "preset " + spec.base);
  return load_config(spec.base);
}

std::vector<std::vector<EnsembleRun>> plan_ensemble(const EnsembleSpec& spec) {
  const RunConfig base = ensemble_base_config(spec);
  std::vector<std::vector<EnsembleRun>> chains;
  for (int k = 0; k < spec.piles; ++k) {
    const std::string pile = fmt::format("pile{:03d}", k);
    EnsembleRun deposit{"deposit_" + pile, k, "deposit", std::filesystem::path("piles") / pile,
                        base};
    deposit.config.name = deposit.name;
    // 63 bits: configuration integers are signed 64-bit.
    deposit.config.pile.seed = mix_seed(spec.master_seed, static_cast<std::uint64_t>(k)) >> 1;
    deposit.config.pile_file.clear();
    deposit.config.protocol.preset = "deposit";
    std::vector<EnsembleRun> chain{deposit};
    for (const std::string& protocol : spec.protocols) {
      EnsembleRun run{protocol + "_" + pile, k, protocol,
                      std::filesystem::path("runs") / protocol / pile, deposit.config};
      run.config.name = run.name;
      run.config.protocol = standard_protocol(protocol, base.protocol);
      // Relative to the run directory, so an ensemble directory can be moved whole.
      run.config.pile_file = (std::filesystem::path("../../..") / deposit.dir / "pile.h5").string();
      chain.push_back(run);
    }
    chains.push_back(chain);
  }
  return chains;
}

void prepare_ensemble(const EnsembleSpec& spec, const std::filesystem::path& dir,
                      const EnsembleOptions& o) {
  const std::string text = ensemble_spec_toml(spec);
  const std::filesystem::path spec_file = dir / "ensemble.toml";
  if (std::filesystem::exists(spec_file) && read_text(spec_file) != text && !o.force)
    throw IoError("ensemble directory " + dir.string() +
                  " holds another ensemble (ensemble.toml differs): pass --force or choose another "
                  "directory");
  if (o.rank != 0) return;
  std::filesystem::create_directories(dir);
  write_file_atomically(spec_file, text);
  std::string index = "{\n  \"runs\": [\n";
  bool first = true;
  for (const auto& chain : plan_ensemble(spec))
    for (const EnsembleRun& r : chain) {
      index += fmt::format("{}    {{\"name\": {}, \"pile\": {}, \"protocol\": {}, \"dir\": {}}}",
                           first ? "" : ",\n", toml_string(r.name), r.pile, toml_string(r.protocol),
                           toml_string(r.dir.string()));
      first = false;
    }
  index += "\n  ]\n}\n";
  write_file_atomically(dir / "ensemble.json", index);
}

EnsembleOutcome run_ensemble(const EnsembleSpec& spec, const std::filesystem::path& dir,
                             const EnsembleOptions& o) {
  const auto chains = plan_ensemble(spec);
  std::vector<std::size_t> mine;
  for (std::size_t k = 0; k < chains.size(); ++k)
    if (static_cast<int>(k % o.ranks) == o.rank) mine.push_back(k);
  EnsembleOutcome outcome;
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::vector<std::string> errors;
  auto worker = [&] {
    for (std::size_t i; (i = next++) < mine.size();) {
      try {
        for (const EnsembleRun& run : chains[mine[i]])
          if (interrupt_requested() || !execute_member(run, dir, o, outcome, mutex)) break;
      } catch (const std::exception& e) {
        std::lock_guard lock(mutex);
        ++outcome.failed;
        errors.push_back(e.what());
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, o.jobs); ++j) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  if (!errors.empty())
    throw IoError(fmt::format("{} run(s) failed; first: {}", errors.size(), errors.front()));
  return outcome;
}

}  // namespace unjam
