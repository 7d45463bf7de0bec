// Every bad configuration is refused with one line "error: FILE:LINE: KEY: reason". The expected
// lines are written from the rules (the key's line in the input, its dotted path, the range of
// config_schema.hpp or the rule of config_check.cpp), not copied from the program's output.
#include <gtest/gtest.h>

#include <string>

#include "run_config.hpp"

namespace unjam {
namespace {

struct BadInput {
  const char* toml;
  const char* error;  // what() of the ConfigError, exactly
};

const BadInput bad_inputs[] = {
    // Unknown keys, with the nearest valid name when one is a likely typo.
    {"[solver]\ntlo = 1e-4\n", "error: bad.toml:2: solver.tlo: unknown key; did you mean 'tol'?"},
    {"[solvr]\ntol = 1e-4\n", "error: bad.toml:1: solvr: unknown key; did you mean 'solver'?"},
    {"colour = \"red\"\n",
     "error: bad.toml:1: colour: unknown key; expected one of: preset, name, gravity, pile, "
     "contact, time, solver, protocol, detector, measure, output"},
    {"[pile.extra]\nx = 1\n",
     "error: bad.toml:1: pile.extra: unknown key; expected one of: file, start, disks, d_min, "
     "d_max, density, box_length, column_fraction, fall_friction, seed, max_steps"},
    // Wrong TOML types.
    {"[pile]\ndisks = \"many\"\n",
     "error: bad.toml:2: pile.disks: expected an integer, got a string"},
    {"[pile]\ndisks = 1000.0\n", "error: bad.toml:2: pile.disks: expected an integer, got a float"},
    {"[solver]\ntol = \"small\"\n",
     "error: bad.toml:2: solver.tol: expected a number, got a string"},
    {"[solver]\nstrict = 1\n",
     "error: bad.toml:2: solver.strict: expected a boolean, got an integer"},
    {"pile = 3\n", "error: bad.toml:1: pile: expected a table, got an integer"},
    {"[output]\nsnapshot_angles = 10\n",
     "error: bad.toml:2: output.snapshot_angles: expected an array of numbers, got an integer"},
    {"[output]\nsnapshot_angles = [\n  5.0,\n  \"ten\",\n]\n",
     "error: bad.toml:4: output.snapshot_angles[1]: expected a number, got a string"},
    {"[protocol]\nsegments = 5\n",
     "error: bad.toml:2: protocol.segments: expected an array of tables, got an integer"},
    // Ranges of single keys.
    {"[pile]\ndisks = 0\n", "error: bad.toml:2: pile.disks: must be >= 1"},
    {"[pile]\ndisks = 3000000000\n", "error: bad.toml:2: pile.disks: must be <= 2147483647"},
    {"[pile]\nseed = -1\n", "error: bad.toml:2: pile.seed: must be >= 0"},
    {"[pile]\nmax_steps = 0\n", "error: bad.toml:2: pile.max_steps: must be >= 1"},
    {"[pile]\nfall_friction = -2\n", "error: bad.toml:2: pile.fall_friction: must be in [-1, 100]"},
    // -1 is the only negative value: "the contact law's mu" (config_limits.cpp).
    {"[pile]\nfall_friction = -0.5\n",
     "error: bad.toml:2: pile.fall_friction: must be -1 (the contact law's mu) or at least 0"},
    {"[contact]\nmu_grain = -0.1\n", "error: bad.toml:2: contact.mu_grain: must be >= 0"},
    {"[contact]\n\nmu_wall = -1\n", "error: bad.toml:3: contact.mu_wall: must be >= 0"},
    {"[time]\nh = 0\n", "error: bad.toml:2: time.h: must be > 0"},
    {"[time]\nh = nan\n", "error: bad.toml:2: time.h: must be a finite number"},
    {"[time]\ntheta = 0.4\n", "error: bad.toml:2: time.theta: must be in [0.5, 1]"},
    {"[time]\ntheta = 1.5\n", "error: bad.toml:2: time.theta: must be in [0.5, 1]"},
    {"[solver]\ntol = -1e-4\n", "error: bad.toml:2: solver.tol: must be > 0"},
    {"[solver]\nrelaxation = 2.0\n", "error: bad.toml:2: solver.relaxation: must be in (0, 2)"},
    {"[solver]\ncheck_every = 0\n", "error: bad.toml:2: solver.check_every: must be >= 1"},
    {"[protocol]\nrate = 0\n", "error: bad.toml:2: protocol.rate: must be > 0"},
    {"[protocol]\ntheta_rev = 90\n", "error: bad.toml:2: protocol.theta_rev: must be in (0, 90)"},
    {"[protocol]\ntheta_rev = 0.0\n", "error: bad.toml:2: protocol.theta_rev: must be in (0, 90)"},
    {"[output]\nsnapshot_angles = [5, 95]\n",
     "error: bad.toml:2: output.snapshot_angles[1]: must be in (-90, 90)"},
    {"name = \"my run\"\n",
     "error: bad.toml:1: name: must be a non-empty name of letters, digits, '.', '_', '-'"},
    // Names: presets, norms, segment kinds.
    {"preset = \"quik\"\n",
     "error: bad.toml:1: preset: unknown preset 'quik'; did you mean 'quick'?"},
    {"[solver]\nnorm = \"qm61\"\n",
     "error: bad.toml:2: solver.norm: unknown convergence norm 'qm61'; did you mean 'qm16'?"},
    {"[solver]\nnorm = \"lmgc90\"\n",
     "error: bad.toml:2: solver.norm: unknown convergence norm 'lmgc90'; expected one of: qm16, "
     "quad, maxm"},
    {"[protocol]\npreset = \"shake\"\n",
     "error: bad.toml:2: protocol.preset: unknown protocol 'shake'; expected one of: tilt, cycle, "
     "relax, custom, deposit"},
    {"[protocol]\npreset = \"cycel\"\n",
     "error: bad.toml:2: protocol.preset: unknown protocol 'cycel'; did you mean 'cycle'?"},
    // Rules between keys, reported on the key written in the file.
    {"[pile]\nd_min = 0.003\nd_max = 0.002\n",
     "error: bad.toml:3: pile.d_max: must be >= pile.d_min (0.003)"},
    {"[pile]\nd_min = 0.004\n", "error: bad.toml:2: pile.d_min: must be <= pile.d_max (0.003)"},
    {"[solver]\ncheck_every = 20\nmax_sweeps = 10\n",
     "error: bad.toml:3: solver.max_sweeps: must be >= solver.check_every (20)"},
    {"[solver]\nmethod = \"accelerated\"\norder = \"symmetric\"\n",
     "error: bad.toml:2: solver.method: \"accelerated\" needs solver.order = \"forward\" or "
     "\"backward\""},
    {"[detector]\nrest_energy = 0.1\n",
     "error: bad.toml:2: detector.rest_energy: must be < detector.avalanche_energy (0.01)"},
    {"preset = \"quick\"\n[measure]\nsurface_wall_margin = 40\n",
     "error: bad.toml:3: measure.surface_wall_margin: must be < pile.box_length / 2 (30)"},
    // Segments.
    {"[protocol]\npreset = \"custom\"\n",
     "error: bad.toml:2: protocol.preset: is 'custom' but no [[protocol.segments]] is given"},
    {"[[protocol.segments]]\nkind = \"hold\"\nsteps = 10\n",
     "error: bad.toml:1: protocol.segments: only used when protocol.preset = 'custom' (it is "
     "'cycle')"},
    {"[protocol]\npreset = \"custom\"\n[[protocol.segments]]\nkind = \"hold\"\nrate = 0.1\n",
     "error: bad.toml:5: protocol.segments[0].rate: not used by a 'hold' segment; its keys are: "
     "kind, steps"},
    {"[protocol]\npreset = \"custom\"\n[[protocol.segments]]\nsteps = 10\n",
     "error: bad.toml:3: protocol.segments[0].kind: missing; expected one of: rotate, hold, "
     "avalanche, settle"},
    {"[protocol]\npreset = \"custom\"\n[[protocol.segments]]\nkind = \"spin\"\n",
     "error: bad.toml:4: protocol.segments[0].kind: unknown segment kind 'spin'; expected one of: "
     "rotate, hold, avalanche, settle"},
    {"[protocol]\npreset = \"custom\"\n[[protocol.segments]]\nkind = \"hold\"\nsteps = 5\n"
     "[[protocol.segments]]\nkind = \"rotate\"\ntarget = 95.0\nrate = 0.01\n",
     "error: bad.toml:8: protocol.segments[1].target: must be in (-90, 90)"},
    {"[protocol]\npreset = \"custom\"\n[[protocol.segments]]\nkind = \"rotate\"\ntraget = 5.0\n",
     "error: bad.toml:5: protocol.segments[0].traget: unknown key; did you mean 'target'?"},
    // Of two problems, the one on the earlier line (not the earlier key of the schema).
    {"[solver]\ncheck_every = 0\ntol = 0\n", "error: bad.toml:2: solver.check_every: must be >= 1"},
};

TEST(ConfigErrors, EachBadInputGivesItsOneLineError) {
  ASSERT_GE(std::size(bad_inputs), 20u);
  for (const BadInput& bad : bad_inputs) {
    SCOPED_TRACE(bad.toml);
    try {
      parse_config(bad.toml, "bad.toml");
      ADD_FAILURE() << "accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()), bad.error);
    }
  }
}

// TOML syntax errors keep the same form; toml++ words the reason, so only the frame is checked.
TEST(ConfigErrors, SyntaxErrorIsOneLineWithItsLine) {
  try {
    parse_config("[pile]\ndisks = 10\nd_min = \n", "bad.toml");
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("error: bad.toml:3: invalid TOML: ", 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos);
    EXPECT_EQ(e.line(), 3);
  }
}

TEST(ConfigErrors, ParsedErrorCarriesItsParts) {
  try {
    parse_config("[solver]\ntol = 0\n", "run.toml");
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "run.toml");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "solver.tol");
    EXPECT_EQ(e.reason(), "must be > 0");
  }
}

TEST(ConfigErrors, MissingFileIsReported) {
  try {
    load_config("/nonexistent/run.toml");
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "error: /nonexistent/run.toml: cannot read the file");
  }
}

// A configuration built in code is held to the same rules, without a file and line.
void expect_invalid(const RunConfig& config, const std::string& error) {
  try {
    validate(config);
    ADD_FAILURE() << "accepted, expected " << error;
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), error);
  }
}

TEST(ConfigErrors, ValidateChecksConfigsBuiltInCode) {
  EXPECT_NO_THROW(validate(default_config()));
  RunConfig c = default_config();
  c.solver.tol = 0;
  expect_invalid(c, "error: solver.tol: must be > 0");
  c = default_config();
  c.protocol.preset = static_cast<ProtocolPreset>(99);
  expect_invalid(c,
                 "error: protocol.preset: unknown protocol '?'; expected one of: tilt, cycle, "
                 "relax, custom, deposit");
  c = default_config();
  c.protocol.preset = ProtocolPreset::custom;
  c.protocol.segments = {{SegmentKind::rotate, 10.0, 0.01, 0}, {SegmentKind::hold, 0.0, 0.0, 0}};
  expect_invalid(c, "error: protocol.segments[1].steps: must be >= 1");
  c = default_config();
  c.pile.seed = ~std::uint64_t{0};
  expect_invalid(c, "error: pile.seed: must be <= 9223372036854775807");
}

}  // namespace
}  // namespace unjam
