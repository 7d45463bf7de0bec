// The W = 4 packet kernels, built with -mavx (CMakeLists.txt): only the internal-linkage code of
// packet_kernel.hpp is compiled here, so no AVX instruction reaches code shared with other
// translation units. nlgs.cpp calls them only when wide_packets_available().
#include "contact_packet.hpp"
#include "packet_kernel.hpp"

namespace unjam {

UNJAM_DEFINE_PACKET_KERNELS(4)

}  // namespace unjam
