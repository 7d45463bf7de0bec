#include "force_columns.hpp"

#include <cmath>
#include <stdexcept>

namespace unjam {

ForceColumns force_columns(std::span<const Contact> contacts, double h) {
  if (!(h > 0)) throw std::invalid_argument("force_columns: the time step h must be > 0");
  ForceColumns f;
  f.normal.reserve(contacts.size());
  f.tangential.reserve(contacts.size());
  f.mobilisation.reserve(contacts.size());
  for (const Contact& c : contacts) {
    const double n = c.rn / h, t = c.rt / h;
    f.normal.push_back(n);
    f.tangential.push_back(t);
    f.mobilisation.push_back(n > 0 && c.mu > 0 ? std::abs(t) / (c.mu * n) : 0.0);
  }
  return f;
}

}  // namespace unjam
