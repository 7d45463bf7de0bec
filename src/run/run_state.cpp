#include "run_state.hpp"

#include "byte_stream.hpp"

namespace unjam {
namespace {
// Version 2 added the onset rule and E_k at the onset; a version-1 state (a checkpoint or a
// pile file of an earlier unjam) still reads, with the rule unknown (none, E_k NaN).
constexpr std::uint32_t kRunStateVersion = 2;

void put_protocol(ByteWriter& w, const ProtocolState& p) {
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
  w.put(static_cast<std::uint8_t>(p.onset_rule));
  w.put(p.onset_ek);
}

OnsetRule get_onset_rule(ByteReader& r) {
  const auto rule = r.get<std::uint8_t>();
  if (rule > static_cast<std::uint8_t>(OnsetRule::displacement))
    throw ByteStreamError("run state: unknown onset rule");
  return static_cast<OnsetRule>(rule);
}

ProtocolState get_protocol(ByteReader& r, std::uint32_t version) {
  ProtocolState p;
  p.segment = r.get<int>();
  p.segment_step = r.get<std::int64_t>();
  p.segment_start_deg = r.get<double>();
  p.previous_tilt_deg = r.get<double>();
  p.reversals = r.get<int>();
  p.last_direction = r.get<int>();
  p.avalanching = r.get<bool>();
  p.at_rest = r.get<bool>();
  p.calm_steps = r.get<std::int64_t>();
  p.ek_previous = r.get<double>();
  p.theta_a = r.get<double>();
  p.theta_r = r.get<double>();
  p.onset_step = r.get<std::int64_t>();
  p.onset_slope = r.get<double>();
  p.rearrangements = r.get<int>();
  p.surface_disks = r.get_vector<std::int32_t>();
  p.surface_x0 = r.get_vector<double>();
  p.surface_y0 = r.get_vector<double>();
  p.done = r.get<bool>();
  if (version >= 2) {
    p.onset_rule = get_onset_rule(r);
    p.onset_ek = r.get<double>();
  }
  return p;
}
}  // namespace

std::vector<std::uint8_t> encode_run_state(const RunState& s) {
  ByteWriter w;
  w.put(kRunStateVersion);
  put_protocol(w, s.protocol);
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

RunState decode_run_state(const std::vector<std::uint8_t>& bytes) {
  ByteReader r(bytes);
  const auto version = r.get<std::uint32_t>();
  if (version < 1 || version > kRunStateVersion)
    throw ByteStreamError("run state: unknown version");
  RunState s;
  s.protocol = get_protocol(r, version);
  s.series_bytes = r.get<std::uint64_t>();
  s.timing_bytes = r.get<std::uint64_t>();
  s.reference_taken = r.get<bool>();
  s.reference.volume0 = r.get<double>();
  for (double* v : {&s.reference.window.x0, &s.reference.window.y0, &s.reference.window.x1,
                    &s.reference.window.y1})
    *v = r.get<double>();
  const auto n = r.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < n; ++k) {
    SnapshotEntry e;
    e.step = r.get<std::int64_t>();
    e.time = r.get<double>();
    e.tilt_deg = r.get<double>();
    e.stem = r.get_string();
    s.snapshots.push_back(e);
  }
  s.unconverged_steps = r.get<std::int64_t>();
  s.max_overlap = r.get<double>();
  if (!r.at_end()) throw ByteStreamError("run state: trailing bytes");
  return s;
}

}  // namespace unjam
