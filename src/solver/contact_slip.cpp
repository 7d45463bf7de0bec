#include "contact_slip.hpp"

namespace unjam {

void reset_slip(World& w) {
  for (Contact& c : w.contacts) c.slip = c.slip_total = 0.0;
}

}  // namespace unjam
