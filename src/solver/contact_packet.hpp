// The unit of work of the NLGS sweep: two contacts of one level of the schedule (nlgs.cpp), which
// share no body, updated side by side in the two lanes of a vector register.
//
// Each lane does exactly the operations of the scalar update of local_update.hpp, in the same
// order (IEEE arithmetic is the same lane by lane, and no operation is fused), so a packet gives
// the same bits as two scalar updates. A packet with one contact duplicates it into its second
// lane: both lanes then read the same values, compute the same results and store them on the
// same bodies, which is harmless; only lane 0 is read back.
#pragma once

#include <cstddef>
#include <cstdint>

#include "contact.hpp"
#include "contact_problem.hpp"

namespace unjam {

struct alignas(16) ContactPacket {
  double nx[2], ny[2];              // normal a → b
  double ra[2], rb[2];              // lever arms [m]
  double ca[2], cb[2];              // r/I [1/(kg m)]
  double gap_term[2];               // max(0, g_m/h) [m/s]
  double mu[2];                     // Coulomb coefficient
  double inv_w_nn[2], inv_w_tt[2];  // 1/W_nn, 1/W_tt [kg/m]
  double rn[2], rt[2];              // impulses [N s/m]
  std::int32_t a[2], b[2];          // bodies
  ContactStatus status[2];
  bool wall;  // wall contacts: body a immovable, never written
};

// Copies contact c into lane l (0 or 1) of p; gap_term = max(0, g_m/h).
inline void set_lane(ContactPacket& p, int l, const Contact& c, double gap_term, bool wall) {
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

// Makes lane 1 a copy of lane 0 (a packet holding one contact).
void duplicate_lane(ContactPacket& p);

// Adds the packets' impulses to the body velocities, v += M⁻¹ H R (the warm start), packet by
// packet: for each body, the contributions arrive in the order of its contacts in the packets.
void apply_packet_impulses(const ContactPacket* packets, std::size_t count, BodyVelocity* bodies);

// One Gauss–Seidel sweep over packets[0..count) in order, relaxation ω.
void sweep_packets(ContactPacket* packets, std::size_t count, BodyVelocity* bodies, double omega);

// The check pass's local problems: for each lane, the current impulses R⁻ and the local solution
// R⁺ (nothing is updated), written at terms[contact_of[2 × packet + lane]].
struct LocalTerms {
  double rn, rt, rn_local, rt_local;
};
void local_terms(const ContactPacket* packets, std::size_t count, const BodyVelocity* bodies,
                 const std::uint32_t* contact_of, LocalTerms* terms);

}  // namespace unjam
