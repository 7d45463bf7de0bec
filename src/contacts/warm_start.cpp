#include "warm_start.hpp"

namespace unjam {

std::size_t warm_start(std::span<const Contact> previous, std::span<Contact> current) {
  std::size_t matched = 0, p = 0;
  for (Contact& c : current) {
    while (p < previous.size() && pair_less(previous[p], c)) ++p;
    if (p < previous.size() && previous[p].a == c.a && previous[p].b == c.b) {
      c.rn = previous[p].rn;
      c.rt = previous[p].rt;
      c.status = previous[p].status;
      c.slip = previous[p].slip;
      c.slip_total = previous[p].slip_total;
      ++matched;
    }
  }
  return matched;
}

}  // namespace unjam
