// Defaults, presets and the resolved configuration read back exactly: every field compared one
// by one with EXPECT_EQ, doubles bit for bit (the writer prints the shortest round-trip form,
// so no tolerance is needed or allowed).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "config_presets.hpp"
#include "config_text.hpp"
#include "run_config.hpp"

namespace unjam {
namespace {

void expect_same_segments(const std::vector<Segment>& a, const std::vector<Segment>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE("segment " + std::to_string(i));
    EXPECT_EQ(a[i].kind, b[i].kind);
    EXPECT_EQ(a[i].target_deg, b[i].target_deg);
    EXPECT_EQ(a[i].rate_deg_per_step, b[i].rate_deg_per_step);
    EXPECT_EQ(a[i].steps, b[i].steps);
  }
}

// Written out member by member from the structs (not through the schema under test).
void expect_same(const RunConfig& a, const RunConfig& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.pile_file, b.pile_file);
  EXPECT_EQ(a.gravity, b.gravity);
  EXPECT_EQ(a.alert_factor, b.alert_factor);
  EXPECT_EQ(a.pile.disks, b.pile.disks);
  EXPECT_EQ(a.pile.d_min, b.pile.d_min);
  EXPECT_EQ(a.pile.d_max, b.pile.d_max);
  EXPECT_EQ(a.pile.density, b.pile.density);
  EXPECT_EQ(a.pile.box_length, b.pile.box_length);
  EXPECT_EQ(a.pile.column_fraction, b.pile.column_fraction);
  EXPECT_EQ(a.pile.fall_friction, b.pile.fall_friction);
  EXPECT_EQ(a.pile.seed, b.pile.seed);
  EXPECT_EQ(a.pile.max_steps, b.pile.max_steps);
  EXPECT_EQ(a.h, b.h);
  EXPECT_EQ(a.theta, b.theta);
  EXPECT_EQ(a.contact.mu_grain, b.contact.mu_grain);
  EXPECT_EQ(a.contact.mu_wall, b.contact.mu_wall);
  const SolverSettings &sa = a.solver, &sb = b.solver;
  EXPECT_EQ(sa.norm, sb.norm);
  EXPECT_EQ(sa.tol, sb.tol);
  EXPECT_EQ(sa.cadence, sb.cadence);
  EXPECT_EQ(sa.check_every, sb.check_every);
  EXPECT_EQ(sa.first_check, sb.first_check);
  EXPECT_EQ(sa.order, sb.order);
  EXPECT_EQ(sa.max_sweeps, sb.max_sweeps);
  EXPECT_EQ(sa.relaxation, sb.relaxation);
  EXPECT_EQ(sa.shuffle, sb.shuffle);
  EXPECT_EQ(sa.shuffle_seed, sb.shuffle_seed);
  EXPECT_EQ(sa.strict, sb.strict);
  EXPECT_EQ(sa.method, sb.method);
  EXPECT_EQ(sa.accelerate_after, sb.accelerate_after);
  EXPECT_EQ(sa.anderson_after, sb.anderson_after);
  const ProtocolSettings &pa = a.protocol, &pb = b.protocol;
  EXPECT_EQ(pa.preset, pb.preset);
  EXPECT_EQ(pa.rate_deg_per_step, pb.rate_deg_per_step);
  EXPECT_EQ(pa.theta_rev, pb.theta_rev);
  EXPECT_EQ(pa.cycles, pb.cycles);
  EXPECT_EQ(pa.final_avalanche, pb.final_avalanche);
  EXPECT_EQ(pa.theta_stop, pb.theta_stop);
  EXPECT_EQ(pa.hold_steps, pb.hold_steps);
  EXPECT_EQ(pa.theta_max, pb.theta_max);
  expect_same_segments(pa.segments, pb.segments);
  EXPECT_EQ(a.detector.avalanche_energy, b.detector.avalanche_energy);
  EXPECT_EQ(a.detector.avalanche_displacement, b.detector.avalanche_displacement);
  EXPECT_EQ(a.detector.avalanche_window, b.detector.avalanche_window);
  EXPECT_EQ(a.detector.avalanche_min_drop, b.detector.avalanche_min_drop);
  EXPECT_EQ(a.detector.rest_energy, b.detector.rest_energy);
  EXPECT_EQ(a.detector.settle_energy, b.detector.settle_energy);
  EXPECT_EQ(a.detector.settle_steps, b.detector.settle_steps);
  EXPECT_EQ(a.measure.nu_crit, b.measure.nu_crit);
  EXPECT_EQ(a.measure.correlation, b.measure.correlation);
  EXPECT_EQ(a.measure.depth_bin, b.measure.depth_bin);
  EXPECT_EQ(a.measure.surface_bin, b.measure.surface_bin);
  EXPECT_EQ(a.measure.surface_wall_margin, b.measure.surface_wall_margin);
  EXPECT_EQ(a.measure.window_margin, b.measure.window_margin);
  EXPECT_EQ(a.output.sample_every, b.output.sample_every);
  EXPECT_EQ(a.output.include_deposition, b.output.include_deposition);
  EXPECT_EQ(a.output.unconverged_problems, b.output.unconverged_problems);
  EXPECT_EQ(a.output.snapshot_angles, b.output.snapshot_angles);
  EXPECT_EQ(a.output.snapshot_every, b.output.snapshot_every);
  EXPECT_EQ(a.output.pictures, b.output.pictures);
  EXPECT_EQ(a.output.checkpoint_minutes, b.output.checkpoint_minutes);
  EXPECT_EQ(a.output.progress_seconds, b.output.progress_seconds);
}

TEST(ConfigRoundTrip, DefaultTextGivesTheDefaults) {
  expect_same(parse_config(default_config_toml(), "defaults"), default_config());
}

TEST(ConfigRoundTrip, EmptyFileGivesTheDefaults) {
  expect_same(parse_config("", "empty.toml"), default_config());
}

// Every key line of the default text says what the key is: "key = value  # meaning [unit]".
TEST(ConfigRoundTrip, EveryDefaultKeyHasAComment) {
  std::istringstream lines(default_config_toml());
  int keys = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#' || line[0] == '[') continue;
    ++keys;
    EXPECT_NE(line.find(" = "), std::string::npos) << line;
    EXPECT_NE(line.find("  # "), std::string::npos) << line;
  }
  // 2 top-level + pile 11 + contact 5 + time 2 + solver 14 + protocol 8 + detector 7 + measure 6
  // + output 9 keys (segments are shown commented out).
  EXPECT_EQ(keys, 64);
}

// The alert distance is derived where the run starts: 0.1 × r_min = 0.1 × 1 mm. One rounded
// product: 1 ulp; so is the overlap slop, 1e-4 × d̄. The other step settings are the configuration's
// own.
TEST(ConfigRoundTrip, AlertDistanceIsDerivedFromTheSmallestRadius) {
  const RunConfig c = parse_config("[time]\nh = 1e-4\n[contact]\nmu_wall = 0.25\n", "a.toml");
  const StepSettings s = step_settings(c, 1e-3, 2.5e-3);
  EXPECT_NEAR(s.detection.alert, 1e-4, 1e-4 * 2.3e-16);
  EXPECT_EQ(s.h, 1e-4);
  EXPECT_EQ(s.law.mu_wall, 0.25);
  EXPECT_EQ(s.law.mu_grain, 0.5);
  EXPECT_NEAR(s.law.overlap_slop, 2.5e-7, 2.5e-7 * 2.3e-16);  // 1e-4 d̄, d̄ = 2.5 mm
  const RunConfig wider = parse_config("[contact]\nalert_factor = 0.25\n", "alert.toml");
  EXPECT_NEAR(step_settings(wider, 1e-3, 2.5e-3).detection.alert, 2.5e-4, 2.5e-4 * 2.3e-16);
}

// presets/paper.toml was written from the SPEC's numbers; the struct defaults from the headers.
TEST(ConfigPresets, PaperPresetIsTheDefaults) {
  const std::optional<std::string_view> paper = preset_toml("paper");
  ASSERT_TRUE(paper);
  expect_same(parse_config(*paper, "paper.toml"), default_config());
  expect_same(parse_config("preset = \"paper\"\n", "run.toml"), default_config());
}

TEST(ConfigPresets, EmbeddedPresetsMatchTheFiles) {
  for (const std::string_view name : preset_names()) {
    std::ifstream file(std::string(UNJAM_PRESET_DIR) + "/" + std::string(name) + ".toml");
    std::ostringstream text;
    text << file.rdbuf();
    EXPECT_EQ(*preset_toml(name), text.str()) << name;
  }
}

// The quick pile keeps the paper's proportions: thickness ∝ N / L, so thickness / length is kept
// when L ∝ √N: L_quick / L_paper = √(1000 / 4000) = 0.5 exactly. Everything else, the rate and
// the time step included, is the paper's.
TEST(ConfigPresets, QuickPresetIsASmallerPileOfTheSameShape) {
  const RunConfig quick = parse_config(*preset_toml("quick"), "quick.toml");
  const RunConfig paper = default_config();
  EXPECT_EQ(quick.pile.disks, 1000);
  EXPECT_EQ(quick.pile.box_length / paper.pile.box_length,
            std::sqrt(double(quick.pile.disks) / paper.pile.disks));
  EXPECT_EQ(quick.protocol.rate_deg_per_step, 0.001);
  EXPECT_EQ(quick.h, 2e-4);
  RunConfig expected = paper;
  expected.pile.disks = 1000;
  expected.pile.box_length = 60;
  expect_same(quick, expected);
}

TEST(ConfigPresets, FileOverridesItsPreset) {
  const RunConfig c = parse_config(
      "preset = \"quick\"\nname = \"q1\"\n[pile]\ndisks = 500\n[protocol]\npreset = \"tilt\"\n",
      "run.toml");
  RunConfig expected = parse_config(*preset_toml("quick"), "quick.toml");
  expected.name = "q1";
  expected.pile.disks = 500;
  expected.protocol.preset = ProtocolPreset::tilt;
  expect_same(c, expected);
}

// A configuration with awkward values in every field: doubles that need 17 digits, extreme
// integers, escapes in strings, segments of every kind.
RunConfig awkward_config() {
  RunConfig c = default_config();
  c.name = "run-7_b.2";
  c.pile_file = "piles/\"odd\" \\ name\twith tab é.h5";
  c.gravity = 9.80665;
  c.alert_factor = 1.0 / 3.0;
  c.pile = {12345,
            0.1 + 0.2,
            std::nextafter(0.4, 1.0),
            2500.5,
            77.7,
            0.123456789012345678,
            9223372036854775807u,
            1,
            1.0 / 7.0};
  c.h = 1e-4 / 3;
  c.theta = 0.5000000000000001;
  c.contact.mu_grain = 0.3;
  c.contact.mu_wall = 0.0;
  SolverSettings& s = c.solver;
  s.norm = ConvergenceNorm::maxm;
  s.tol = 5e-324 * 1e10;
  s.cadence = CheckCadence::fixed;
  s.check_every = 7;
  s.first_check = 3;
  s.order = SweepOrder::symmetric;  // plain sweeps only: the momentum diverges with it
  s.method = SolverMethod::nlgs;
  s.max_sweeps = 70001;
  s.relaxation = 1.9999999999999998;
  s.shuffle = true;
  s.shuffle_seed = 42u;
  s.strict = true;
  s.accelerate_after = 2147483647;
  s.anderson_after = 65537;
  c.protocol.preset = ProtocolPreset::custom;
  c.protocol.rate_deg_per_step = 0.0003;
  c.protocol.segments = {{SegmentKind::settle, 0.0, 0.0, 0},
                         {SegmentKind::rotate, -17.999999999999996, 1.0 / 7.0, 0},
                         {SegmentKind::hold, 0.0, 0.0, 9000000000},
                         {SegmentKind::avalanche, 0.0, 2e-3, 0},
                         {SegmentKind::settle, 0.0, 0.0, 123}};
  c.detector = {0.02, 1.5, 777, 0.25, 3e-7, 1.7976931348623157e-300, 1};
  c.measure = {0.07999999999999999, CorrelationMethod::clusters, 2.5, 0.75, 3.25, 0.0};
  c.output = {1, {-89.99999999999999, 0.0, 1e-7, 45.5}, 1000, false, 0.5, 1e300};
  c.output.include_deposition = false;
  c.output.unconverged_problems = 2147483647;
  return c;
}

TEST(ConfigRoundTrip, ResolvedTextGivesTheConfigBack) {
  const RunConfig c = awkward_config();
  ASSERT_NO_THROW(validate(c));
  const std::string text = resolved_config_toml(c);
  const RunConfig back = parse_config(text, "config.toml");
  expect_same(back, c);
  EXPECT_EQ(resolved_config_toml(back), text);  // and writing it again gives the same bytes
}

TEST(ConfigRoundTrip, AcceleratedMethodRoundTrips) {
  RunConfig c = awkward_config();
  c.solver.order = SweepOrder::backward;
  c.solver.method = SolverMethod::accelerated;
  c.solver.accelerate_after = 0;
  ASSERT_NO_THROW(validate(c));
  const RunConfig back = parse_config(resolved_config_toml(c), "config.toml");
  expect_same(back, c);
  EXPECT_EQ(back.solver.method, SolverMethod::accelerated);
}

TEST(ConfigRoundTrip, EveryProtocolPresetIsAccepted) {
  for (const char* preset : {"tilt", "cycle", "relax", "deposit"}) {
    const std::string text = "[protocol]\npreset = \"" + std::string(preset) + "\"\n";
    EXPECT_EQ(preset_name(parse_config(text, "run.toml").protocol.preset), preset);
  }
}

TEST(ConfigRoundTrip, ResolvedDefaultsGiveTheDefaults) {
  expect_same(parse_config(resolved_config_toml(default_config()), "config.toml"),
              default_config());
}

TEST(ConfigRoundTrip, LoadConfigReadsAFile) {
  const std::string path = ::testing::TempDir() + "unjam_config_test.toml";
  {
    std::ofstream out(path);
    out << resolved_config_toml(awkward_config());
  }
  expect_same(load_config(path), awkward_config());
  std::remove(path.c_str());
}

// Numbers are written so that TOML reads a float back, with the shortest exact digits.
TEST(ConfigText, NumbersAndStrings) {
  EXPECT_EQ(toml_float(4000), "4000.0");
  EXPECT_EQ(toml_float(2e-4), "2e-04");
  EXPECT_EQ(toml_float(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(toml_float(-0.0), "-0.0");
  EXPECT_EQ(toml_string("a\"b\\c\n"), "\"a\\\"b\\\\c\\u000A\"");
}

TEST(ConfigText, EditDistance) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);  // the textbook example
  EXPECT_EQ(edit_distance("tlo", "tol"), 1);         // one transposition
  EXPECT_EQ(edit_distance("", "abc"), 3);
  EXPECT_EQ(edit_distance("same", "same"), 0);
  const std::string_view keys[] = {"tol", "norm", "check_every"};
  EXPECT_EQ(nearest_name("chek_every", keys), "check_every");
  EXPECT_FALSE(nearest_name("tolerance", keys));  // 6 edits from "tol": not a typo
}

}  // namespace
}  // namespace unjam
