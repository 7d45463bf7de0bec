#include "ensemble_plan.hpp"

#include <fmt/format.h>

#include "json_writer.hpp"
#include "protocol_catalogue.hpp"
#include "rng.hpp"

namespace unjam {
namespace {

EnsembleRun deposit_run(const EnsembleSpec& spec, const RunConfig& base, int k) {
  const std::string pile = fmt::format("pile{:03d}", k);
  EnsembleRun run{"deposit_" + pile, k, "deposit", std::filesystem::path("piles") / pile, base};
  run.config.name = run.name;
  // 63 bits: configuration integers are signed 64-bit.
  run.config.pile.seed = mix_seed(spec.master_seed, static_cast<std::uint64_t>(k)) >> 1;
  run.config.pile_file.clear();
  run.config.protocol.preset = ProtocolPreset::deposit;
  return run;
}

EnsembleRun protocol_run(const EnsembleSpec& spec, const EnsembleRun& deposit,
                         const std::string& name, const RunConfig& base) {
  const std::string pile = fmt::format("pile{:03d}", deposit.pile);
  EnsembleRun run{name + "_" + pile, deposit.pile, name,
                  std::filesystem::path("runs") / name / pile, deposit.config};
  run.config.name = run.name;
  run.config.protocol = ensemble_protocol_settings(spec, name, base.protocol);
  // Relative to the run directory, so an ensemble directory can be moved whole.
  run.config.pile_file = (std::filesystem::path("../../..") / deposit.dir / "pile.h5").string();
  return run;
}

}  // namespace

std::vector<std::vector<EnsembleRun>> plan_ensemble(const EnsembleSpec& spec,
                                                    const RunConfig& base) {
  std::vector<std::vector<EnsembleRun>> chains;
  for (int k = 0; k < spec.piles; ++k) {
    std::vector<EnsembleRun> chain{deposit_run(spec, base, k)};
    for (const std::string& name : spec.protocols)
      chain.push_back(protocol_run(spec, chain.front(), name, base));
    chains.push_back(std::move(chain));
  }
  return chains;
}

std::vector<std::size_t> chains_of_rank(std::size_t chains, int rank, int ranks) {
  std::vector<std::size_t> mine;
  for (std::size_t k = static_cast<std::size_t>(rank); k < chains;
       k += static_cast<std::size_t>(ranks))
    mine.push_back(k);
  return mine;
}

std::string ensemble_index_json(const std::vector<std::vector<EnsembleRun>>& chains) {
  std::vector<std::string> runs;
  for (const auto& chain : chains)
    for (const EnsembleRun& r : chain)
      runs.push_back(JsonObject()
                         .add("name", json_string(r.name))
                         .add("pile", std::to_string(r.pile))
                         .add("protocol", json_string(r.protocol))
                         .add("dir", json_string(r.dir.string()))
                         .inline_text());
  return JsonObject().add("runs", json_block_array(runs, 1)).block() + "\n";
}

}  // namespace unjam
