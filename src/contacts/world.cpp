#include "world.hpp"

#include <cmath>

namespace unjam {

Vec2 World::gravity_vector() const {
  const double t = deg_to_rad(tilt_deg);
  return {gravity * std::sin(t), -gravity * std::cos(t)};
}

}  // namespace unjam
