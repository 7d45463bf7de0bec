// One time step of the Moreau–Jean θ-method with detection at the predicted configuration
// (SPEC §2.1). The stages, in order (enum Stage mirrors them):
//   1. predict          v_free = v_i + h M⁻¹ F_ext;  q_m = q_i + (1 − θ) h v_i
//   2. detect_contacts  contacts with gap g_m < alert + 2h v_max at q_m, frames, W blocks
//   3. warm_start       impulses of the same pairs at the previous step
//   4. solve_contacts   NLGS for the impulses R
//   5. integrate        v_{i+1} = v_free + M⁻¹ H R;  q_{i+1} = q_m + θ h v_{i+1};
//                       each contact's accumulated slip += |u_t| h (contact_slip.hpp)
#pragma once

#include <array>
#include <optional>

#include "broad_phase.hpp"
#include "contact_detection.hpp"
#include "contact_problem.hpp"
#include "nlgs.hpp"
#include "world.hpp"

namespace unjam {

struct StepSettings {
  double h = 2e-4;              // time step [s]
  double theta = 0.5;           // θ of the θ-method [-]
  DetectionSettings detection;  // alert distance [m]
  ContactLaw law;               // friction coefficients
  SolverSettings solver;
};

enum class Stage { predict, detect, warm_start, solve, integrate, count };

struct StepStats {
  SolveStats solve;
  std::size_t contacts = 0;      // contacts in the problem
  std::size_t warm_started = 0;  // of which matched to the previous step
  double max_overlap = 0;        // largest −gap at q_{i+1} over the contacts [m], ≥ 0
  std::array<double, static_cast<int>(Stage::count)> stage_seconds{};
};

class MoreauJean {
 public:
  // Advances `world` by one step of length settings.h at the gravity direction world.tilt_deg.
  StepStats step(World& world, const StepSettings& settings);
  // The contact problem of the next step is kept (before its solve) for dumping.
  void capture_next_problem() { capture_ = true; }
  const std::optional<ContactProblem>& captured_problem() const { return captured_; }

 private:
  void predict(const World& world, const StepSettings& s);
  DetectionSettings swept_detection(const World& world, const StepSettings& s) const;
  void integrate(World& world, const StepSettings& s) const;

  BroadPhase broad_phase_;
  std::vector<double> xm_, ym_, phim_;  // q_m
  ContactProblem problem_;
  SolverWorkspace workspace_;
  bool capture_ = false;
  std::optional<ContactProblem> captured_;
};

// Largest overlap (−gap, ≥ 0) of the contacts at the current configuration of `world` [m].
double max_overlap(const World& world);

}  // namespace unjam
