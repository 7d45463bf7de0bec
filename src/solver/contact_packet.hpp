// The unit of work of the NLGS sweep: two contacts of one level of the schedule (nlgs.cpp), which
// share no body, updated side by side in the two lanes of a vector register.
//
// Each lane does exactly the operations of the scalar update of local_update.hpp, in the same
// order (IEEE arithmetic is the same lane by lane, and no operation is fused), so a packet gives
// the same bits as two scalar updates. A packet with one contact duplicates it into its second
// lane: both lanes then compute and store the same values on the same bodies, which is
// harmless, and only lane 0 is read back.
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

// One lane of a packet as a plain contact, for scalar code (local_update.hpp).
struct LaneContact {
  std::int32_t a, b;
  double nx, ny, ra, rb, ca, cb, gap_term, mu, inv_w_nn, inv_w_tt, rn, rt;
};

// Copies contact c into lane `lane` (0 or 1) of p; gap_term = max(0, g_m/h).
void set_lane(ContactPacket& p, int lane, const Contact& c, double gap_term, bool wall);
// Makes lane 1 a copy of lane 0 (a packet holding one contact).
void duplicate_lane(ContactPacket& p);
LaneContact lane(const ContactPacket& p, int lane);

// One Gauss–Seidel sweep over packets[0..count) in order, relaxation ω.
void sweep_packets(ContactPacket* packets, std::size_t count, BodyVelocity* bodies, double omega);

}  // namespace unjam
