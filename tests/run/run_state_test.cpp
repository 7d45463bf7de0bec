// The run state of a checkpoint: the onset rule and E_k at the onset survive a round trip, and a
// state written before they existed (version 1) still reads, with the rule unknown.
#include "run_state.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "byte_stream.hpp"

namespace unjam {
namespace {

RunState avalanche_state() {
  RunState s;
  s.protocol.segment = 1;
  s.protocol.avalanching = true;
  s.protocol.theta_a = 24.125;
  s.protocol.onset_step = 31415;
  s.protocol.onset_rule = OnsetRule::displacement;
  s.protocol.onset_ek = 3.5e-4;
  s.protocol.surface_disks = {4, 8};
  s.protocol.surface_x0 = {0.1, 0.2};
  s.protocol.surface_y0 = {0.3, 0.4};
  s.series_bytes = 1234;
  s.snapshots.push_back({100, 0.02, 0.1, "snap_000100"});
  s.max_overlap = 1e-7;
  return s;
}

TEST(RunState, OnsetRuleAndEnergyRoundTrip) {
  const RunState back = decode_run_state(encode_run_state(avalanche_state()));
  EXPECT_EQ(back.protocol.onset_rule, OnsetRule::displacement);
  EXPECT_EQ(back.protocol.onset_ek, 3.5e-4);
  EXPECT_EQ(back.protocol.theta_a, 24.125);
  EXPECT_EQ(back.protocol.surface_disks, avalanche_state().protocol.surface_disks);
  EXPECT_EQ(back.snapshots.at(0).stem, "snap_000100");
  EXPECT_EQ(back.max_overlap, 1e-7);
}

// Version 1 of the layout, field by field as its writer put them: the protocol block ends at
// `done`, without the rule and E_k.
std::vector<std::uint8_t> version_one(const RunState& s) {
  const ProtocolState& p = s.protocol;
  ByteWriter w;
  w.put(std::uint32_t{1});
  w.put(p.segment);
  w.put(p.segment_step);
  w.put(p.segment_start_deg);
  w.put(p.previous_tilt_deg);
  w.put(p.reversals);
  w.put(p.last_direction);
  w.put(p.avalanching);
  w.put(p.at_rest);
  w.put(p.calm_steps);
  w.put(p.ek_previous);
  w.put(p.theta_a);
  w.put(p.theta_r);
  w.put(p.onset_step);
  w.put(p.onset_slope);
  w.put(p.rearrangements);
  w.put_vector(p.surface_disks);
  w.put_vector(p.surface_x0);
  w.put_vector(p.surface_y0);
  w.put(p.done);
  w.put(s.series_bytes);
  w.put(s.timing_bytes);
  w.put(s.reference_taken);
  w.put(s.reference.volume0);
  for (double v :
       {s.reference.window.x0, s.reference.window.y0, s.reference.window.x1, s.reference.window.y1})
    w.put(v);
  w.put<std::uint64_t>(s.snapshots.size());
  for (const SnapshotEntry& e : s.snapshots) {
    w.put(e.step);
    w.put(e.time);
    w.put(e.tilt_deg);
    w.put_string(e.stem);
  }
  w.put(s.unconverged_steps);
  w.put(s.max_overlap);
  return w.take();
}

TEST(RunState, VersionOneReadsWithTheRuleUnknown) {
  const RunState back = decode_run_state(version_one(avalanche_state()));
  EXPECT_EQ(back.protocol.onset_rule, OnsetRule::none);
  EXPECT_TRUE(std::isnan(back.protocol.onset_ek));
  EXPECT_EQ(back.protocol.theta_a, 24.125);
  EXPECT_EQ(back.series_bytes, 1234u);
  EXPECT_EQ(back.snapshots.at(0).stem, "snap_000100");
}

// An onset rule beyond the enumeration is a corrupt state, refused rather than cast.
TEST(RunState, UnknownOnsetRuleIsRefused) {
  RunState s = avalanche_state();
  s.protocol.onset_rule = static_cast<OnsetRule>(7);
  EXPECT_THROW(decode_run_state(encode_run_state(s)), ByteStreamError);
}

}  // namespace
}  // namespace unjam
