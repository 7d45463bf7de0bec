// The ensemble file goes through the same schema as the run configuration: the same one-line
// errors "error: FILE:LINE: KEY: reason", written here from the rules, not from the output.
#include "ensemble_config.hpp"

#include <gtest/gtest.h>

namespace unjam {
namespace {

void expect_error(const char* toml, const char* error) {
  try {
    parse_ensemble_spec(toml, "ens.toml");
    ADD_FAILURE() << "accepted: " << toml;
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), error) << toml;
  }
}

TEST(EnsembleConfig, BadInputsWithTheirLines) {
  expect_error("piles = 2\npiels = 3\n",
               "error: ens.toml:2: piels: unknown key; did you mean 'piles'?");
  expect_error("piles = 0\n", "error: ens.toml:1: piles: must be >= 1");
  expect_error("piles = \"two\"\n", "error: ens.toml:1: piles: expected an integer, got a string");
  expect_error("master_seed = -1\n", "error: ens.toml:1: master_seed: must be >= 0");
  expect_error("base = 3\n", "error: ens.toml:1: base: expected a string, got an integer");
  expect_error("protocols = [\n  \"tilt\",\n  \"relax12\",\n]\n",
               "error: ens.toml:3: protocols: unknown protocol 'relax12'; did you mean "
               "'relax11'?");
  expect_error("protocols = [\"tilt\", 3]\n",
               "error: ens.toml:1: protocols[1]: expected a string, got an integer");
  expect_error("protocols = \"tilt\"\n",
               "error: ens.toml:1: protocols: expected an array of strings, got a string");
}

// Absent keys keep the defaults; no protocols (or []) means all nine of the paper.
TEST(EnsembleConfig, DefaultsAndAllProtocols) {
  const EnsembleSpec spec = parse_ensemble_spec("piles = 3\n", "ens.toml");
  EXPECT_EQ(spec.base, "quick");
  EXPECT_EQ(spec.piles, 3);
  EXPECT_EQ(spec.master_seed, 0u);
  ASSERT_EQ(spec.protocols.size(), 9u);
  EXPECT_EQ(spec.protocols.front(), "tilt");
  EXPECT_EQ(spec.protocols.back(), "relax20");
  EXPECT_EQ(parse_ensemble_spec("protocols = []\n", "e.toml").protocols.size(), 9u);
  EXPECT_EQ(parse_ensemble_spec("protocols = [\"cycle18\"]\n", "e.toml").protocols,
            std::vector<std::string>{"cycle18"});
}

}  // namespace
}  // namespace unjam
