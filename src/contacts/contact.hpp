// One contact of the contact problem: its frame, gap, diagonal Delassus block and impulses.
//
// Bodies are numbered 0..N−1 for the disks and N + w for wall w (Wall enum); a wall is an
// immovable body with 1/m = 0 and no lever arm. Disk–disk contacts have a < b; disk–wall
// contacts have a = the wall, b = the disk. The normal n points from a to b, t = (−n_y, n_x).
// Kinematics (SPEC §2.2), relative velocity of b with respect to a at the contact point:
//   u_n = (v_b − v_a)·n,   u_t = (v_b − v_a)·t − r_a ω_a − r_b ω_b.
// An impulse (R_n, R_t) acts on b as R_n n + R_t t and on a as its opposite; both get the torque
// −r R_t with their own lever arm r. Diagonal block of W = H M⁻¹ Hᵀ:
//   W_nn = 1/m_a + 1/m_b,   W_tt = W_nn + r_a²/I_a + r_b²/I_b,   W_nt = 0.
#pragma once

#include <cstdint>

namespace unjam {

// The parameters of the contact law (SPEC §2.3), apart from how contacts are found: Coulomb
// friction by the kind of pair, copied into each Contact at detection.
struct ContactLaw {
  double mu_grain = 0.5;  // Coulomb coefficient grain–grain [-]
  double mu_wall = 0.5;   // Coulomb coefficient grain–wall [-]
  // β: an overlapping pair separates at β |g_m| / h, recovering the fraction β of its overlap
  // per step (gap_term, local_law.hpp); 0 = SPEC §2.3, overlaps kept, never pushed out [-].
  // 0.01 bounds the overlap drift of long quasi-static runs: see gap_term, and the measurement.
  double overlap_recovery = 0.01;
  // s: overlaps up to this depth are kept as they are, recovery acts on the excess (gap_term);
  // set by the run from the configuration's overlap_slop × d̄ [m].
  double overlap_slop = 0.0;
};

enum class ContactStatus : std::uint8_t { open = 0, stick = 1, slide = 2 };

struct Contact {
  std::int32_t a = 0, b = 0;  // body indices (see above)
  double nx = 0, ny = 0;      // unit normal a → b
  double ra = 0, rb = 0;      // lever arms [m]: the radii, 0 for a wall
  double ca = 0, cb = 0;      // r/I of each body [1/(kg m)], 0 for a wall
  double gap = 0;             // g_m at the predicted configuration [m], < 0 is an overlap
  double mu = 0;              // Coulomb coefficient
  double inv_w_nn = 0;        // 1/W_nn [kg/m]
  double inv_w_tt = 0;        // 1/W_tt [kg/m]
  double rn = 0, rt = 0;      // impulses [N s/m] (force × h, per unit thickness)
  ContactStatus status = ContactStatus::open;
  // Slip accumulated over the contact's life (contact_slip.hpp): Σ |u_t| h over the steps it
  // ended critical, and over all its steps [m]. History only: no step reads them.
  double slip = 0, slip_total = 0;

  double w_nn() const { return 1.0 / inv_w_nn; }
  double w_tt() const { return 1.0 / inv_w_tt; }
};

// Active: R_n > 0 (SPEC §5). Critical: active with its friction fully mobilised, |R_t| = μR_n,
// i.e. status slide (SPEC §5.1): the contacts of ν and of the accumulated slip.
inline bool is_active(const Contact& c) {
  return c.rn > 0;
}
inline bool is_critical(const Contact& c) {
  return is_active(c) && c.status == ContactStatus::slide;
}

// Lexicographic order on (a, b): the order contacts are detected, solved and matched in.
inline bool pair_less(const Contact& p, const Contact& q) {
  return p.a != q.a ? p.a < q.a : p.b < q.b;
}

}  // namespace unjam
