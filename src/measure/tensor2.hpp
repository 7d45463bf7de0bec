// Second-order tensors of the plane (stress, fabric) and the angle convention of SPEC §5:
// directions are axes (v and −v are the same), measured from the surface normal n_S, in degrees,
// signed, in (−90°, 90°], positive clockwise like the tilt θ.
#pragma once

#include <cmath>
#include <limits>

#include "vec2.hpp"

namespace unjam {

// T_ij with i, j ∈ {x, y} in the box frame.
struct Tensor2 {
  double xx = 0, xy = 0, yx = 0, yy = 0;

  Tensor2& operator+=(const Tensor2& o) {
    xx += o.xx;
    xy += o.xy;
    yx += o.yx;
    yy += o.yy;
    return *this;
  }
  double trace() const { return xx + yy; }
};

inline Tensor2 operator*(double s, const Tensor2& t) {
  return {s * t.xx, s * t.xy, s * t.yx, s * t.yy};
}
inline Tensor2 operator+(Tensor2 a, const Tensor2& b) {
  return a += b;
}

// (a ⊗ b)_ij = a_i b_j.
inline Tensor2 outer(Vec2 a, Vec2 b) {
  return {a.x * b.x, a.x * b.y, a.y * b.x, a.y * b.y};
}

// ½ (T + Tᵀ).
inline Tensor2 symmetric_part(const Tensor2& t) {
  const double off = 0.5 * (t.xy + t.yx);
  return {t.xx, off, off, t.yy};
}

// T·v.
inline Vec2 apply(const Tensor2& t, Vec2 v) {
  return {t.xx * v.x + t.xy * v.y, t.yx * v.x + t.yy * v.y};
}

// Eigen-decomposition of the symmetric part: major ≥ minor, and the unit major axis. For an
// isotropic tensor the axis is undefined; x is returned.
struct PrincipalAxes {
  double major = 0, minor = 0;
  Vec2 major_axis{1, 0};
};

inline PrincipalAxes principal_axes(const Tensor2& t) {
  const Tensor2 s = symmetric_part(t);
  const double mean = 0.5 * (s.xx + s.yy);
  const double half_diff = 0.5 * (s.xx - s.yy);
  const double radius = std::hypot(half_diff, s.xy);
  // Angle of the major axis from x, counter-clockwise: α = ½ atan2(2 T_xy, T_xx − T_yy).
  const double alpha = 0.5 * std::atan2(s.xy, half_diff);
  return {mean + radius, mean - radius, {std::cos(alpha), std::sin(alpha)}};
}

// The box-frame tangent of the surface, pointing to x = L: t_S = (n_S,y, −n_S,x) (SPEC §5.3).
inline Vec2 surface_tangent(Vec2 n_s) {
  return {n_s.y, -n_s.x};
}

// Angle of the axis `axis` from n_S [°], positive clockwise, in (−90°, 90°].
inline double axis_angle_deg(Vec2 axis, Vec2 n_s) {
  // cross(axis, n_S) > 0 when the axis is clockwise from n_S.
  double a = rad_to_deg(std::atan2(cross(axis, n_s), dot(axis, n_s)));
  if (a > 90.0) a -= 180.0;
  if (a <= -90.0) a += 180.0;
  return a;
}

// Angle of the major principal axis from n_S [°] (Ψ for a stress, Φ for a fabric); NaN when
// the tensor has no major axis (equal eigenvalues: an empty network's zero tensor), rather than
// the x axis principal_axes falls back to, which would read as a direction of the network.
inline double major_direction_deg(const Tensor2& t, Vec2 n_s) {
  const PrincipalAxes axes = principal_axes(t);
  if (axes.major == axes.minor) return std::numeric_limits<double>::quiet_NaN();
  return axis_angle_deg(axes.major_axis, n_s);
}

}  // namespace unjam
