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

// local_update.hpp, lane by lane: local velocity, trial impulses, project_coulomb, relaxation,
// velocity update. For a wall contact (kWall) body a is immovable and all zero: its terms are
// exact zeros (v_b − (+0) = v_b, r_a ω_a = +0, and it would be written back unchanged), so they
// are left out, which gives the same bits.
template <bool kWall>
inline void update(ContactPacket& c, BodyVelocity* bodies, v2d omega, v2d keep) {
  BodyVelocity& B0 = bodies[c.b[0]];
  BodyVelocity& B1 = bodies[c.b[1]];
  BodyVelocity& A0 = bodies[c.a[0]];
  BodyVelocity& A1 = bodies[c.a[1]];
  Velocities b = gather(B0, B1), a{};
  const v2d nx = load(c.nx), ny = load(c.ny), rb = load(c.rb);
  v2d un, ut;
  if constexpr (kWall) {
    un = b.vx * nx + b.vy * ny;
    ut = b.vy * nx - b.vx * ny - rb * b.w;
  } else {
    a = gather(A0, A1);
    const v2d dvx = b.vx - a.vx, dvy = b.vy - a.vy;
    un = dvx * nx + dvy * ny;
    ut = dvy * nx - dvx * ny - load(c.ra) * a.w - rb * b.w;
  }
  const v2d rn0 = load(c.rn), rt0 = load(c.rt);
  const v2d rn_trial = rn0 - (un + load(c.gap_term)) * load(c.inv_w_nn);
  const v2d rt_trial = rt0 - ut * load(c.inv_w_tt);
  // project_coulomb (local_law.hpp)
  const v2m open = rn_trial <= v2d{};
  const v2d limit = load(c.mu) * rn_trial;
  const v2m stick = abs(rt_trial) <= limit;
  const v2d rt_local = select(open, v2d{}, select(stick, rt_trial, copysign(limit, rt_trial)));
  const v2d rn_local = select(open, v2d{}, rn_trial);
  const v2d rn = omega * rn_local + keep * rn0, rt = omega * rt_local + keep * rt0;
  const v2d drn = rn - rn0, drt = rt - rt0;
  const v2d px = drn * nx - drt * ny, py = drn * ny + drt * nx;
  b.vx += v2d{B0.inv_m, B1.inv_m} * px;
  b.vy += v2d{B0.inv_m, B1.inv_m} * py;
  b.w -= load(c.cb) * drt;
  scatter(b, B0, B1);
  if constexpr (!kWall) {
    a.vx -= v2d{A0.inv_m, A1.inv_m} * px;
    a.vy -= v2d{A0.inv_m, A1.inv_m} * py;
    a.w -= load(c.ca) * drt;
    scatter(a, A0, A1);
  }
  store(c.rn, rn);
  store(c.rt, rt);
  // open → 0, stick → 1, slide → 2 (ContactStatus); a true mask lane is −1.
  const v2m status = (v2m{2, 2} + stick) & ~open;
  c.status[0] = static_cast<ContactStatus>(status[0]);
  c.status[1] = static_cast<ContactStatus>(status[1]);
}

}  // namespace

void set_lane(ContactPacket& p, int l, const Contact& c, double gap_term, bool wall) {
  p.nx[l] = c.nx;
  p.ny[l] = c.ny;
  p.ra[l] = c.ra;
  p.rb[l] = c.rb;
  p.ca[l] = c.ca;
  p.cb[l] = c.cb;
  p.gap_term[l] = gap_term;
  p.mu[l] = c.mu;
  p.inv_w_nn[l] = c.inv_w_nn;
  p.inv_w_tt[l] = c.inv_w_tt;
  p.rn[l] = c.rn;
  p.rt[l] = c.rt;
  p.a[l] = c.a;
  p.b[l] = c.b;
  p.status[l] = c.status;
  p.wall = wall;
}

void duplicate_lane(ContactPacket& p) {
  for (double* f :
       {p.nx, p.ny, p.ra, p.rb, p.ca, p.cb, p.gap_term, p.mu, p.inv_w_nn, p.inv_w_tt, p.rn, p.rt})
    f[1] = f[0];
  p.a[1] = p.a[0];
  p.b[1] = p.b[0];
  p.status[1] = p.status[0];
}

LaneContact lane(const ContactPacket& p, int l) {
  return {p.a[l],  p.b[l],        p.nx[l], p.ny[l],       p.ra[l],       p.rb[l], p.ca[l],
          p.cb[l], p.gap_term[l], p.mu[l], p.inv_w_nn[l], p.inv_w_tt[l], p.rn[l], p.rt[l]};
}

void sweep_packets(ContactPacket* packets, std::size_t count, BodyVelocity* bodies, double omega) {
  const v2d w = {omega, omega}, keep = {1.0 - omega, 1.0 - omega};
  for (std::size_t k = 0; k < count; ++k) {
    if (packets[k].wall) {
      update<true>(packets[k], bodies, w, keep);
    } else {
      update<false>(packets[k], bodies, w, keep);
    }
  }
}

}  // namespace unjam
