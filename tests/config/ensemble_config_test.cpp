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
  expect_error("protocols = [\n  \"tilt\",\n  \"rlax11\",\n]\n",
               "error: ens.toml:3: protocols[1]: unknown protocol 'rlax11'; did you mean "
               "'relax11'?");
  // Angles outside (0, 90) degrees, counts below one, an empty list, a name twice.
  expect_error("protocols = [\"cycle95\"]\n",
               "error: ens.toml:1: protocols[0]: unknown protocol 'cycle95'; expected tilt, "
               "cycle<deg>[x<cycles>], relax<deg>[h<steps>], large_cycle[<deg>] with angles in "
               "(0, 90) deg and counts >= 1");
  expect_error("protocols = [\"swirl\"]\n",
               "error: ens.toml:1: protocols[0]: unknown protocol 'swirl'; expected tilt, "
               "cycle<deg>[x<cycles>], relax<deg>[h<steps>], large_cycle[<deg>] or a "
               "[[protocol]] name");
  expect_error("protocols = [\"cycle14x0\"]\n",
               "error: ens.toml:1: protocols[0]: unknown protocol 'cycle14x0'; expected tilt, "
               "cycle<deg>[x<cycles>], relax<deg>[h<steps>], large_cycle[<deg>] with angles in "
               "(0, 90) deg and counts >= 1");
  expect_error("protocols = []\n",
               "error: ens.toml:1: protocols: is empty: name at least one protocol (absent = "
               "the paper's)");
  expect_error("protocols = [\"tilt\", \"tilt\"]\n",
               "error: ens.toml:1: protocols[1]: 'tilt' is named twice (one directory per "
               "protocol)");
  // [[protocol]] tables: a new name, at least one segment, the segments' own keys.
  expect_error("protocols = [\"ramp\"]\n[[protocol]]\nname = \"ramp\"\n",
               "error: ens.toml:2: protocol[0].segments: missing or empty: give at least one "
               "segment");
  expect_error(
      "protocols = [\"cycle14\"]\n[[protocol]]\nname = \"cycle14\"\n"
      "segments = [{kind = \"hold\", steps = 5}]\n",
      "error: ens.toml:3: protocol[0].name: 'cycle14' is a protocol's name already");
  expect_error(
      "protocols = [\"ramp\"]\n[[protocol]]\nname = \"ramp\"\n"
      "segments = [{kind = \"hold\", stesp = 5}]\n",
      "error: ens.toml:4: protocol[0].segments[0].stesp: unknown key; did you mean "
      "'steps'?");
  expect_error("protocols = [\"tilt\", 3]\n",
               "error: ens.toml:1: protocols[1]: expected a string, got an integer");
  expect_error("protocols = \"tilt\"\n",
               "error: ens.toml:1: protocols: expected an array of strings, got a string");
}

// Absent keys keep the defaults; no protocols means all nine of the paper.
TEST(EnsembleConfig, DefaultsAndAllProtocols) {
  const EnsembleSpec spec = parse_ensemble_spec("piles = 3\n", "ens.toml");
  EXPECT_EQ(spec.base, "quick");
  EXPECT_EQ(spec.piles, 3);
  EXPECT_EQ(spec.master_seed, 0u);
  ASSERT_EQ(spec.protocols.size(), 9u);
  EXPECT_EQ(spec.protocols.front(), "tilt");
  EXPECT_EQ(spec.protocols.back(), "relax20");
  EXPECT_EQ(parse_ensemble_spec("protocols = [\"cycle18\"]\n", "e.toml").protocols,
            std::vector<std::string>{"cycle18"});
}

// The families at any angle: the settings follow the name (θ_rev, cycles, θ_stop, hold), the
// rest comes from the base.
TEST(EnsembleConfig, ProtocolsAtAnyAngle) {
  const EnsembleSpec spec = parse_ensemble_spec(
      "protocols = [\"cycle14\", \"cycle7.5x3\", \"relax05\", \"relax11h500\", "
      "\"large_cycle12\", \"ramp\"]\n"
      "[[protocol]]\nname = \"ramp\"\n"
      "segments = [{kind = \"rotate\", target = 4.0, rate = 0.01}, {kind = \"hold\", steps = 7}]\n",
      "e.toml");
  ProtocolSettings base;
  base.hold_steps = 1234;
  base.rate_deg_per_step = 0.002;
  const ProtocolSettings c14 = ensemble_protocol_settings(spec, "cycle14", base);
  EXPECT_EQ(c14.preset, ProtocolPreset::cycle);
  EXPECT_EQ(c14.theta_rev, 14.0);
  EXPECT_EQ(c14.cycles, 2);
  const ProtocolSettings c75 = ensemble_protocol_settings(spec, "cycle7.5x3", base);
  EXPECT_EQ(c75.theta_rev, 7.5);
  EXPECT_EQ(c75.cycles, 3);
  const ProtocolSettings r05 = ensemble_protocol_settings(spec, "relax05", base);
  EXPECT_EQ(r05.preset, ProtocolPreset::relax);
  EXPECT_EQ(r05.theta_stop, 5.0);
  EXPECT_EQ(r05.hold_steps, 1234);
  EXPECT_EQ(ensemble_protocol_settings(spec, "relax11h500", base).hold_steps, 500);
  const ProtocolSettings large = ensemble_protocol_settings(spec, "large_cycle12", base);
  ASSERT_EQ(large.segments.size(), 3u);
  EXPECT_EQ(large.segments[0].target_deg, 12.0);
  EXPECT_EQ(large.segments[1].target_deg, -12.0);
  EXPECT_EQ(large.segments[0].rate_deg_per_step, 0.002);
  const ProtocolSettings ramp = ensemble_protocol_settings(spec, "ramp", base);
  EXPECT_EQ(ramp.preset, ProtocolPreset::custom);
  ASSERT_EQ(ramp.segments.size(), 2u);
  EXPECT_EQ(ramp.segments[0].target_deg, 4.0);
  EXPECT_EQ(ramp.segments[1].steps, 7);
  // The resolved file reads back to the same specification.
  const EnsembleSpec again = parse_ensemble_spec(ensemble_spec_toml(spec), "again.toml");
  EXPECT_EQ(again.protocols, spec.protocols);
  ASSERT_EQ(again.custom.size(), 1u);
  EXPECT_EQ(again.custom[0].segments.size(), 2u);
  EXPECT_EQ(ensemble_spec_toml(again), ensemble_spec_toml(spec));
}

}  // namespace
}  // namespace unjam
