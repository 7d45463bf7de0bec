#include "run_loop.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "checkpoint.hpp"
#include "interrupt.hpp"
#include "pile_start.hpp"
#include "progress.hpp"
#include "run_files.hpp"
#include "snapshot_hdf5.hpp"

namespace unjam {
namespace {

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::vector<std::string> series_columns() {
  std::vector<std::string> c{"step", "time", "theta_g", "segment", "branch", "cycle"};
  for (const std::string& name : sample_column_names()) c.push_back(name);
  for (const char* name : {"sweeps", "converged", "max_overlap", "open", "stick", "slide"})
    c.emplace_back(name);
  return c;
}

const std::vector<std::string> kTimingColumns{"step",     "wall_seconds", "step_ms",
                                              "sweep_ms", "sweeps",       "contacts"};

bool crossed(double before, double after, double angle) {
  return (before < angle && after >= angle) || (before > angle && after <= angle);
}

}  // namespace

std::vector<Segment> run_segments(const RunConfig& c) {
  std::vector<Segment> segments;
  if (c.pile_file.empty()) segments.push_back({SegmentKind::settle, 0.0, 0.0, c.pile.max_steps});
  for (const Segment& s : build_segments(c.protocol)) segments.push_back(s);
  return segments;
}

RunLoop::RunLoop(RunConfig config, RunPaths paths, RunOptions options,
                 std::shared_ptr<spdlog::logger> log)
    : config_(std::move(config)),
      paths_(std::move(paths)),
      options_(options),
      log_(std::move(log)),
      protocol_(run_segments(config_), config_.detector, config_.measure) {}

void RunLoop::start() {
  wall_start_ = wall_seconds();
  if (has_checkpoint(paths_.checkpoints()))
    resume_from_checkpoint();
  else
    start_fresh();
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
    resolve_alert(config_, world_.disks.min_radius());
    log_->info("loaded pile {} ({} disks) at step {}, theta_g {} deg{}", config_.pile_file,
               world_.disks.size(), world_.step, world_.tilt_deg,
               start.state ? ", continuing its protocol" : "");
  }
  std::filesystem::create_directories(paths_.snapshots());
  std::filesystem::create_directories(paths_.pictures());
  series_.emplace(SeriesWriter::create(paths_.series(), series_columns()));
  timing_.emplace(SeriesWriter::create(paths_.timing(), kTimingColumns));
  take_reference_if_due();
  write_sample(nullptr);
  write_snapshot(fmt::format("step{:09d}", world_.step));
}

void RunLoop::resume_from_checkpoint() {
  LoadedCheckpoint ck = load_checkpoint(paths_.checkpoints());
  if (!ck.warning.empty()) log_->warn("{}", ck.warning);
  world_ = std::move(ck.world);
  state_ = decode_run_state(ck.run_state);
  protocol_.restore(state_.protocol);
  if (!config_.pile_file.empty()) resolve_alert(config_, world_.disks.min_radius());
  series_.emplace(SeriesWriter::resume(paths_.series(), series_columns(), state_.series_bytes));
  timing_.emplace(SeriesWriter::resume(paths_.timing(), kTimingColumns, state_.timing_bytes));
  log_->info("resumed at step {} (θg {:.4f}°) from checkpoint generation {}", world_.step,
             world_.tilt_deg, ck.generation);
}

// V0 of ε_V and the window of C are taken when the protocol proper begins, after any settling.
void RunLoop::take_reference_if_due() {
  const auto& segments = protocol_.segments();
  const int seg = protocol_.state().segment;
  if (state_.reference_taken || protocol_.finished() || seg >= static_cast<int>(segments.size()) ||
      segments[seg].kind == SegmentKind::settle)
    return;
  state_.reference = sample_reference(world_, config_.measure);
  state_.reference_taken = true;
}

void RunLoop::write_sample(const StepStats* st) {
  const SampleLabels l = protocol_.labels(world_);
  std::vector<double> row{static_cast<double>(world_.step),
                          world_.time,
                          world_.tilt_deg,
                          static_cast<double>(l.segment),
                          static_cast<double>(l.branch),
                          static_cast<double>(l.cycle)};
  for (double v : measure_sample(world_, config_.step.h, config_.measure, state_.reference))
    row.push_back(v);
  const double dbar = world_.disks.mean_diameter();
  if (st) {
    for (double v : {static_cast<double>(st->solve.sweeps), st->solve.converged ? 1.0 : 0.0,
                     st->max_overlap / dbar, static_cast<double>(st->solve.open),
                     static_cast<double>(st->solve.stick), static_cast<double>(st->solve.slide)})
      row.push_back(v);
  } else {
    for (double v : {0.0, 1.0, max_overlap(world_) / dbar, 0.0, 0.0, 0.0}) row.push_back(v);
  }
  series_->write_row(row);
}

void RunLoop::write_timing(const StepStats* st) {
  double step_s = 0;
  for (double s : st->stage_seconds) step_s += s;
  timing_->write_row(std::vector<double>{
      static_cast<double>(world_.step), wall_seconds() - wall_start_, 1e3 * step_s,
      1e3 * st->solve.sweep_seconds, static_cast<double>(st->solve.sweeps),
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
  write_snapshot_files(paths_, stem, world_, config_.step.h, config_.output.pictures,
                       snapshot_run_state(state_, config_.pile_file.empty()));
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
  save_checkpoint(paths_.checkpoints(), world_, encode_run_state(state_));
}

std::int64_t RunLoop::expected_steps() const {
  double steps = 0, angle = 0;
  for (const Segment& s : protocol_.segments()) {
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
      config_.name, expected_steps(), config_.output.progress_seconds,
      [this](const std::string& line) { log_->info("{}", line); }, options_.quiet);
  double last_checkpoint = wall_seconds();
  while (true) {
    if (interrupt_requested()) {
      write_checkpoint();
      log_->warn("signal {}: checkpoint written at step {}, resumable", interrupt_signal(),
                 world_.step);
      outcome.status = RunStatus::interrupted;
      break;
    }
    if (!protocol_.prepare_step(world_)) break;
    take_reference_if_due();
    const StepStats st = stepper_.step(world_, config_.step);
    protocol_.after_step(world_);
    state_.max_overlap = std::max(state_.max_overlap, st.max_overlap);
    if (!st.solve.converged && ++state_.unconverged_steps <= 10)
      log_->warn("step {}: solver not converged after {} sweeps (QuadDV {:.3g})", world_.step,
                 st.solve.sweeps, st.solve.norms.quad_dv);
    if (world_.step % config_.output.sample_every == 0) {
      write_sample(&st);
      write_timing(&st);
    }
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
  if (world_.step % config_.output.sample_every != 0) write_sample(nullptr);
  write_snapshot(fmt::format("step{:09d}", world_.step));
  if (config_.pile_file.empty()) write_pile(paths_, world_, config_.step.h);
  write_summary(paths_, config_, world_, protocol_.state(), state_, "complete");
  log_->info("complete: {} steps, {} unconverged, max overlap {:.3g} d", world_.step,
             state_.unconverged_steps, state_.max_overlap / world_.disks.mean_diameter());
  outcome.status = RunStatus::complete;
}

}  // namespace unjam
