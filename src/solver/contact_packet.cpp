#include "contact_packet.hpp"

#include "packet_kernel.hpp"

namespace unjam {

UNJAM_DEFINE_PACKET_KERNELS(2)

#ifdef UNJAM_AVX_KERNEL
// The W = 4 kernels are in contact_packet_avx.cpp, built with -mavx; they run only if the
// processor has AVX.
bool wide_packets_available() {
  return __builtin_cpu_supports("avx");
}
#else
// No AVX translation unit in this build: W = 4 is never chosen, but still defined (the vector
// extension lowers it to pairs of W = 2 operations) so that it links and can be tested.
bool wide_packets_available() {
  return false;
}
UNJAM_DEFINE_PACKET_KERNELS(4)
#endif

}  // namespace unjam
