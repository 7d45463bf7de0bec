#include "nlgs.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "anderson.hpp"
#include "box.hpp"
#include "convergence.hpp"
#include "local_update.hpp"
#include "rng.hpp"

namespace unjam {
namespace {

using Clock = std::chrono::steady_clock;
// Two doubles divided at once (GCC/Clang vector extension): the same IEEE quotients as two
// scalar divisions.
using v2d = double __attribute__((vector_size(16)));

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The visiting order of SPEC §2.4: the contacts' own order, or a seeded Fisher–Yates shuffle.
void shuffled_order(std::size_t n, std::uint64_t seed, std::vector<std::uint32_t>& order) {
  order.resize(n);
  std::iota(order.begin(), order.end(), 0u);
  Rng rng(seed);
  for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
}

void visiting_order(std::size_t n, const SolverSettings& s, std::vector<std::uint32_t>& order) {
  if (s.shuffle) return shuffled_order(n, s.shuffle_seed, order);
  order.resize(n);
  std::iota(order.begin(), order.end(), 0u);
}

// Schedule of the sweep. Gauss–Seidel visits the contacts one after the other in the visiting
// order; two contacts that share no body read and write disjoint data, so exchanging them
// changes no bit of the result. Only the order of contacts sharing a body matters. Give each
// contact the level 1 + max(level of the last earlier contact on body a, on body b) (walls,
// never written, do not count): contacts sharing a body get increasing levels, contacts of one
// level share no body. Visiting by (level, visiting position) is then the same Gauss–Seidel
// sweep, bit for bit, and consecutive contacts of a level are independent: they are solved W at
// a time in the lanes of a vector (contact_packet.hpp), and the processor overlaps the packets
// instead of waiting for each velocity update to reach the next contact. Within a level the
// disk–disk contacts come first, then the wall contacts, each kind in its own packets.
//   Rejected: colouring the contacts into independent sets (changes the Gauss–Seidel order, so
// the results and the convergence), and a plain visiting-order sweep (each update waits
// ~40 cycles for the one before on a shared body, and cannot be vectorised).
void schedule(const ContactProblem& p, std::int32_t n_disks, int lanes, SolverWorkspace& ws) {
  const std::size_t n = p.contacts.size();
  ws.last.assign(p.bodies.size(), 0);
  ws.key.resize(n);
  std::uint32_t max_key = 0;
  for (std::size_t pos = 0; pos < n; ++pos) {
    const Contact& c = p.contacts[ws.order[pos]];
    const bool wall = c.a >= n_disks;
    const std::uint32_t level = std::max(wall ? 0u : ws.last[c.a], ws.last[c.b]) + 1;
    if (!wall) ws.last[c.a] = level;
    ws.last[c.b] = level;
    ws.key[pos] = 2 * level + (wall ? 1 : 0);
    max_key = std::max(max_key, ws.key[pos]);
  }
  // Stable counting sort of the visiting positions by key; each key's contacts fill
  // ⌈count/W⌉ packets.
  ws.start.assign(max_key + 2, 0);
  for (std::uint32_t key : ws.key) ++ws.start[key + 1];
  ws.packet_count = 0;
  for (std::uint32_t count : ws.start) ws.packet_count += (count + lanes - 1) / lanes;
  for (std::size_t k = 1; k < ws.start.size(); ++k) ws.start[k] += ws.start[k - 1];
  ws.sorted.resize(n);
  for (std::size_t pos = 0; pos < n; ++pos) ws.sorted[ws.start[ws.key[pos]]++] = pos;
}

template <int W>
std::vector<ContactPacket<W>>& packets(SolverWorkspace& ws) {
  if constexpr (W == 2) {
    return ws.packets2;
  } else {
    return ws.packets4;
  }
}

// Assigns the contacts to lanes in schedule order, W of the same key per packet (a packet left
// with fewer repeats its first contact in the other lanes).
template <int W>
void assign_lanes(std::size_t n, SolverWorkspace& ws) {
  ws.contact_of.resize(W * ws.packet_count);
  ws.position.resize(n);
  ws.partial.clear();
  std::uint32_t next = 0;  // next free lane, W × packet + lane
  std::uint32_t key = 0;
  for (std::uint32_t pos : ws.sorted) {
    if (next % W != 0 && ws.key[pos] != key) {
      ws.partial.push_back(next);
      next += W - next % W;
    }
    key = ws.key[pos];
    ws.position[ws.order[pos]] = next;
    ws.contact_of[next++] = ws.order[pos];
  }
  if (next % W != 0) ws.partial.push_back(next);
  for (std::uint32_t end : ws.partial) {  // the lane after the last used one
    const std::uint32_t q = end / W, used = end % W;
    for (std::uint32_t l = used; l < W; ++l) ws.contact_of[W * q + l] = ws.contact_of[W * q];
  }
}

// Copies the contacts into their lanes, with max(0, g_m/h) and the W blocks of the check pass
// computed once for the solve. The contacts are read in their own order, which streams through
// memory instead of jumping. kWarmStart: also adds each contact's impulses to the velocities of
// its bodies, v = v_free + M⁻¹ H R, in problem order. Without a shuffle, that is for each body the
// order of its contacts in the packets, so the sums are the bits of adding the packets in turn
// (apply_packet_impulses), without reading the packets again; with one, it is the order the
// warm start has always had.
template <int W, bool kWarmStart>
void pack(ContactProblem& p, std::int32_t n_disks, SolverWorkspace& ws) {
  const std::size_t n = p.contacts.size();
  std::vector<ContactPacket<W>>& out = packets<W>(ws);
  out.resize(ws.packet_count);  // every field of a used packet is overwritten
  const double inv_h = 1.0 / p.h;
  ws.w_nn.resize(W * ws.packet_count);
  ws.w_tt.resize(W * ws.packet_count);
  for (std::size_t k = 0; k < n; ++k) {
    const Contact& c = p.contacts[k];
    const std::uint32_t lane = ws.position[k];
    set_lane(out[lane / W], lane % W, c, gap_term(c.gap, inv_h, p.overlap_recovery, p.overlap_slop),
             c.a >= n_disks);
    const v2d w = v2d{1.0, 1.0} / v2d{c.inv_w_nn, c.inv_w_tt};  // c.w_nn(), c.w_tt() at once
    ws.w_nn[lane] = w[0];
    ws.w_tt[lane] = w[1];
    if constexpr (kWarmStart) {
      BodyVelocity unused;  // a wall is immovable: the sweeps never write it
      apply_impulse(c, c.rn, c.rt, c.a >= n_disks ? unused : p.bodies[c.a], p.bodies[c.b]);
    }
  }
  for (std::uint32_t end : ws.partial) {
    const std::uint32_t first = end - end % W;
    repeat_first_lane(out[end / W], static_cast<int>(end % W));
    for (std::uint32_t lane = end; lane < first + W; ++lane) {
      ws.w_nn[lane] = ws.w_nn[first];
      ws.w_tt[lane] = ws.w_tt[first];
    }
  }
}

// True if the schedule and lanes of the last solve hold for this problem: the same width, no
// shuffle (its order changes with every step's seed) and the same bodies and contact pairs in
// the same order, which are all the schedule depends on. Records the pairs for the next solve.
bool same_layout(const ContactProblem& p, const SolverSettings& s, int lanes, SolverWorkspace& ws) {
  const std::size_t n = p.contacts.size();
  bool same = !s.shuffle && ws.layout_lanes == lanes && ws.layout_bodies == p.bodies.size() &&
              ws.pairs.size() == n;
  ws.pairs.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Contact& c = p.contacts[k];
    const std::uint64_t pair = static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.a)) << 32 |
                               static_cast<std::uint32_t>(c.b);
    same = same && ws.pairs[k] == pair;
    ws.pairs[k] = pair;
  }
  ws.layout_lanes = s.shuffle ? 0 : lanes;
  ws.layout_bodies = p.bodies.size();
  return same;
}

// Writes the impulses and statuses back to the problem's contacts, packet by packet, and counts
// the statuses (a repeated lane once).
template <int W>
void unpack(SolverWorkspace& ws, ContactProblem& p, SolveStats& stats) {
  int counts[3] = {0, 0, 0};
  const std::vector<ContactPacket<W>>& in = packets<W>(ws);
  for (std::size_t q = 0; q < ws.packet_count; ++q) {
    for (std::size_t l = 0; l < W; ++l) {
      const std::uint32_t k = ws.contact_of[W * q + l];
      if (l > 0 && k == ws.contact_of[W * q]) break;
      Contact& c = p.contacts[k];
      c.rn = in[q].rn[l];
      c.rt = in[q].rt[l];
      c.status = in[q].status[l];
      ++counts[static_cast<int>(c.status)];
    }
  }
  stats.open = counts[0];
  stats.stick = counts[1];
  stats.slide = counts[2];
}

// The sweep leaves wall bodies untouched, which is exact only if they are immovable: zero
// velocity and 1/m = 0, all +0 (contact_problem.hpp). Returns the number of disks.
std::int32_t require_immovable_walls(const ContactProblem& p) {
  if (p.bodies.size() < static_cast<std::size_t>(kWallCount))
    throw std::invalid_argument("solve_contacts: the bodies must end with the walls");
  const std::size_t n_disks = p.bodies.size() - kWallCount;
  for (std::size_t k = n_disks; k < p.bodies.size(); ++k) {
    const BodyVelocity& v = p.bodies[k];
    for (double x : {v.vx, v.vy, v.w, v.inv_m})
      if (x != 0.0 || std::signbit(x))
        throw std::invalid_argument("solve_contacts: wall bodies must be immovable (all +0)");
  }
  return static_cast<std::int32_t>(n_disks);
}

// The check pass: the local solutions and each contact's terms of the norms on the packets, then
// the sums in problem order (their rounding depends on the order).
template <int W>
ConvergenceNorms check(const ContactProblem& p, SolverWorkspace& ws, double tol) {
  ws.terms.resize(p.contacts.size());
  local_terms<W>(packets<W>(ws).data(), ws.packet_count, p.bodies.data(), ws.w_nn.data(),
                 ws.w_tt.data(), ws.contact_of.data(), ws.terms.data());
  NormSums sums;
  for (const NormTerms<double>& t : ws.terms) sums.add(t);
  return sums.norms(tol);
}

// When to run the next check pass. The criterion is evaluated on the impulses a solve returns,
// by the check pass alone; the cadence only chooses when to look, so it changes how many
// sweeps a solve does past convergence, never what converged means.
//   fixed: every check_every sweeps (SPEC §2.4); the default, with one early check after
// first_check sweeps (solve_packed: it only ends the solves it finds converged).
//   adaptive: after the first sweep (a quiet step of a slow loading converges in one), then at
// the sweep where the decrease of the norms predicts convergence. With η the criterion's worst
// ratio (converged when η < 1; criterion_ratio) at the last two checks, after s1 < s2 sweeps,
// the norms fall by ρ = (η2/η1)^(1/(s2 − s1)) per sweep, so η2 ρ^k < 1 after
// k = ln η2 / ln(1/ρ) sweeps. The wait is kept within [s/16, max(check_every, s/8)] (s the
// sweeps done): a check costs about one and a half sweeps, so checks stay under a tenth of the
// work, and the sweeps done past convergence under an eighth (with s/4, 9 % more sweeps than a
// check every 10 on captured hard problems; with s/8, 1 %). Without a decrease to extrapolate
// (the second check, or η not falling) the wait doubles.
//   Why adaptive is not the default: a quiet step then returns after one sweep with its
// residual just under tol, and in a deep pile these residuals keep the grains vibrating.
// Measured on a 4000-disk pile (paper preset, 33 d̄ thick) restarted at rest and held 3000
// steps at θ = 0: adaptive E_k 1–3e-6 m g d̄ per grain throughout (accelerated or plain,
// with or without overlap recovery; grains oscillate at ~2e-4 m/s but move 6 µm in 4 s),
// adaptive with tol/10 ≈ 1e-8, fixed 1.9e-10 after 1000 steps. In the paper-size ensemble
// one deposition in four took 241 100 steps to reach E_k < 1e-8 and four relaxation holds in
// ten stayed at 1e-6–4e-6 instead of decaying. On hard steps the adaptive cadence saves
// nothing (bench/hard_problems: 259 sweeps either way with the momentum).
//   Rejected: norms accumulated during the updating sweep (LMGC90's way). They measure the change
// the sweep made, not the residual of the impulses it returns, and summing them in lanes would
// make the stopping sweep depend on the packet width.
class CheckSchedule {
 public:
  explicit CheckSchedule(const SolverSettings& s) : s_(s) {}

  int first_wait() { return wait_ = s_.cadence == CheckCadence::fixed ? s_.check_every : 1; }

  // The sweeps to do before the next check, after a check that failed with ratio eta after
  // `sweeps` sweeps.
  int next_wait(int sweeps, double eta) {
    if (s_.cadence == CheckCadence::fixed) return s_.check_every;
    double wait = 2.0 * wait_;
    if (last_sweeps_ > 0 && eta < last_eta_ && eta > 1.0) {
      const double fall_per_sweep = std::log(last_eta_ / eta) / (sweeps - last_sweeps_);
      wait = std::ceil(std::log(eta) / fall_per_sweep);
    }
    const double lo = std::max(1, sweeps / 16), hi = std::max(s_.check_every, sweeps / 8);
    wait_ = static_cast<int>(std::clamp(wait, lo, hi));  // NaN η: the wait doubled above
    last_sweeps_ = sweeps;
    last_eta_ = eta;
    return wait_;
  }

 private:
  const SolverSettings& s_;
  int wait_ = 1;
  int last_sweeps_ = 0;
  double last_eta_ = 0.0;
};

// LMGC90's scramble: a new seeded random visiting order, the impulses carried over (the
// velocities are consistent with them and stay). The schedule of this order is not kept for
// the next solve.
template <int W>
void scramble(ContactProblem& p, const SolverSettings& s, std::int32_t n_disks, int sweeps,
              SolverWorkspace& ws, SolveStats& stats) {
  unpack<W>(ws, p, stats);
  shuffled_order(p.contacts.size(), mix_seed(s.shuffle_seed, static_cast<std::uint64_t>(sweeps)),
                 ws.order);
  schedule(p, n_disks, W, ws);
  assign_lanes<W>(p.contacts.size(), ws);
  pack<W, false>(p, n_disks, ws);
  ws.layout_lanes = 0;
}

bool backward_sweep(SweepOrder order, int sweep) {
  return order == SweepOrder::backward || (order == SweepOrder::symmetric && sweep % 2 == 1);
}

// Nesterov's momentum on the sweeps (SolverMethod::accelerated).
//   Derivation. With the friction thresholds frozen, a Gauss–Seidel sweep is a descent step of
// the convex QP ½ Rᵀ W R + qᵀ R on the box R_n ≥ 0, |R_t| ≤ μ R_n, like the projected
// gradient step of APGD (Heyn et al. 2013) or FISTA; the NLGS's law is that sweep with the
// thresholds following R_n. Nesterov's extrapolation between two steps,
//     R_{k+1} = sweep(Z_k),  θ_{k+1} = (1 + √(1 + 4θ_k²))/2,
//     Z_{k+1} = R_{k+1} + (θ_k − 1)/θ_{k+1} (R_{k+1} − R_k),
// needs about √κ steps where the plain step needs about κ (κ the condition number of the
// Jacobi-scaled W, which grows like the square of the number of layers). The fixed points are
// the NLGS's: Z = R there. The velocities are affine in the impulses, v = v_free + M⁻¹ Hᵀ R, so
// they are extrapolated with the same β and stay consistent without a product by W (up to
// rounding: solve_packed recomputes them exactly before returning).
//   Restart (θ = 1, Z = R): the law is not the gradient of a function, and without restarts the
// momentum diverges on every hard problem. The check's ratio (criterion_ratio) is the only
// residual at hand; the momentum restarts when it rose by more than kRestartRise since the
// previous check, so checks stay at most check_every sweeps apart while it runs.
//   Measured on the 56 hard problems of bench/hard_problems (a check every 10 sweeps, momentum
// from the first sweep; mean sweeps, NLGS 1216): restart on any rise 301, on a rise > 20 % 243, >
// 50 % 319; restart when the change a sweep makes grows (O'Donoghue & Candès' gradient test, per
// sweep): 392 on 5 of them (restarts too often); a check every 5 sweeps 255, every 20 364; β capped
// at 0.9 262; backward sweeps 236; symmetric ones diverge (the two half-sweeps are not one descent
// step); over-relaxation ω = 1.2 diverges on 5. Rejected: APGD itself (the Jacobi step from the
// NLGS's impulses after 100 sweeps, 1/λ_max step by power iterations): 254 iterations, but a
// product by W matrix-free costs 2.7 sweeps (1.2× faster than NLGS on 5 problems); MPRGP (Dostál)
// on the Tresca QP with s = μ R_n in an outer loop: thousands of contacts sit near a bound, so
// nearly every CG step was cut short (expansion steps), 660 iterations and 1400 products, 7×
// slower; the projected CG of Renouf and Alart (bench/pcg_prototype.py, 31 problems): 0.8 of the
// NLGS's iterations but two products by W each, 3.5× the cost of this momentum at best.
constexpr double kRestartRise = 1.2;

template <int W>
class Momentum {
 public:
  Momentum(std::vector<double>& impulses, std::vector<BodyVelocity>& bodies)
      : prev_(impulses), prev_bodies_(bodies) {}

  // Before a sweep: Z_k from R_k (the packets and bodies as the last sweep left them) and R_{k−1}.
  // The disks' velocities are extrapolated here, all before the sweep, as the sweep's first
  // update of a disk must find them; the packets' impulses by the sweep itself, each packet's
  // right before its update (PacketMomentum, contact_packet.hpp), as it returns.
  PacketMomentum extrapolate(std::size_t count, std::vector<BodyVelocity>& bodies,
                             std::int32_t n_disks) {
    if (!has_prev_) {  // θ = 1: Z = R, recorded
      prev_.resize(2 * W * count);
      prev_bodies_.assign(bodies.begin(), bodies.begin() + n_disks);
      theta_ = 1.0;
      has_prev_ = true;
      return {MomentumStep::record, 0.0, prev_.data()};
    }
    const double theta_next = 0.5 * (1.0 + std::sqrt(1.0 + 4.0 * theta_ * theta_));
    const double beta = (theta_ - 1.0) / theta_next;
    theta_ = theta_next;
    for (std::int32_t b = 0; b < n_disks; ++b) {
      BodyVelocity& v = bodies[b];
      BodyVelocity& old = prev_bodies_[b];
      const BodyVelocity now = v;
      v.vx += beta * (now.vx - old.vx);
      v.vy += beta * (now.vy - old.vy);
      v.w += beta * (now.w - old.w);
      old = now;
    }
    return {MomentumStep::extrapolate, beta, prev_.data()};
  }

  void reset() { has_prev_ = false; }

  // After a check that failed with this ratio.
  void checked(double ratio) {
    if (ratio > kRestartRise * last_ratio_) {
      has_prev_ = false;
      ++restarts;
    }
    last_ratio_ = ratio;
  }

  int restarts = 0;

 private:
  std::vector<double>& prev_;               // R_{k−1}: per packet W R_n, then W R_t
  std::vector<BodyVelocity>& prev_bodies_;  // v(R_{k−1}) of the disks
  double theta_ = 1.0, last_ratio_ = std::numeric_limits<double>::infinity();
  bool has_prev_ = false;
};

// Velocities recomputed from the impulses, v = v_free + M⁻¹ H R (packet order, as the warm
// start), after accelerated sweeps: the extrapolations leave them consistent only up to
// rounding.
template <int W>
void recompute_velocities(ContactProblem& p, const SolverWorkspace& ws) {
  std::copy(ws.free_velocities.begin(), ws.free_velocities.end(), p.bodies.begin());
  apply_packet_impulses<W>(packets<W>(const_cast<SolverWorkspace&>(ws)).data(), ws.packet_count,
                           p.bodies.data());
}

// The fallback, when the momentum spent its budget without convergence: plain sweeps from the
// best iterate (the lowest check ratio seen: the impulses where the momentum started, with the
// ratio of the last check before, or those of a check during the momentum), under-relaxed by
// kFallbackRelaxation, with a check every check_every sweeps whatever the cadence.
//   Why. On such steps the momentum's ratio wanders between 2 and 10 for its 1000 sweeps without
// settling, and Gauss–Seidel itself converges slowly or cycles there: the plain sweeps from where
// the momentum stopped cycle (ratio 1.3–4, for 9000 sweeps), and a check far apart (the adaptive
// cadence waits up to sweeps/8) misses the sweeps where a slow cycle dips under the criterion.
// Under-relaxation R ← ω R_local + (1 − ω) R keeps the fixed points and damps the cycles.
// Measured on the 18 steps of 8 quick-preset tilts (1000 disks, bench/hard_problems harvest
// --defaults --tilt) that did not converge in 10 000 sweeps (plain NLGS, forward and a check
// every 10 sweeps, fails 10 of them): from the momentum's start with the adaptive cadence (the
// former fallback) 18 fail; from the best iterate, a check every 10 sweeps, ω = 1: 12; ω = 0.8:
// 7 (on 7 of them ω = 0.8, 0.7, 0.6, 0.5: 1, 2, 2, 1 fail). On 61 steps that reached the fallback
// and converged, mean sweeps 1982 → 1147. The 56 hard problems of a 4000-disk pile never reach
// it. A smaller budget (300, 500 accelerated sweeps) makes these fallback steps cheaper (552,
// 687 sweeps) but the 4000-disk problems dearer (378, 300 sweeps instead of 249): kept at 1000.
constexpr double kFallbackRelaxation = 0.8;

// The impulses of the best iterate, kept for the fallback.
template <int W>
void save_impulses(SolverWorkspace& ws) {
  const ContactPacket<W>* packed = packets<W>(ws).data();
  ws.momentum_start.resize(2 * W * ws.packet_count);
  for (std::size_t q = 0; q < ws.packet_count; ++q)
    for (int l = 0; l < W; ++l) {
      ws.momentum_start[2 * W * q + l] = packed[q].rn[l];
      ws.momentum_start[2 * W * q + W + l] = packed[q].rt[l];
    }
}
template <int W>
void restore_impulses(SolverWorkspace& ws) {
  ContactPacket<W>* packed = packets<W>(ws).data();
  for (std::size_t q = 0; q < ws.packet_count; ++q)
    for (int l = 0; l < W; ++l) {
      packed[q].rn[l] = ws.momentum_start[2 * W * q + l];
      packed[q].rt[l] = ws.momentum_start[2 * W * q + W + l];
    }
}

// Which iterate the fallback starts from (see kFallbackRelaxation): the lowest check ratio seen
// since the momentum started, its impulses in ws.momentum_start.
class BestIterate {
 public:
  // The last check before the momentum: its ratio stands for the impulses where it starts.
  void before_start(double ratio) { ratio_ = ratio; }
  template <int W>
  void start(SolverWorkspace& ws) {
    save_impulses<W>(ws);
  }
  // A check during the momentum (on R_k, before its extrapolation).
  template <int W>
  void checked(double ratio, SolverWorkspace& ws) {
    if (!(ratio < ratio_)) return;
    ratio_ = ratio;
    save_impulses<W>(ws);
  }

 private:
  double ratio_ = std::numeric_limits<double>::infinity();
};

// The solve on packets of width W: schedule, pack, warm start, sweeps and checks, unpack.
template <int W>
void solve_packed(ContactProblem& p, const SolverSettings& s, std::int32_t n_disks,
                  SolverWorkspace& ws, SolveStats& stats) {
  if (!same_layout(p, s, W, ws)) {
    visiting_order(p.contacts.size(), s, ws.order);
    schedule(p, n_disks, W, ws);
    assign_lanes<W>(p.contacts.size(), ws);
  }
  const bool accelerated = s.method == SolverMethod::accelerated;
  if (accelerated) ws.free_velocities.assign(p.bodies.begin(), p.bodies.end());
  pack<W, true>(p, n_disks, ws);  // and the warm start, in problem order
  ContactPacket<W>* packed = packets<W>(ws).data();
  CheckSchedule cadence(s);
  // The early check (SolverSettings::first_check): if the criterion does not hold there, the
  // solve goes on to the cadence's first check as if it had not been made (bit for bit when the
  // momentum starts after it, as by default: before the momentum a check changes nothing).
  const bool early_check =
      s.cadence == CheckCadence::fixed && s.first_check > 0 && s.first_check < s.check_every;
  Momentum<W> momentum(ws.momentum_impulses, ws.momentum_bodies);
  bool exact_velocities = true;  // v = v_free + M⁻¹ H R as the sweeps keep it
  bool fallen_back = false;      // the budget is spent: plain sweeps from the best iterate
  BestIterate best;
  const auto accelerating = [&] {
    return accelerated && stats.sweeps >= s.accelerate_after &&
           stats.accelerated_sweeps < s.accelerate_sweeps;
  };
  for (int wait = early_check ? s.first_check : cadence.first_wait();
       stats.sweeps < s.max_sweeps;) {
    const int batch = std::min(wait, s.max_sweeps - stats.sweeps);
    const auto t0 = Clock::now();
    for (int k = 0; k < batch; ++k, ++stats.sweeps) {
      if (s.scramble_every > 0 && stats.sweeps > 0 && stats.sweeps % s.scramble_every == 0) {
        scramble<W>(p, s, n_disks, stats.sweeps, ws, stats);
        packed = packets<W>(ws).data();
        momentum.reset();  // its R_{k−1} is by lane of the old layout
      }
      PacketMomentum extrapolation;
      if (accelerating()) {
        if (stats.accelerated_sweeps == 0) best.start<W>(ws);
        extrapolation = momentum.extrapolate(ws.packet_count, p.bodies, n_disks);
        ++stats.accelerated_sweeps;
        exact_velocities = false;
      } else if (!exact_velocities) {  // the budget is spent: the fallback
        restore_impulses<W>(ws);
        recompute_velocities<W>(p, ws);
        exact_velocities = true;
        fallen_back = true;
      }
      sweep_packets<W>(packed, ws.packet_count, p.bodies.data(),
                       fallen_back ? kFallbackRelaxation * s.relaxation : s.relaxation,
                       backward_sweep(s.order, stats.sweeps), extrapolation);
    }
    const auto t1 = Clock::now();
    stats.norms = check<W>(p, ws, s.tol);
    ++stats.checks;
    stats.converged = is_converged(stats.norms, s.norm);
    if (stats.converged && !exact_velocities) {  // the criterion again, on exact velocities
      recompute_velocities<W>(p, ws);
      exact_velocities = true;
      stats.norms = check<W>(p, ws, s.tol);
      ++stats.checks;
      stats.converged = is_converged(stats.norms, s.norm);
    }
    stats.sweep_seconds += std::chrono::duration<double>(t1 - t0).count();
    stats.check_seconds += seconds_since(t1);
    if (stats.converged) break;
    if (early_check && stats.sweeps == s.first_check) {
      wait = cadence.first_wait() - s.first_check;
      continue;
    }
    const double ratio = criterion_ratio(stats.norms, s.norm);
    wait = cadence.next_wait(stats.sweeps, ratio);
    if (accelerated && stats.accelerated_sweeps == 0) best.before_start(ratio);
    if (accelerating()) {  // restarts need checks at a regular pace: every check_every sweeps
      momentum.checked(ratio);
      if (stats.accelerated_sweeps > 0) best.checked<W>(ratio, ws);
      wait = s.check_every;
    }
    if (fallen_back) wait = s.check_every;
  }
  if (!exact_velocities) recompute_velocities<W>(p, ws);
  unpack<W>(ws, p, stats);
  stats.restarts = momentum.restarts;
}

// The NLGS on packets of the widest width this processor runs (or the workspace's).
SolveStats solve_nlgs(ContactProblem& p, const SolverSettings& s, std::int32_t n_disks,
                      SolverWorkspace& ws) {
  SolveStats stats;
  const int lanes = ws.lanes != 0 ? ws.lanes : wide_packets_available() ? 4 : 2;
  if (lanes == 4) {
    solve_packed<4>(p, s, n_disks, ws, stats);
  } else if (lanes == 2) {
    solve_packed<2>(p, s, n_disks, ws, stats);
  } else {
    throw std::invalid_argument("solve_contacts: SolverWorkspace::lanes must be 0, 2 or 4");
  }
  return stats;
}

}  // namespace

bool is_converged(const ConvergenceNorms& n, ConvergenceNorm criterion) {
  if (n.active == 0) return true;
  const bool quad = std::abs(n.mean_dvor) < 1.0 && n.quad_dv < 1.0 && n.quad_dvr < 1.0;
  switch (criterion) {
    case ConvergenceNorm::quad:
      return quad;
    case ConvergenceNorm::maxm:
      return n.maxm_dv < 1.0 && n.maxm_dvr < 1.0;
    case ConvergenceNorm::qm16:
      return quad && n.maxm_dv < 16.666 && n.maxm_dvr < 16.666;
  }
  return false;
}

double criterion_ratio(const ConvergenceNorms& n, ConvergenceNorm criterion) {
  if (n.active == 0) return 0.0;
  const double quad = std::max({std::abs(n.mean_dvor), n.quad_dv, n.quad_dvr});
  const double maxm = std::max(n.maxm_dv, n.maxm_dvr);
  switch (criterion) {
    case ConvergenceNorm::quad:
      return quad;
    case ConvergenceNorm::maxm:
      return maxm;
    case ConvergenceNorm::qm16:
      return std::max(quad, maxm / 16.666);
  }
  return quad;
}

// With R⁻ the current impulse, R⁺ the local solution, ΔU = W(R⁺ − R⁻) the change of local
// velocity an update would make and R̄ = (R⁻ + R⁺)/2, over the n contacts with R̄ ≠ 0:
//   QuadWR = √(Σ½(|WR⁻|²+|WR⁺|²)/n),  MeanWRR = Σ½(R⁻·WR⁻ + R⁺·WR⁺)/n,
//   QuadDV = √(Σ|ΔU|²/n)/QuadWR,  QuadDVR = √(Σ|ΔU|²|R̄|²/n)/MeanWRR,
//   MeanDVoR = ΣR̄·ΔU/(n MeanWRR),  MaxmDV = max|ΔU|/QuadWR,  MaxmDVR = max|ΔU||R̄|/MeanWRR,
// each divided by tol.
ConvergenceNorms convergence_norms(const ContactProblem& p, double tol) {
  const double inv_h = 1.0 / p.h;
  NormSums sums;
  for (const Contact& c : p.contacts) {
    const LocalVelocity u = local_velocity(c, p.bodies[c.a], p.bodies[c.b]);
    const LocalSolution s =
        local_solution(c, u, gap_term(c.gap, inv_h, p.overlap_recovery, p.overlap_slop));
    sums.add(c.rn, c.rt, s.rn, s.rt, c.w_nn(), c.w_tt());
  }
  return sums.norms(tol);
}

namespace {

// The sweeps the Anderson mixing may take before plain sweeps take over (solve_contacts,
// plain_finish). The mixing can stall where plain sweeps converge: the two unconverged steps of
// the quick reproduction's tilt of pile 1 (1000 disks, steps 24 410–24 411; the first is
// tests/solver/data/tilt_mixing_stall_step.h5) stay at the same best point through 98 000 mixed
// sweeps (MaxmDVR 21 and 30 against 16.666), while the plain sweeps converge in 2730–4880. The
// 18 steps the mixing was chosen on converge within 1742 mixed sweeps (bench/README.md), so with
// 2000 they keep their bits.
constexpr int kMixingSweeps = 2000;

// Folds the stats of a later phase of one solve into stats: its sweeps and checks add, its end
// is the solve's.
void append_phase(const SolveStats& later, SolveStats& stats) {
  stats.sweeps += later.sweeps;
  stats.checks += later.checks;
  stats.sweep_seconds += later.sweep_seconds;
  stats.check_seconds += later.check_seconds;
  stats.converged = later.converged;
  stats.norms = later.norms;
  stats.open = later.open;
  stats.stick = later.stick;
  stats.slide = later.slide;
}

// The Anderson mixing after the sweeps (SolverSettings::anderson_after), its counts into stats.
void anderson_fallback(ContactProblem& p, const std::vector<BodyVelocity>& free,
                       const SolverSettings& s, SolveStats& stats) {
  const AndersonStats a =
      solve_anderson(p, free, s, std::min(kMixingSweeps, s.max_sweeps - stats.sweeps));
  stats.sweeps += a.sweeps;
  stats.anderson_sweeps = a.sweeps;
  stats.converged = a.converged;
  stats.norms = a.norms;
  int counts[3] = {0, 0, 0};
  for (const Contact& c : p.contacts) ++counts[static_cast<int>(c.status)];
  stats.open = counts[0];
  stats.stick = counts[1];
  stats.slide = counts[2];
}

// The impulses the step starts from (its warm start), kept for plain_finish.
void save_warm_start(const ContactProblem& p, SolverWorkspace& ws) {
  ws.warm_start.resize(2 * p.contacts.size());
  for (std::size_t k = 0; k < p.contacts.size(); ++k) {
    ws.warm_start[2 * k] = p.contacts[k].rn;
    ws.warm_start[2 * k + 1] = p.contacts[k].rt;
  }
}

// After the mixing's budget: the reference's sweeps again from the step's warm start, under-relaxed
// as the momentum's fallback (kFallbackRelaxation), up to max_sweeps in all (the bodies back to
// v_free, which the plain method leaves in the workspace as it is). Measured on the three steps
// of the quick reproduction that the mixing left unconverged (bench/README.md): from the warm
// start at ω = 0.8 all three converge (3320–5250 sweeps); from the mixing's best point at ω = 1 or
// 0.8, the large cycle's step 99 792 of pile 2 does not in 6000.
void plain_finish(ContactProblem& p, const SolverSettings& s, std::int32_t n_disks,
                  SolverWorkspace& ws, SolveStats& stats) {
  SolverSettings plain = s;
  plain.method = SolverMethod::nlgs;
  plain.anderson_after = 0;
  plain.relaxation = kFallbackRelaxation * s.relaxation;
  plain.max_sweeps = s.max_sweeps - stats.sweeps;
  for (std::size_t k = 0; k < p.contacts.size(); ++k) {
    p.contacts[k].rn = ws.warm_start[2 * k];
    p.contacts[k].rt = ws.warm_start[2 * k + 1];
  }
  p.bodies = ws.free_velocities;
  append_phase(solve_nlgs(p, plain, n_disks, ws), stats);
}

}  // namespace

SolveStats solve_contacts(ContactProblem& p, const SolverSettings& s) {
  SolverWorkspace ws;
  return solve_contacts(p, s, ws);
}

SolveStats solve_contacts(ContactProblem& p, const SolverSettings& s, SolverWorkspace& ws) {
  const std::int32_t n_disks = require_immovable_walls(p);
  if (p.contacts.empty()) {
    SolveStats stats;
    stats.converged = true;
    return stats;
  }
  if (s.method == SolverMethod::accelerated && s.order == SweepOrder::symmetric)
    throw std::invalid_argument(
        "solve_contacts: the accelerated method needs forward or backward sweeps");
  // anderson_after: the sweeps stop there, and the mixing needs v_free (the accelerated method
  // copies it into the same place itself).
  const bool anderson = s.anderson_after > 0 && s.anderson_after < s.max_sweeps;
  SolverSettings sweeps = s;
  if (anderson) {
    sweeps.max_sweeps = s.anderson_after;
    if (s.method != SolverMethod::accelerated)
      ws.free_velocities.assign(p.bodies.begin(), p.bodies.end());
    save_warm_start(p, ws);
  }
  SolveStats stats = solve_nlgs(p, sweeps, n_disks, ws);
  if (anderson && !stats.converged) anderson_fallback(p, ws.free_velocities, s, stats);
  if (anderson && !stats.converged && stats.sweeps < s.max_sweeps)
    plain_finish(p, s, n_disks, ws, stats);
  if (!stats.converged && s.strict)
    throw SolverNotConverged("NLGS did not converge in " + std::to_string(stats.sweeps) +
                             " sweeps (QuadDV " + std::to_string(stats.norms.quad_dv) + ")");
  return stats;
}

}  // namespace unjam
