#include "accumulated_slip.hpp"

#include <algorithm>

#include "contact_geometry.hpp"
#include "contact_slip.hpp"

namespace unjam {

SlipObservables accumulated_slip(const World& w, double h) {
  SlipObservables o;
  const double d = w.disks.mean_diameter();
  int active = 0;
  for (const Contact& c : w.contacts) {
    if (!is_active(c) || is_wall_contact(w, c)) continue;
    ++active;
    o.mean += c.slip;
    o.max = std::max(o.max, c.slip);
    if (is_critical(c)) o.step += step_slip(w, c, h);
  }
  if (active > 0) o.mean /= active;
  o.mean /= d;
  o.max /= d;
  o.step /= d;
  return o;
}

}  // namespace unjam
