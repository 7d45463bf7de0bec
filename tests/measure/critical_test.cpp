#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "contact_geometry.hpp"
#include "correlation_length.hpp"
#include "critical_fraction.hpp"
#include "measure_scenes.hpp"
#include "surface.hpp"

namespace unjam {
namespace {

constexpr double kD = 2.5e-3;  // [m]
constexpr int kSide = 61;      // lattice of kSide × kSide disks, 61 d̄ thick

// ν counts active grain–grain contacts; walls are counted apart; inactive ones in neither.
TEST(CriticalFraction, CountsActiveSlidingContacts) {
  World w = test::square_lattice(5, 1, kD, 0.0);
  const auto slide = ContactStatus::slide;
  w.contacts.push_back(test::pair_contact(w, 0, 1, 2e-6, 1e-6, slide));
  w.contacts.push_back(test::pair_contact(w, 1, 2, 2e-6, 0.4e-6));
  w.contacts.push_back(test::pair_contact(w, 2, 3, 2e-6, -1e-6, slide));
  w.contacts.push_back(test::pair_contact(w, 3, 4, 2e-6, 0.0));
  w.contacts.push_back(test::pair_contact(w, 0, 2, 0.0, 0.0));  // inactive
  for (int i = 0; i < 4; ++i)
    w.contacts.push_back(test::wall_contact(w, Wall::bottom, i, 1e-6, i == 0 ? 0.5e-6 : 0.0,
                                            i == 0 ? slide : ContactStatus::stick));
  EXPECT_DOUBLE_EQ(critical_fraction(w), 2.0 / 4.0);
  EXPECT_DOUBLE_EQ(wall_critical_fraction(w), 1.0 / 4.0);
  const std::vector<double> m = friction_mobilization(w);
  ASSERT_EQ(m.size(), w.contacts.size());
  EXPECT_DOUBLE_EQ(m[0], 1.0);  // |T| = μN
  EXPECT_DOUBLE_EQ(m[1], 0.4);  // 0.4e-6 / (0.5 × 2e-6)
  EXPECT_DOUBLE_EQ(m[2], 1.0);
  EXPECT_DOUBLE_EQ(m[3], 0.0);
  EXPECT_DOUBLE_EQ(m[4], 0.0);  // inactive
  EXPECT_DOUBLE_EQ(m[5], 1.0);
  World empty;
  EXPECT_EQ(critical_fraction(empty), 0.0);
}

// A kSide × kSide lattice (jittered by 1e-3 d̄ so that no two distances tie with a step) with
// all its contacts active; `critical(point)` chooses the sliding ones.
template <class F>
World lattice_with_critical(F critical) {
  World w = test::square_lattice(kSide, kSide, kD, 1e-3);
  test::add_lattice_contacts(w, kSide, kSide, 1e-6);
  for (Contact& c : w.contacts)
    if (critical(contact_point(w, c))) c.status = ContactStatus::slide;
  return w;
}

double rc(const World& w, CorrelationMethod method) {
  MeasureSettings s;
  s.correlation = method;
  return correlation_length(w, free_surface(w.disks, w.box, s), s);
}

TEST(CorrelationLength, NoCriticalContactGivesZero) {
  const World w = lattice_with_critical([](Vec2) { return false; });
  for (auto m : {CorrelationMethod::disks, CorrelationMethod::cells, CorrelationMethod::clusters})
    EXPECT_EQ(rc(w, m), 0.0);
}

// ν_c(r) = 1 at every r: never at or below ν_crit, so every r_c(c) is the pile thickness
// H = mean h / d̄ (61 rows of touching disks: 61 d̄ up to the jitter, i.e. 1e-3).
TEST(CorrelationLength, AllCriticalGivesThePileThickness) {
  const World w = lattice_with_critical([](Vec2) { return true; });
  const double thickness = free_surface(w.disks, w.box, MeasureSettings{}).mean_height / kD;
  ASSERT_NEAR(thickness, kSide, 2e-3);
  // Mean of ~7000 equal values: rounding only.
  EXPECT_NEAR(rc(w, CorrelationMethod::disks), thickness, 1e-9);
  EXPECT_NEAR(rc(w, CorrelationMethod::cells), thickness, 1e-9);
}

// The disks definition written out directly, all pairs, as the reference of the cell-list code.
double brute_force_rc(const World& w, double nu_crit) {
  std::vector<Vec2> p;
  std::vector<bool> crit;
  for (const Contact& c : w.contacts) {
    if (!is_active(c) || is_wall_contact(w, c)) continue;
    p.push_back(contact_point(w, c));
    crit.push_back(c.status == ContactStatus::slide);
  }
  const double step = 0.5 * w.disks.mean_diameter();
  const double thickness = free_surface(w.disks, w.box, MeasureSettings{}).mean_height;
  double sum = 0;
  int n = 0;
  for (std::size_t c = 0; c < p.size(); ++c) {
    if (!crit[c]) continue;
    double r_c = thickness, nu_prev = 1.0;
    for (int k = 1; k * step <= thickness; ++k) {
      int active = 0, critical = 0;
      for (std::size_t q = 0; q < p.size(); ++q) {
        if (norm(p[q] - p[c]) >= k * step) continue;
        ++active;
        critical += crit[q];
      }
      const double nu = static_cast<double>(critical) / active;
      if (nu <= nu_crit) {
        r_c = (k - 1) * step + step * (nu_prev - nu_crit) / (nu_prev - nu);
        break;
      }
      nu_prev = nu;
    }
    sum += r_c;
    ++n;
  }
  return sum / n / w.disks.mean_diameter();
}

// A compact disk of critical contacts of radius R = 4 d̄ in the middle of the lattice. In the
// continuum limit (uniform contact density ρ), for c at distance ρ_c ≤ R from the centre,
// ν_c(r) = R²/r² as soon as the disk of radius r contains the cluster (r ≥ R + ρ_c), so the
// crossing ν_c = ν_crit is at r = R/√ν_crit = 14.1 d̄ for every c (> 2R ≥ R + ρ_c): r_c = R/√ν_crit.
// The lattice counts of ~100 critical and ~1200 active contacts deviate from πR²ρ and πr²ρ by
// a perimeter term of relative size ~1/(R√ρ) ≈ 2 %, which moves r_c by about that: tolerance 4 %.
// The cell-list code must equal the brute-force definition to rounding.
TEST(CorrelationLength, CompactClusterGivesItsRadiusOverRootNuCrit) {
  const Vec2 centre{0.5 * kSide * kD, 0.5 * kSide * kD};
  const double radius = 4 * kD;
  const World w = lattice_with_critical([&](Vec2 p) { return norm(p - centre) < radius; });
  const double nu_crit = MeasureSettings{}.nu_crit;
  const double expected = 4.0 / std::sqrt(nu_crit);
  const double disks = rc(w, CorrelationMethod::disks);
  EXPECT_NEAR(disks, expected, 0.04 * expected);
  EXPECT_NEAR(disks, brute_force_rc(w, nu_crit), 1e-9);
  // Cells: the cell holding c contains the whole cluster only if the tiling does not cut it, so
  // its ν is at most (all cluster contacts)/(cell contacts) and the crossing comes at the latest
  // at the equal-area radius R/√ν_crit (+ the same 4 %). At the earliest, the cell must hold
  // 1/ν_crit = 12.5 active contacts for c alone, i.e. an area 6.25 d̄² at 2 contacts per d̄²:
  // r ≥ 2.5/√π = 1.41 d̄, less a lattice-count margin: 1.2.
  const double cells = rc(w, CorrelationMethod::cells);
  EXPECT_LE(cells, 1.04 * expected);
  EXPECT_GE(cells, 1.2);
  // Clusters: the contacts within R share grains, one cluster, whose radius of gyration is that
  // of a uniform disk, R/√2 (lattice perimeter effects ~2 %: tolerance 4 %).
  EXPECT_NEAR(rc(w, CorrelationMethod::clusters), 4.0 / std::sqrt(2.0),
              0.04 * 4.0 / std::sqrt(2.0));
}

// Clusters of critical contacts along two separate rows: m equally spaced points of spacing d̄
// have a radius of gyration d̄ √((m² − 1)/12); the mean over contacts weighs each by its m.
TEST(CorrelationLength, ClusterRadiusOfGyrationOfChains) {
  World w = test::square_lattice(30, 3, kD, 0.0);
  test::add_lattice_contacts(w, 30, 3, 1e-6);
  int m1 = 0, m2 = 0;
  for (Contact& c : w.contacts) {
    const bool horizontal = c.b == c.a + 1;
    const bool first = horizontal && c.a < 10;                // row 0: 10 contacts
    const bool second = horizontal && c.a >= 60 && c.a < 64;  // row 2: 4 contacts
    if (first || second) c.status = ContactStatus::slide;
    m1 += first;
    m2 += second;
  }
  ASSERT_EQ(m1, 10);
  ASSERT_EQ(m2, 4);
  auto gyration = [](int m) { return std::sqrt((m * m - 1) / 12.0); };
  const double expected = (m1 * gyration(m1) + m2 * gyration(m2)) / (m1 + m2);
  EXPECT_NEAR(rc(w, CorrelationMethod::clusters), expected, 1e-9);
}

}  // namespace
}  // namespace unjam
