#include "run_loop.hpp"

#include <fmt/format.h>
#include <time.h>

#include <chrono>
#include <cmath>

#include "checkpoint.hpp"
#include "contact_slip.hpp"
#include "interrupt.hpp"
#include "pile_start.hpp"
#include "problem_dump.hpp"
#include "progress.hpp"
#include "run_events.hpp"
#include "run_files.hpp"
#include "series_columns.hpp"
#include "snapshot_hdf5.hpp"

namespace unjam {
namespace {

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// CPU time of the calling thread [s]: the run's own, as the engine is single-threaded and an
// ensemble of jobs = 1 or a Python loop runs it beside other threads of the same process.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

const std::vector<std::string> kTimingColumns{"step",     "wall_seconds", "cpu_seconds", "step_ms",
                                              "sweep_ms", "sweeps",       "contacts"};

// r_min of the alert distance: the lower bound d_min / 2 of a deposited pile's radii, the
// smallest radius of a loaded pile.
double alert_radius(const RunConfig& c, const World& w) {
  return c.pile_file.empty() ? c.pile.d_min / 2 : w.disks.min_radius();
}

// d̄ of the overlap slop, the same way: the nominal (d_min + d_max) / 2 of a deposited pile, the
// mean diameter of a loaded pile.
double mean_diameter(const RunConfig& c, const World& w) {
  return c.pile_file.empty() ? 0.5 * (c.pile.d_min + c.pile.d_max) : w.disks.mean_diameter();
}

bool crossed(double before, double after, double angle) {
  return (before < angle && after >= angle) || (before > angle && after <= angle);
}

// The segments of the run's own deposition (none for a pile file).
std::vector<Segment> own_deposition(const RunConfig& c) {
  return c.pile_file.empty() ? deposition_segments(c.pile, c.contact) : std::vector<Segment>{};
}

// The run's own deposition is its first segment or two; when it is left out of the series, the
// protocol's segments are counted from 0, as in a run from a pile file, and the settled pile's
// row (the last of the deposition) is the protocol's first.
bool deposition_left_out(const RunConfig& c) {
  return c.pile_file.empty() && !c.output.include_deposition;
}

}  // namespace

std::vector<Segment> run_segments(const RunConfig& c) {
  std::vector<Segment> segments = own_deposition(c);
  for (const Segment& s : build_segments(c.protocol)) segments.push_back(s);
  return segments;
}

RunLoop::RunLoop(RunConfig config, RunPaths paths, RunOptions options,
                 std::shared_ptr<spdlog::logger> log)
    : config_(std::move(config)),
      paths_(std::move(paths)),
      options_(options),
      log_(std::move(log)),
      protocol_(run_segments(config_), config_.detector, config_.measure),
      deposition_segments_(static_cast<int>(own_deposition(config_).size())) {}

void RunLoop::start() {
  wall_start_ = wall_seconds();
  cpu_start_ = cpu_seconds();
  if (has_checkpoint(paths_.checkpoints()))
    resume_from_checkpoint();
  else
    start_fresh();
  step_ = step_settings(config_, alert_radius(config_, world_), mean_diameter(config_, world_));
  law_ = step_.law;
}

void RunLoop::start_fresh() {
  if (config_.pile_file.empty()) {
    world_ = place_disks(config_.pile);
    world_.gravity = config_.gravity;
    log_->info("placed {} disks (seed {}), box {:.6g} m", world_.disks.size(), config_.pile.seed,
               world_.box.length);
  } else {
    // A relative pile file is relative to the run directory (ensembles use this).
    std::filesystem::path pile = config_.pile_file;
    if (pile.is_relative()) pile = paths_.dir / pile;
    PileStart start = load_pile_start(config_, pile, protocol_.segments().size());
    world_ = std::move(start.world);
    if (start.state) {
      state_ = std::move(*start.state);
      protocol_.restore(state_.protocol);
    }
    log_->info("loaded pile {} ({} disks) at step {}, theta_g {} deg{}", config_.pile_file,
               world_.disks.size(), world_.step, world_.tilt_deg,
               start.state ? ", continuing its protocol" : "");
  }
  std::filesystem::create_directories(paths_.snapshots());
  std::filesystem::create_directories(paths_.pictures());
  series_.emplace(SeriesWriter::create(paths_.series(), column_names()));
  timing_.emplace(SeriesWriter::create(paths_.timing(), kTimingColumns));
  take_reference_if_due();
  if (!leaves_out_row()) write_sample(nullptr);
  write_snapshot(fmt::format("step{:09d}", world_.step));
}

void RunLoop::resume_from_checkpoint() {
  LoadedCheckpoint ck = load_checkpoint(paths_.checkpoints());
  if (!ck.warning.empty()) log_->warn("{}", ck.warning);
  world_ = std::move(ck.world);
  state_ = decode_run_state(ck.run_state);
  protocol_.restore(state_.protocol);
  series_.emplace(SeriesWriter::resume(paths_.series(), column_names(), state_.series_bytes));
  timing_.emplace(SeriesWriter::resume(paths_.timing(), kTimingColumns, state_.timing_bytes));
  log_->info("resumed at step {} (θg {:.4f}°) from checkpoint generation {}", world_.step,
             world_.tilt_deg, ck.generation);
}

// V0 of ε_V and the window of C are taken when the protocol proper begins, after any settling;
// the contacts' accumulated slips count from there too (the deposition's sliding is not the
// protocol's).
void RunLoop::take_reference_if_due() {
  const auto& segments = protocol_.segments();
  const int seg = protocol_.state().segment;
  if (state_.reference_taken || protocol_.finished() || seg >= static_cast<int>(segments.size()) ||
      segments[seg].kind == SegmentKind::settle)
    return;
  state_.reference = sample_reference(world_, config_.measure);
  state_.reference_taken = true;
  reset_slip(world_);
}

bool RunLoop::leaves_out_row() const {
  return deposition_left_out(config_) && protocol_.state().segment < deposition_segments_ &&
         !protocol_.finished();
}

std::vector<double> RunLoop::index_columns() const {
  const SampleLabels l = protocol_.labels(world_);
  const int segment =
      deposition_left_out(config_) ? std::max(0, l.segment - deposition_segments_) : l.segment;
  ColumnRow row(ColumnKind::index);
  row.put("step", static_cast<double>(world_.step));
  row.put("time", world_.time);
  row.put("theta_g", world_.tilt_deg);
  row.put("segment", static_cast<double>(segment));
  row.put("branch", static_cast<double>(l.branch));
  row.put("cycle", static_cast<double>(l.cycle));
  return row.take();
}

// The statistics of the step `st`; without a step (the first row, the last after the loop), a
// converged solve with no sweep and the overlap of the current state.
std::vector<double> RunLoop::solver_columns(const StepStats* st) const {
  ColumnRow row(ColumnKind::solver);
  row.put("sweeps", st ? static_cast<double>(st->solve.sweeps) : 0.0);
  row.put("converged", !st || st->solve.converged ? 1.0 : 0.0);
  row.put("max_overlap",
          (st ? st->max_overlap : max_overlap(world_)) / world_.disks.mean_diameter());
  row.put("open", st ? static_cast<double>(st->solve.open) : 0.0);
  row.put("stick", st ? static_cast<double>(st->solve.stick) : 0.0);
  row.put("slide", st ? static_cast<double>(st->solve.slide) : 0.0);
  return row.take();
}

void RunLoop::write_sample(const StepStats* st) {
  std::vector<double> row = index_columns();
  for (double v : measure_sample(world_, config_.h, config_.measure, state_.reference))
    row.push_back(v);
  for (double v : solver_columns(st)) row.push_back(v);
  series_->write_row(row);
  last_row_step_ = world_.step;
}

void RunLoop::write_timing(const StepStats* st) {
  double step_s = 0;
  for (double s : st->stage_seconds) step_s += s;
  timing_->write_row(std::vector<double>{
      static_cast<double>(world_.step), wall_seconds() - wall_start_, cpu_seconds() - cpu_start_,
      1e3 * step_s, 1e3 * st->solve.sweep_seconds, static_cast<double>(st->solve.sweeps),
      static_cast<double>(st->contacts)});
}

void RunLoop::snapshot_if_due() {
  bool due = config_.output.snapshot_every > 0 && world_.step % config_.output.snapshot_every == 0;
  for (double a : config_.output.snapshot_angles)
    due = due || crossed(protocol_.state().previous_tilt_deg, world_.tilt_deg, a);
  if (due) write_snapshot(fmt::format("step{:09d}", world_.step));
}

void RunLoop::write_snapshot(const std::string& stem) {
  state_.protocol = protocol_.state();
  write_snapshot_files(paths_, stem, world_, config_.h, config_.output.pictures,
                       snapshot_run_state(state_, deposition_segments_),
                       {config_.output.vtk_lab_frame}, config_.measure);
  state_.snapshots.push_back({world_.step, world_.time, world_.tilt_deg, stem});
  write_collection(paths_, state_.snapshots);
}

void RunLoop::write_checkpoint() {
  state_.protocol = protocol_.state();
  // The series must be on disk before a checkpoint that records their lengths.
  series_->sync();
  timing_->sync();
  state_.series_bytes = series_->byte_length();
  state_.timing_bytes = timing_->byte_length();
  const SavedCheckpoint saved =
      save_checkpoint(paths_.checkpoints(), world_, encode_run_state(state_));
  log_->info("checkpoint at step {} (θg {:.4f}°): generation {}", world_.step, world_.tilt_deg,
             saved.generation);
}

// The first ten unconverged steps are logged one by one, then every hundredth, so a run that
// fails to converge near its avalanche does not fill its log.
// The norms are LMGC90's, divided by tol (convergence.hpp): which of them missed its bound.
void RunLoop::log_unconverged(const StepStats& st, bool captured) {
  const std::int64_t n = ++state_.unconverged_steps;
  std::string problem;
  if (captured && stepper_.captured_problem()) {
    const std::filesystem::path file =
        paths_.problems() / fmt::format("step{:09d}.h5", world_.step);
    std::filesystem::create_directories(file.parent_path());
    write_contact_problem(file, *stepper_.captured_problem());
    problem = "; its contact problem: " + file.lexically_relative(paths_.dir).string();
  }
  if (n > 10 && n % 100 != 0) return;
  const ConvergenceNorms& q = st.solve.norms;
  log_->warn(
      "step {}: solver not converged after {} sweeps (norms / tol: QuadDV {:.3g}, QuadDVR {:.3g}, "
      "MeanDVoR {:.3g}, MaxmDV {:.3g}, MaxmDVR {:.3g}){}{}",
      world_.step, st.solve.sweeps, q.quad_dv, q.quad_dvr, q.mean_dvor, q.maxm_dv, q.maxm_dvr,
      problem,
      n == 10  ? "; from now on every 100th is logged"
      : n > 10 ? fmt::format(" ({} unconverged steps so far)", n)
               : "");
}

std::int64_t expected_steps(const std::vector<Segment>& segments) {
  double steps = 0, angle = 0;
  for (const Segment& s : segments) {
    if (s.kind == SegmentKind::rotate)
      steps += std::abs(s.target_deg - angle) / s.rate_deg_per_step;
    if (s.kind == SegmentKind::rotate) angle = s.target_deg;
    if (s.kind == SegmentKind::hold) steps += static_cast<double>(s.steps);
    if (s.kind == SegmentKind::settle) steps += 20000;  // a guess: settling has no set length
    if (s.kind == SegmentKind::avalanche) steps += std::abs(25.0 - angle) / s.rate_deg_per_step;
  }
  return static_cast<std::int64_t>(steps);
}

RunOutcome RunLoop::run() {
  RunOutcome outcome;
  ProgressReporter progress(
      config_.name, expected_steps(protocol_.segments()), config_.output.progress_seconds,
      [this](const std::string& line) { log_->info("progress {}", line); }, options_.quiet);
  RunEvents events(config_, log_);
  double last_checkpoint = wall_seconds();
  while (true) {
    if (interrupt_requested()) {
      write_checkpoint();
      log_->warn("signal {}: checkpoint written at step {}, resumable", interrupt_signal(),
                 world_.step);
      outcome.status = RunStatus::interrupted;
      break;
    }
    const ProtocolMarks before = protocol_marks(protocol_.state());
    const bool more = protocol_.prepare_step(world_);
    events.before_step(before, protocol_, world_);
    if (!more) break;
    take_reference_if_due();
    step_.law = segment_law(protocol_.segments()[protocol_.state().segment], law_);
    const ProtocolMarks prepared = protocol_marks(protocol_.state());
    const bool capture = state_.unconverged_steps < config_.output.unconverged_problems;
    if (capture) stepper_.capture_next_problem();
    const StepStats st = stepper_.step(world_, step_);
    protocol_.after_step(world_);
    events.after_step(prepared, protocol_, world_);
    state_.max_overlap = std::max(state_.max_overlap, st.max_overlap);
    if (!st.solve.converged) log_unconverged(st, capture);
    // A left-out deposition still gives its last row: the settled pile, the protocol's start.
    const bool settled = leaves_out_row() &&
                         protocol_.state().segment == deposition_segments_ - 1 &&
                         protocol_.segment_over(world_);
    const bool due = world_.step % config_.output.sample_every == 0;
    if ((due && !leaves_out_row()) || settled) write_sample(&st);
    if (due) write_timing(&st);
    snapshot_if_due();
    progress.update({world_.step, world_.tilt_deg, st.solve.sweeps, st.solve.converged,
                     static_cast<std::int64_t>(st.contacts)});
    if (wall_seconds() - last_checkpoint >= 60.0 * config_.output.checkpoint_minutes) {
      write_checkpoint();
      last_checkpoint = wall_seconds();
    }
  }
  progress.finish();
  if (outcome.status == RunStatus::complete) finish(outcome);
  outcome.steps = world_.step;
  outcome.hash = state_hash(world_);
  outcome.theta_a = protocol_.state().theta_a;
  outcome.theta_r = protocol_.state().theta_r;
  outcome.unconverged_steps = state_.unconverged_steps;
  return outcome;
}

// The final checkpoint comes first: a run killed during the final writes resumes from it, and
// truncating the series to it then rewrites the final row once.
void RunLoop::finish(RunOutcome& outcome) {
  write_checkpoint();
  if (world_.step % config_.output.sample_every != 0 && last_row_step_ != world_.step)
    write_sample(nullptr);
  write_snapshot(fmt::format("step{:09d}", world_.step));
  if (config_.pile_file.empty()) write_pile(paths_, world_, config_.h);
  write_summary(paths_, config_, world_, protocol_.state(), state_, "complete");
  log_->info(
      "complete: {} steps, {} unconverged, max overlap {:.3g} d; this process {:.1f} s wall, "
      "{:.1f} s CPU",
      world_.step, state_.unconverged_steps, state_.max_overlap / world_.disks.mean_diameter(),
      wall_seconds() - wall_start_, cpu_seconds() - cpu_start_);
  outcome.status = RunStatus::complete;
}

}  // namespace unjam
