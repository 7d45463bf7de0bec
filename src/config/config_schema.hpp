// The schemas of the run configuration and of the ensemble file, written once: every table and key
// in file order, with the member it fills, its allowed range and its comment (meaning [unit]). The
// parser, the checker and the writers are visitors walked over this list, so a key added here is
// parsed, checked and printed everywhere.
//
// A visitor V provides
//   void table(std::string_view name, std::string_view comment);   // "" = top level
//   template <class T> void field(std::string_view key, T& value, Limits, std::string_view
//   comment); template <class T, class E> void choice(std::string_view key, T& value, const
//   Choices<E>&, std::string_view comment); void segments(std::string_view key,
//   std::vector<Segment>& value, std::string_view comment);
// and, for the ensemble file, void names(std::string_view key, std::vector<std::string>& value,
//   std::string_view comment) (an array of strings, checked as protocol names) and
//   void custom_protocols(std::string_view key, std::vector<CustomProtocol>&, comment).
// with T one of bool, int, std::int64_t, std::uint64_t, double, std::string, std::vector<double>.
#pragma once

#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "ensemble_config.hpp"
#include "protocol_catalogue.hpp"
#include "run_config.hpp"

namespace unjam {

// Allowed range of a number (each element of an array of numbers): lo <(=) value <(=) hi.
struct Limits {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  // value > lo rather than ≥
  bool hi_open = false;  // value < hi rather than ≤
};
constexpr Limits any{};
constexpr Limits positive{0, std::numeric_limits<double>::infinity(), true, false};  // > 0
constexpr Limits non_negative{0, std::numeric_limits<double>::infinity(), false, false};
constexpr Limits at_least_one{1, std::numeric_limits<double>::infinity(), false, false};
constexpr Limits open_angle{-90, 90, true, true};  // an angle in (−90°, 90°)

template <class E>
struct NamedValue {
  std::string_view name;
  E value;
};
// The names a string key may take: `noun` names the kind of thing in error messages.
template <class E>
struct Choices {
  std::string_view noun;
  std::span<const NamedValue<E>> values;
};

inline constexpr NamedValue<ConvergenceNorm> norm_names[] = {{"qm16", ConvergenceNorm::qm16},
                                                             {"quad", ConvergenceNorm::quad},
                                                             {"maxm", ConvergenceNorm::maxm}};
inline constexpr NamedValue<CheckCadence> cadence_names[] = {{"adaptive", CheckCadence::adaptive},
                                                             {"fixed", CheckCadence::fixed}};
inline constexpr NamedValue<SweepOrder> order_names[] = {{"forward", SweepOrder::forward},
                                                         {"backward", SweepOrder::backward},
                                                         {"symmetric", SweepOrder::symmetric}};
inline constexpr NamedValue<SolverMethod> method_names[] = {
    {"nlgs", SolverMethod::nlgs}, {"accelerated", SolverMethod::accelerated}};
inline constexpr NamedValue<CorrelationMethod> correlation_names[] = {
    {"disks", CorrelationMethod::disks},
    {"cells", CorrelationMethod::cells},
    {"clusters", CorrelationMethod::clusters}};
inline constexpr NamedValue<SegmentKind> segment_kind_names[] = {
    {"rotate", SegmentKind::rotate},
    {"hold", SegmentKind::hold},
    {"avalanche", SegmentKind::avalanche},
    {"settle", SegmentKind::settle}};
template <ProtocolPreset P>
inline constexpr NamedValue<ProtocolPreset> preset_entry{preset_name(P), P};
inline constexpr NamedValue<ProtocolPreset> protocol_names[] = {
    preset_entry<ProtocolPreset::tilt>, preset_entry<ProtocolPreset::cycle>,
    preset_entry<ProtocolPreset::relax>, preset_entry<ProtocolPreset::custom>,
    preset_entry<ProtocolPreset::deposit>};

// The paper's protocols an ensemble file may name, from the catalogue.
inline const Choices<std::string_view>& standard_protocol_choices() {
  static const std::vector<NamedValue<std::string_view>> names = [] {
    std::vector<NamedValue<std::string_view>> list;
    for (const StandardProtocol& p : standard_protocols()) list.push_back({p.name, p.name});
    return list;
  }();
  static const Choices<std::string_view> choices{"protocol", names};
  return choices;
}

inline constexpr NamedValue<std::string_view> pile_start_names[] = {
    {"auto", "auto"}, {"new", "new"}, {"continue", "continue"}};

inline constexpr Choices<ConvergenceNorm> norm_choices{"convergence norm", norm_names};
inline constexpr Choices<CheckCadence> cadence_choices{"check cadence", cadence_names};
inline constexpr Choices<SweepOrder> order_choices{"sweep order", order_names};
inline constexpr Choices<SolverMethod> method_choices{"solver method", method_names};
inline constexpr Choices<CorrelationMethod> correlation_choices{"correlation method",
                                                                correlation_names};
inline constexpr Choices<SegmentKind> segment_kind_choices{"segment kind", segment_kind_names};
inline constexpr Choices<ProtocolPreset> protocol_choices{"protocol", protocol_names};
inline constexpr Choices<std::string_view> pile_start_choices{"pile start", pile_start_names};

template <class V>
void visit_pile_fields(RunConfig& c, V& v) {
  v.table("pile", "the grains and the box; deposited from `seed` unless `file` is given");
  v.field("file", c.pile_file, any,
          "start from this saved pile instead of depositing one; \"\" = deposit");
  v.choice("start", c.pile_start, pile_start_choices,
           "from `file`: \"new\" starts the protocol at step 0, time 0, theta_g = 0; "
           "\"continue\" keeps the saved state (theta_g, step, time, velocities, contacts) and "
           "the protocol position of a run's snapshot; \"auto\" = new for a pile at theta_g = 0 "
           "without a protocol position, else an error");
  v.field("disks", c.pile.disks, at_least_one, "number of disks N");
  v.field("d_min", c.pile.d_min, positive, "smallest diameter [m]");
  v.field("d_max", c.pile.d_max, positive, "largest diameter [m]; d uniform in [d_min, d_max]");
  v.field("density", c.pile.density, positive, "grain density rho [kg/m^3]");
  v.field("box_length", c.pile.box_length, positive, "box length L [mean diameters]");
  // Random sequential addition of disks jams near a solid fraction of 0.547.
  v.field("column_fraction", c.pile.column_fraction, Limits{0, 0.5, true, false},
          "solid fraction of the loose column the disks start in [-], at most 0.5");
  v.field("fall_friction", c.pile.fall_friction, Limits{-1, 100},
          "mu of the fall, grain-grain and grain-wall; the pile settles at it, then again at "
          "the contact law's mu_grain, mu_wall; -1 = the contact law's mu, one settling [-]");
  v.field("seed", c.pile.seed, non_negative, "seed of the random placement");
  v.field("max_steps", c.pile.max_steps, at_least_one, "cap of the settling [steps]");
}

template <class V>
void visit_step_fields(RunConfig& c, V& v) {
  v.table("contact", "contact law and detection");
  v.field("mu_grain", c.contact.mu_grain, non_negative, "friction coefficient grain-grain [-]");
  v.field("mu_wall", c.contact.mu_wall, non_negative, "friction coefficient grain-wall [-]");
  v.field("overlap_recovery", c.contact.overlap_recovery, Limits{0, 1},
          "beta: an overlapping pair separates at beta |gap| / h, recovering that fraction of "
          "its overlap per step; 0 keeps overlaps as SPEC 2.3 (never pushed out) [-]");
  v.field("overlap_slop", c.overlap_slop, Limits{0, 1},
          "overlaps up to this depth are kept as they are; recovery acts on the excess "
          "[mean diameters]");
  v.field("alert_factor", c.alert_factor, positive,
          "alert distance = alert_factor x r_min: pairs closer than it are contacts [-]");
  v.table("time", "Moreau-Jean theta-method");
  v.field("h", c.h, positive, "time step [s]");
  v.field("theta", c.theta, Limits{0.5, 1}, "theta of the theta-method, in [0.5, 1] [-]");
  SolverSettings& s = c.solver;
  v.table("solver", "non-linear Gauss-Seidel and its convergence test (LMGC90 norms)");
  v.choice("norm", s.norm, norm_choices, "convergence criterion: qm16 | quad | maxm");
  v.field("tol", s.tol, positive, "tolerance of the norms [-]");
  v.choice("cadence", s.cadence, cadence_choices,
           "when to check: fixed (every check_every sweeps) | adaptive (after the first "
           "sweep, then when the norms' decrease predicts convergence; leaves deep piles "
           "jittering at rest, see README)");
  v.field("check_every", s.check_every, at_least_one,
          "fixed: sweeps between two checks; adaptive: the longest wait is at least this");
  v.field("first_check", s.first_check, non_negative,
          "fixed: one more check after this many sweeps, before the first of check_every; a "
          "step it finds converged ends there, others go on as without it (0, or >= "
          "check_every: none)");
  v.choice("order", s.order, order_choices,
           "sweep direction: forward | backward | symmetric (forward and backward in turn)");
  v.field("max_sweeps", s.max_sweeps, at_least_one, "sweep cap per step");
  v.field("relaxation", s.relaxation, Limits{0, 2, true, true},
          "relaxation omega, in (0, 2): R <- omega R_local + (1 - omega) R [-]");
  v.field("shuffle", s.shuffle, any, "sweep the contacts in a seeded random order");
  v.field("shuffle_seed", s.shuffle_seed, non_negative, "seed of that order");
  v.field("strict", s.strict, any, "stop the run when a step reaches the sweep cap");
  v.choice("method", s.method, method_choices,
           "nlgs (plain sweeps) | accelerated (the same sweeps with Nesterov momentum between "
           "them from sweep accelerate_after of a step on: a hard step in about a fifth of the "
           "sweeps; same law and criterion)");
  v.field("accelerate_after", s.accelerate_after, non_negative,
          "accelerated: plain sweeps of a step before the momentum starts");
  v.field("anderson_after", s.anderson_after, non_negative,
          "sweeps after which a step not yet converged goes on with Anderson-accelerated sweeps "
          "up to max_sweeps (0 = never; 2000: after 990 sweeps of the momentum's fallback)");
}

template <class V>
void visit_protocol_fields(RunConfig& c, V& v) {
  ProtocolSettings& p = c.protocol;
  v.table("protocol",
          "what is done to the pile, by preset:\n"
          "  tilt:   0 -> avalanche -> rest (gives theta_a, theta_r)\n"
          "  cycle:  0 -> theta_rev -> -theta_rev -> theta_rev ..., `cycles` times\n"
          "  relax:  rotate to theta_stop, then hold for hold_steps\n"
          "  custom: the [[protocol.segments]] below\n"
          "  deposit: nothing after the pile has settled");
  v.choice("preset", p.preset, protocol_choices, "tilt | cycle | relax | custom | deposit");
  v.field("rate", p.rate_deg_per_step, positive, "tilt rate [deg/step]");
  v.field("theta_rev", p.theta_rev, Limits{0, 90, true, true},
          "cycle: reversal angle theta_rev [deg]");
  v.field("cycles", p.cycles, at_least_one, "cycle: number of cycles");
  v.field("final_avalanche", p.final_avalanche, any,
          "cycle: end with -theta_rev -> avalanche (Fig. 3b)");
  v.field("theta_stop", p.theta_stop, open_angle, "relax: angle where the rotation stops [deg]");
  v.field("hold_steps", p.hold_steps, at_least_one, "relax: steps held at theta_stop");
  v.field("theta_max", p.theta_max, Limits{0, 90, true, false},
          "avalanche: give up the search beyond this angle [deg]");
  v.segments("segments", p.segments, "custom: the segments, in order");
}

template <class V>
void visit_measure_fields(RunConfig& c, V& v) {
  DetectorSettings& d = c.detector;
  v.table("detector", "avalanche and rest thresholds; energies per grain in units of m g d (mean)");
  v.field("avalanche_energy", d.avalanche_energy, positive, "onset: E_k above this and rising [-]");
  v.field("avalanche_displacement", d.avalanche_displacement, positive,
          "or median surface-grain displacement above this [mean diameters] ...");
  v.field("avalanche_window", d.avalanche_window, at_least_one,
          "... within this many steps (the surface creeps d over a slow loading)");
  v.field("avalanche_min_drop", d.avalanche_min_drop, non_negative,
          "slope drop onset -> rest below which an event is a rearrangement [deg]");
  v.field("rest_energy", d.rest_energy, positive, "rest after an avalanche: E_k below this [-]");
  v.field("settle_energy", d.settle_energy, positive, "rest of a deposition: E_k below this [-]");
  v.field("settle_steps", d.settle_steps, at_least_one, "... for this many consecutive steps");
  MeasureSettings& m = c.measure;
  v.table("measure", "observables; lengths in mean diameters");
  v.field("nu_crit", m.nu_crit, Limits{0, 1, true, true}, "nu_c of the r_c definition [-]");
  v.choice("correlation", m.correlation, correlation_choices,
           "definition of r_c: disks | cells | clusters");
  v.field("depth_bin", m.depth_bin, positive,
          "depth bins of the strong/weak split [mean diameters]");
  v.field("surface_bin", m.surface_bin, positive,
          "bins of the surface profile h(x) [mean diameters]");
  v.field("surface_wall_margin", m.surface_wall_margin, non_negative,
          "surface fit: bins at least this far from the walls [mean diameters]");
  v.field("window_margin", m.window_margin, non_negative,
          "interior windows of C and of the *_win stress: this far from the walls, "
          "the floor and the surface [mean diameters]");
}

template <class V>
void visit_output_fields(RunConfig& c, V& v) {
  OutputSettings& o = c.output;
  v.table("output", "what the run writes");
  v.field("sample_every", o.sample_every, at_least_one, "steps between two sample rows");
  v.field("include_deposition", o.include_deposition, any,
          "series.csv of a run that deposits its pile: also the deposition's rows (segment 0); "
          "false = from the settled pile on, segments counted from the protocol's first");
  v.field("snapshot_angles", o.snapshot_angles, open_angle,
          "snapshots and pictures when theta_g reaches these angles [deg]");
  v.field("snapshot_every", o.snapshot_every, non_negative, "steps between snapshots; 0 = none");
  v.field("pictures", o.pictures, any, "a PNG of the pile and its force chains with each snapshot");
  v.field("checkpoint_minutes", o.checkpoint_minutes, positive,
          "wall-clock time between checkpoints [min]");
  v.field("progress_seconds", o.progress_seconds, positive,
          "wall-clock time between progress lines [s]");
  v.field("unconverged_problems", o.unconverged_problems, non_negative,
          "the contact problems of the first this many unconverged steps, as "
          "problems/stepNNNNNNNNN.h5 (replayed by bench/hard_problems compare); 0 = none");
  v.field("vtk_lab_frame", o.vtk_lab_frame, any,
          "ParaView files in the lab frame: the pile drawn tilted by theta_g, gravity pointing "
          "down; false = the box frame the simulation uses (box upright, gravity tilted)");
}

// All keys of the configuration, in file order.
template <class V>
void visit_fields(RunConfig& c, V& v) {
  v.table("", "");
  v.field("name", c.name, any, "name of the run (its directory): letters, digits, '.', '_', '-'");
  v.field("gravity", c.gravity, positive, "magnitude of gravity |g| [m/s^2]");
  visit_pile_fields(c, v);
  visit_step_fields(c, v);
  visit_protocol_fields(c, v);
  visit_measure_fields(c, v);
  visit_output_fields(c, v);
}

// The keys of one [[protocol.segments]] table; which ones depends on its kind, visited first.
template <class V>
void visit_segment(Segment& s, V& v) {
  v.choice("kind", s.kind, segment_kind_choices, "rotate | hold | avalanche | settle");
  if (s.kind == SegmentKind::rotate)
    v.field("target", s.target_deg, open_angle, "rotate: target theta_g [deg]");
  if (s.kind == SegmentKind::rotate || s.kind == SegmentKind::avalanche)
    v.field("rate", s.rate_deg_per_step, positive, "tilt rate [deg/step]");
  if (s.kind == SegmentKind::hold)
    v.field("steps", s.steps, at_least_one, "hold: duration [steps]");
  if (s.kind == SegmentKind::settle)
    v.field("steps", s.steps, non_negative, "settle: at most this many steps; 0 = no cap");
}

// All keys of the ensemble file.
template <class V>
void visit_ensemble_fields(EnsembleSpec& e, V& v) {
  v.table("", "");
  v.field("base", e.base, any, "run preset name or run configuration file");
  v.field("piles", e.piles, at_least_one, "K, number of piles");
  v.field("master_seed", e.master_seed, non_negative,
          "pile k is deposited with seed mix_seed(master_seed, k)");
  v.names("protocols", e.protocols,
          "the protocols run on every pile: tilt, cycle<deg>[x<cycles>], relax<deg>[h<steps>], "
          "large_cycle[<deg>] or a [[protocol]] name; absent = the paper's");
  v.custom_protocols("protocol", e.custom,
                     "[[protocol]] tables: name = \"...\", segments = [{kind = ...}, ...]");
}

}  // namespace unjam
