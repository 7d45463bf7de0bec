#include "contact_packet.hpp"

#include <cstring>

namespace unjam {
namespace {

// Two doubles in a vector register (GCC/Clang vector extension: SSE2 on x86-64, NEON on
// AArch64). Arithmetic is lane by lane with the scalar IEEE semantics.
using v2d = double __attribute__((vector_size(16)));
using v2m = decltype(v2d{} <= v2d{});  // lane masks: all ones (true) or all zeros

inline v2d load(const double (&x)[2]) {
  v2d v;
  std::memcpy(&v, x, sizeof v);
  return v;
}
inline void store(double (&x)[2], v2d v) {
  std::memcpy(x, &v, sizeof v);
}

constexpr v2m kSign = {static_cast<std::int64_t>(0x8000000000000000ULL),
                       static_cast<std::int64_t>(0x8000000000000000ULL)};
inline v2d select(v2m m, v2d a, v2d b) {
  return (v2d)(((v2m)a & m) | ((v2m)b & ~m));
}
inline v2d abs(v2d x) {
  return (v2d)((v2m)x & ~kSign);
}
inline v2d copysign(v2d magnitude, v2d sign) {
  return (v2d)(((v2m)magnitude & ~kSign) | ((v2m)sign & kSign));
}

struct Velocities {
  v2d vx, vy, w;
};
inline Velocities gather(const BodyVelocity& b0, const BodyVelocity& b1) {
  return {v2d{b0.vx, b1.vx}, v2d{b0.vy, b1.vy}, v2d{b0.w, b1.w}};
}
inline void scatter(const Velocities& v, BodyVelocity& b0, BodyVelocity& b1) {
  b0.vx = v.vx[0];
  b0.vy = v.vy[0];
  b0.w = v.w[0];
  b1.vx = v.vx[1];
  b1.vy = v.vy[1];
  b1.w = v.w[1];
}

// The local problems of a packet (local_update.hpp, lane by lane): the bodies' velocities, the
// local velocity, the trial impulses and project_coulomb. For a wall contact (kWall) body a is
// immovable and all zero: its terms are exact zeros (v_b − (+0) = v_b, r_a ω_a = +0), so they
// are left out, which gives the same bits.
struct LaneSolution {
  Velocities a, b;         // the bodies' velocities (a: not read for walls)
  v2d rn0, rt0;            // current impulses R⁻
  v2d rn_local, rt_local;  // local solution R⁺
  v2m open, stick;
};

template <bool kWall>
inline LaneSolution solve_lanes(const ContactPacket& c, const BodyVelocity* bodies) {
  LaneSolution s{};
  s.b = gather(bodies[c.b[0]], bodies[c.b[1]]);
  const v2d nx = load(c.nx), ny = load(c.ny), rb = load(c.rb);
  v2d un, ut;
  if constexpr (kWall) {
    un = s.b.vx * nx + s.b.vy * ny;
    ut = s.b.vy * nx - s.b.vx * ny - rb * s.b.w;
  } else {
    s.a = gather(bodies[c.a[0]], bodies[c.a[1]]);
    const v2d dvx = s.b.vx - s.a.vx, dvy = s.b.vy - s.a.vy;
    un = dvx * nx + dvy * ny;
    ut = dvy * nx - dvx * ny - load(c.ra) * s.a.w - rb * s.b.w;
  }
  s.rn0 = load(c.rn);
  s.rt0 = load(c.rt);
  const v2d rn_trial = s.rn0 - (un + load(c.gap_term)) * load(c.inv_w_nn);
  const v2d rt_trial = s.rt0 - ut * load(c.inv_w_tt);
  // project_coulomb (local_law.hpp)
  s.open = rn_trial <= v2d{};
  const v2d limit = load(c.mu) * rn_trial;
  s.stick = abs(rt_trial) <= limit;
  s.rt_local = select(s.open, v2d{}, select(s.stick, rt_trial, copysign(limit, rt_trial)));
  s.rn_local = select(s.open, v2d{}, rn_trial);
  return s;
}

// apply_impulse (local_update.hpp) lane by lane, on the velocities a, b gathered from the bodies.
template <bool kWall>
inline void push(const ContactPacket& c, v2d drn, v2d drt, Velocities& a, Velocities& b,
                 BodyVelocity* bodies) {
  BodyVelocity& B0 = bodies[c.b[0]];
  BodyVelocity& B1 = bodies[c.b[1]];
  const v2d nx = load(c.nx), ny = load(c.ny);
  const v2d px = drn * nx - drt * ny, py = drn * ny + drt * nx;
  b.vx += v2d{B0.inv_m, B1.inv_m} * px;
  b.vy += v2d{B0.inv_m, B1.inv_m} * py;
  b.w -= load(c.cb) * drt;
  scatter(b, B0, B1);
  if constexpr (!kWall) {
    BodyVelocity& A0 = bodies[c.a[0]];
    BodyVelocity& A1 = bodies[c.a[1]];
    a.vx -= v2d{A0.inv_m, A1.inv_m} * px;
    a.vy -= v2d{A0.inv_m, A1.inv_m} * py;
    a.w -= load(c.ca) * drt;
    scatter(a, A0, A1);
  }
}

// The relaxation R ← ω R⁺ + (1 − ω) R⁻. At ω = 1 (kPlain) the products by 1 are exact and
// R_n⁺ + 0 · R_n⁻ = R_n⁺ (R_n⁺ is +0 or positive, R_n⁻ finite), so R_n = R_n⁺ is the same value;
// R_t⁺ can be −0, where adding 0 · R_t⁻ (= ±0) decides the sign, so that term stays.
template <bool kPlain>
inline void relax(const LaneSolution& s, v2d omega, v2d keep, v2d& rn, v2d& rt) {
  if constexpr (kPlain) {
    rn = s.rn_local;
    rt = s.rt_local + keep * s.rt0;
  } else {
    rn = omega * s.rn_local + keep * s.rn0;
    rt = omega * s.rt_local + keep * s.rt0;
  }
}

// One NLGS update of the packet: local solution, relaxation, velocities.
template <bool kWall, bool kPlain>
inline void update(ContactPacket& c, BodyVelocity* bodies, v2d omega, v2d keep) {
  LaneSolution s = solve_lanes<kWall>(c, bodies);
  v2d rn, rt;
  relax<kPlain>(s, omega, keep, rn, rt);
  push<kWall>(c, rn - s.rn0, rt - s.rt0, s.a, s.b, bodies);
  store(c.rn, rn);
  store(c.rt, rt);
  // open → 0, stick → 1, slide → 2 (ContactStatus); a true mask lane is −1.
  const v2m status = (v2m{2, 2} + s.stick) & ~s.open;
  c.status[0] = static_cast<ContactStatus>(status[0]);
  c.status[1] = static_cast<ContactStatus>(status[1]);
}

template <bool kWall>
inline void apply_impulses(const ContactPacket& c, BodyVelocity* bodies) {
  Velocities b = gather(bodies[c.b[0]], bodies[c.b[1]]), a{};
  if constexpr (!kWall) a = gather(bodies[c.a[0]], bodies[c.a[1]]);
  push<kWall>(c, load(c.rn), load(c.rt), a, b, bodies);
}

template <bool kWall>
inline void write_terms(const ContactPacket& c, const BodyVelocity* bodies,
                        const std::uint32_t* contact_of, LocalTerms* terms) {
  const LaneSolution s = solve_lanes<kWall>(c, bodies);
  for (int l = 0; l < 2; ++l)
    terms[contact_of[l]] = {s.rn0[l], s.rt0[l], s.rn_local[l], s.rt_local[l]};
}

// Calls f<true> on wall packets and f<false> on the others, in order.
template <class F>
inline void for_each_packet(std::size_t count, const ContactPacket* packets, F&& f) {
  for (std::size_t k = 0; k < count; ++k) {
    if (packets[k].wall) {
      f.template operator()<true>(k);
    } else {
      f.template operator()<false>(k);
    }
  }
}

}  // namespace

void duplicate_lane(ContactPacket& p) {
  for (double* f :
       {p.nx, p.ny, p.ra, p.rb, p.ca, p.cb, p.gap_term, p.mu, p.inv_w_nn, p.inv_w_tt, p.rn, p.rt})
    f[1] = f[0];
  p.a[1] = p.a[0];
  p.b[1] = p.b[0];
  p.status[1] = p.status[0];
}

void apply_packet_impulses(const ContactPacket* packets, std::size_t count, BodyVelocity* bodies) {
  for_each_packet(count, packets,
                  [&]<bool kWall>(std::size_t k) { apply_impulses<kWall>(packets[k], bodies); });
}

void sweep_packets(ContactPacket* packets, std::size_t count, BodyVelocity* bodies, double omega) {
  const v2d w = {omega, omega}, keep = {1.0 - omega, 1.0 - omega};
  if (omega == 1.0) {
    for_each_packet(count, packets, [&]<bool kWall>(std::size_t k) {
      update<kWall, true>(packets[k], bodies, w, keep);
    });
  } else {
    for_each_packet(count, packets, [&]<bool kWall>(std::size_t k) {
      update<kWall, false>(packets[k], bodies, w, keep);
    });
  }
}

void local_terms(const ContactPacket* packets, std::size_t count, const BodyVelocity* bodies,
                 const std::uint32_t* contact_of, LocalTerms* terms) {
  for_each_packet(count, packets, [&]<bool kWall>(std::size_t k) {
    write_terms<kWall>(packets[k], bodies, contact_of + 2 * k, terms);
  });
}

}  // namespace unjam
