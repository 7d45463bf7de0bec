// The plan of an ensemble, checked against the layout of SPEC §6 written out by hand.
#include "ensemble_plan.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace unjam {
namespace {

EnsembleSpec spec_of(int piles, std::vector<std::string> protocols) {
  EnsembleSpec spec;
  spec.piles = piles;
  spec.master_seed = 12345;
  spec.protocols = std::move(protocols);
  return spec;
}

// K piles × (1 deposition + P protocols) runs, in chain order.
TEST(EnsemblePlan, OneChainPerPileDepositionFirst) {
  const auto chains = plan_ensemble(spec_of(3, {"tilt", "relax11"}), default_config());
  ASSERT_EQ(chains.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(chains[k].size(), 3u);
    EXPECT_EQ(chains[k][0].protocol, "deposit");
    EXPECT_EQ(chains[k][0].config.protocol.preset, ProtocolPreset::deposit);
    EXPECT_TRUE(chains[k][0].config.pile_file.empty());
    EXPECT_EQ(chains[k][2].name, "relax11_pile00" + std::to_string(k));
    EXPECT_EQ(chains[k][2].dir, std::filesystem::path("runs/relax11/pile00" + std::to_string(k)));
  }
}

// Every protocol run starts from its own pile's pile.h5: the relative path, taken from the run
// directory, lands in the deposition's directory.
TEST(EnsemblePlan, ProtocolRunsLoadTheirPile) {
  for (const auto& chain : plan_ensemble(spec_of(2, {"cycle18", "large_cycle"}), default_config()))
    for (std::size_t i = 1; i < chain.size(); ++i)
      EXPECT_EQ((chain[i].dir / chain[i].config.pile_file).lexically_normal(),
                chain[0].dir / "pile.h5");
}

// Seeds differ between piles, fit a signed 64-bit TOML integer, and are shared by the chain.
TEST(EnsemblePlan, SeedsPerPile) {
  std::set<std::uint64_t> seeds;
  for (const auto& chain : plan_ensemble(spec_of(20, {"tilt"}), default_config())) {
    EXPECT_LT(chain[0].config.pile.seed, std::uint64_t{1} << 63);
    EXPECT_EQ(chain[1].config.pile.seed, chain[0].config.pile.seed);
    seeds.insert(chain[0].config.pile.seed);
  }
  EXPECT_EQ(seeds.size(), 20u);
}

// The angles are the paper's (Figs. 2-4), read here from the names' digits, and the rate and
// hold length are the base configuration's.
TEST(EnsemblePlan, ProtocolSettingsFromTheCatalogue) {
  RunConfig base = default_config();
  base.protocol.rate_deg_per_step = 0.004;
  base.protocol.hold_steps = 777;
  const auto chain = plan_ensemble(spec_of(1, {"cycle10", "relax03", "relax20"}), base)[0];
  EXPECT_EQ(chain[1].config.protocol.preset, ProtocolPreset::cycle);
  EXPECT_EQ(chain[1].config.protocol.theta_rev, 10.0);
  EXPECT_EQ(chain[1].config.protocol.cycles, 2);
  EXPECT_EQ(chain[2].config.protocol.theta_stop, 3.0);
  EXPECT_EQ(chain[3].config.protocol.theta_stop, 20.0);
  EXPECT_EQ(chain[3].config.protocol.rate_deg_per_step, 0.004);
  EXPECT_EQ(chain[3].config.protocol.hold_steps, 777);
}

// Rank r of P takes piles k ≡ r (mod P): 10 chains over 3 ranks are 4 + 3 + 3, each once.
TEST(EnsemblePlan, RanksShareTheChainsOnce) {
  EXPECT_EQ(chains_of_rank(10, 0, 3), (std::vector<std::size_t>{0, 3, 6, 9}));
  EXPECT_EQ(chains_of_rank(10, 1, 3), (std::vector<std::size_t>{1, 4, 7}));
  EXPECT_EQ(chains_of_rank(10, 2, 3), (std::vector<std::size_t>{2, 5, 8}));
  EXPECT_TRUE(chains_of_rank(2, 3, 4).empty());
}

// ensemble.json, written out by hand.
TEST(EnsemblePlan, IndexJson) {
  const std::string expected =
      "{\n"
      "  \"runs\": [\n"
      "    {\"name\": \"deposit_pile000\", \"pile\": 0, \"protocol\": \"deposit\", "
      "\"dir\": \"piles/pile000\"},\n"
      "    {\"name\": \"tilt_pile000\", \"pile\": 0, \"protocol\": \"tilt\", "
      "\"dir\": \"runs/tilt/pile000\"}\n"
      "  ]\n"
      "}\n";
  EXPECT_EQ(ensemble_index_json(plan_ensemble(spec_of(1, {"tilt"}), default_config())), expected);
}

}  // namespace
}  // namespace unjam
