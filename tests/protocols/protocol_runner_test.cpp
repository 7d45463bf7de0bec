// The protocol schedule: θ_g(step) follows the segments exactly, with the labels of SPEC §4.
// A static world is enough: rotations and holds do not depend on the physics.
#include "protocol_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace unjam {
namespace {

World one_disk() {
  World w;
  w.box.length = 0.05;
  w.disks.add({0.025, 0.00125}, 0.00125, 2600);
  return w;
}

struct Row {
  double theta;
  SampleLabels labels;
};

std::vector<Row> drive(ProtocolRunner& runner, World& w, int cap = 100000) {
  std::vector<Row> rows;
  while (runner.prepare_step(w) && cap-- > 0) {
    ++w.step;
    runner.after_step(w);
    rows.push_back({w.tilt_deg, runner.labels(w)});
  }
  return rows;
}

TEST(BuildSegments, CyclePreset) {
  ProtocolSettings p;
  p.preset = ProtocolPreset::cycle;
  p.theta_rev = 18;
  p.cycles = 2;
  p.final_avalanche = true;
  const std::vector<Segment> s = build_segments(p);
  // 0 → 18, (→ −18 → 18) × 2, → −18, avalanche: Fig. 2 then Fig. 3b.
  ASSERT_EQ(s.size(), 7u);
  const double targets[] = {18, -18, 18, -18, 18, -18};
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(s[k].kind, SegmentKind::rotate);
    EXPECT_EQ(s[k].target_deg, targets[k]);
  }
  EXPECT_EQ(s[6].kind, SegmentKind::avalanche);
}

TEST(ProtocolRunner, CycleFollowsTheScheduleRowByRow) {
  ProtocolSettings p;
  p.preset = ProtocolPreset::cycle;
  p.theta_rev = 2.0;
  p.cycles = 2;
  p.rate_deg_per_step = 0.5;
  ProtocolRunner runner(build_segments(p), {}, {});
  World w = one_disk();
  const std::vector<Row> rows = drive(runner, w);
  // 2/0.5 = 4 steps up, then each cycle 8 down and 8 up: 4 + 2·16 = 36 steps.
  ASSERT_EQ(rows.size(), 36u);
  for (int k = 0; k < 36; ++k) {
    // Closed form of the triangle wave 0 → 2 → −2 → 2 → −2 → 2 at 0.5°/step.
    const int s = k + 1;
    double theta;
    int segment, cycle;
    if (s <= 4) {
      theta = 0.5 * s, segment = 0, cycle = 0;
    } else {
      const int u = s - 4, half = (u - 1) / 8, j = u - 8 * half;
      theta = half % 2 == 0 ? 2.0 - 0.5 * j : -2.0 + 0.5 * j;
      segment = 1 + half;
      cycle = 1 + half / 2;
    }
    // Loading while |θ| grows; the step that reaches 0 from either side is unloading.
    const bool loading = s <= 4 || (segment % 2 == 1 ? theta < 0 : theta > 0);
    SCOPED_TRACE("step " + std::to_string(s));
    EXPECT_DOUBLE_EQ(rows[k].theta, theta);
    EXPECT_EQ(rows[k].labels.segment, segment);
    EXPECT_EQ(rows[k].labels.cycle, cycle);
    EXPECT_EQ(rows[k].labels.branch, loading ? Branch::loading : Branch::unloading);
  }
  EXPECT_TRUE(runner.finished());
}

TEST(ProtocolRunner, RelaxRotatesThenHolds) {
  ProtocolSettings p;
  p.preset = ProtocolPreset::relax;
  p.theta_stop = 1.0;
  p.rate_deg_per_step = 0.3;
  p.hold_steps = 5;
  ProtocolRunner runner(build_segments(p), {}, {});
  World w = one_disk();
  const std::vector<Row> rows = drive(runner, w);
  // ⌈1/0.3⌉ = 4 steps to land exactly on 1°, then 5 held steps.
  ASSERT_EQ(rows.size(), 9u);
  EXPECT_DOUBLE_EQ(rows[2].theta, 0.9);
  EXPECT_EQ(rows[3].theta, 1.0);
  for (int k = 4; k < 9; ++k) {
    EXPECT_EQ(rows[k].theta, 1.0);
    EXPECT_EQ(rows[k].labels.branch, Branch::hold);
    EXPECT_EQ(rows[k].labels.segment, 1);
  }
}

TEST(ProtocolRunner, AvalancheOnsetAndRestFromTheEnergy) {
  // Onset when E_k per grain exceeds the threshold and rises; θ_a is θ_g then; rest when
  // E_k falls below rest_energy; θ_r = θ_g − surface slope (a single flat disk: slope 0).
  ProtocolSettings p;
  p.preset = ProtocolPreset::tilt;
  p.rate_deg_per_step = 0.25;
  DetectorSettings det;
  det.avalanche_min_drop = 0.0;  // a lone disk's slope never drops: every event counts
  ProtocolRunner runner(build_segments(p), det, {});
  World w = one_disk();
  const double mgd = w.disks.m[0] * w.gravity * 2 * w.disks.r[0];
  auto set_energy = [&](double e) {  // E_k per grain / (m g d) = e, as translation
    w.disks.vx[0] = std::sqrt(2 * e * mgd / w.disks.m[0]);
  };
  int steps = 0;
  while (runner.prepare_step(w)) {
    ++steps;
    // Quiet until 5°, a growing flow up to step 40, then a decay.
    const double e = w.tilt_deg < 5.0 ? 0.0 : steps < 40 ? 0.02 * steps : 1e-7;
    set_energy(e);
    runner.after_step(w);
    ASSERT_LT(steps, 100);
  }
  // 5° is reached at step 20 (0.25°/step); E_k = 0.4 > 0.01 and rising there, and no disk of
  // the surface has moved (the velocity is set, the position is not): the energy rule, with the
  // E_k it saw (0.02 × 20, to the rounding of v = √(2 e m g d / m) squared back).
  EXPECT_DOUBLE_EQ(runner.state().theta_a, 5.0);
  EXPECT_EQ(runner.state().onset_rule, OnsetRule::energy);
  EXPECT_NEAR(runner.state().onset_ek, 0.4, 1e-12);
  EXPECT_EQ(steps, 40);
  EXPECT_NEAR(runner.state().theta_r, 5.0, 1e-12);
}

}  // namespace
}  // namespace unjam

namespace unjam {
namespace {

// The displacement criterion: the median surface grain moving more than d̄ within a window of
// avalanche_window steps is an onset; the same distance crept over many windows is not.
TEST(ProtocolRunner, SurfaceDisplacementWithinAWindowIsAnOnsetCreepIsNot) {
  auto run = [](double step_per_step) {
    World w;
    const double r = 0.00125, d = 2 * r;
    w.box.length = 40 * d;
    for (int k = 0; k < 40; ++k) w.disks.add({(k + 0.5) * d, r}, r, 2600);
    ProtocolSettings p;
    p.preset = ProtocolPreset::tilt;
    p.rate_deg_per_step = 0.01;
    DetectorSettings det;
    det.avalanche_window = 100;
    MeasureSettings m;
    m.surface_wall_margin = 1;
    ProtocolRunner runner(build_segments(p), det, m);
    for (int s = 0; s < 1000 && runner.prepare_step(w); ++s) {
      for (auto& x : w.disks.x) x += step_per_step * d;  // the whole layer translates downhill
      runner.after_step(w);
      if (runner.state().avalanching) {
        // The disks are moved, never given a velocity: E_k = 0, so only this rule can fire.
        EXPECT_EQ(runner.state().onset_rule, OnsetRule::displacement);
        EXPECT_EQ(runner.state().onset_ek, 0.0);
        return s;
      }
    }
    return -1;
  };
  // 0.005 d per step: 0.5 d per window, 5 d in all, never d within one window.
  EXPECT_EQ(run(0.005), -1);
  // 0.02 d per step: d̄ is passed within the first window, at the 50th or 51st step (the sum of
  // 50 increments of 0.02 d lands within rounding of d).
  EXPECT_NEAR(run(0.02), 49.5, 0.5);
}

}  // namespace
}  // namespace unjam

namespace unjam {
namespace {

// An event after which the slope has not dropped by avalanche_min_drop is a rearrangement: the
// rotation resumes from the angle where it stopped, and the search goes on (here to theta_max,
// since a lone disk's slope never drops).
TEST(ProtocolRunner, EventWithoutSlopeDropIsARearrangementAndTheRotationResumes) {
  ProtocolSettings p;
  p.preset = ProtocolPreset::tilt;
  p.rate_deg_per_step = 0.25;
  p.theta_max = 10.0;
  DetectorSettings det;  // avalanche_min_drop = 1°
  ProtocolRunner runner(build_segments(p), det, {});
  World w = one_disk();
  const double mgd = w.disks.m[0] * w.gravity * 2 * w.disks.r[0];
  std::vector<double> angles;
  int steps = 0;
  while (runner.prepare_step(w) && ++steps < 200) {
    angles.push_back(w.tilt_deg);
    // A burst of kinetic energy for 10 steps once 5° is passed, then quiet.
    const bool burst = w.tilt_deg >= 5.0 && runner.state().rearrangements == 0 && steps < 31;
    w.disks.vx[0] = burst ? std::sqrt(2 * 0.5 * mgd / w.disks.m[0]) * steps / 30.0 : 0.0;
    runner.after_step(w);
  }
  EXPECT_EQ(runner.state().rearrangements, 1);
  EXPECT_TRUE(std::isnan(runner.state().theta_a));
  // A rearrangement was not the avalanche: its rule and E_k are forgotten with its θ_a.
  EXPECT_EQ(runner.state().onset_rule, OnsetRule::none);
  EXPECT_TRUE(std::isnan(runner.state().onset_ek));
  // θ_g went 0.25 … 5 (20 steps), held at 5 during the burst, then on from 5 to 10.
  EXPECT_EQ(angles.back(), 10.0);
  for (std::size_t k = 1; k < angles.size(); ++k) EXPECT_GE(angles[k], angles[k - 1]);
}

}  // namespace
}  // namespace unjam
