#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "moreau_jean.hpp"
#include "scenes.hpp"

namespace unjam {
namespace {

// 100 disks dropped from a lattice, 400 steps: the fall, the impacts and the first settling, with
// hundreds of sweeps per step, many contacts appearing and vanishing, all three statuses.
constexpr int kSteps = 400;

World initial() {
  return test::lattice_pile(100, 10, 3);
}

StepSettings settings(bool shuffle, std::uint64_t seed) {
  StepSettings s = test::paper_settings(0.5 * test::kDMin, 0.5);
  s.solver.shuffle = shuffle;
  s.solver.shuffle_seed = seed;
  return s;
}

std::uint64_t run(World w, const StepSettings& s, int steps) {
  MoreauJean mj;
  for (int k = 0; k < steps; ++k) mj.step(w, s);
  return state_hash(w);
}

// Regression guard of bit-exactness, not a physical expectation: these values are the hashes
// this code produced when the test was written (x86-64, gcc, -O2 -ffp-contract=off). They change
// when anything changes the floating-point operations of a step (their order included). A
// change that does so on purpose (e.g. a reordered sweep) must update them in the same commit
// and say why; an unexpected change means results are no longer reproducible across builds.
//   kGoldenHash: the default settings (the accelerated method, a check after 5 sweeps and then
// every 10, backward sweeps, overlap recovery 0.01 beyond a slop of 1e-4 d̄). It changed when
// these became the defaults (issue 8): 0xee1660f53e781668 without the check after 5 sweeps
// (first_check; the steps it finds converged end 5 sweeps earlier), 0x2ce3bb4d05d314e1 with
// the adaptive check cadence (dropped: it kept deep piles vibrating at rest),
// 0x6f4758f83f9eadbd with adaptive and the plain sweeps, 0x53bd626e161a54b9 before that
// without the slop.
//   kGoldenHashReference: the engine before the adaptive cadence (a check every 10 sweeps,
// forward sweeps, overlaps kept), selectable as the reference; unchanged since it was written.
constexpr std::uint64_t kGoldenHash = 0xd6b3f5609dc8695a;
constexpr std::uint64_t kGoldenHashReference = 0x927d48ecc7456096;

TEST(Determinism, GoldenHash) {
  const std::uint64_t h = run(initial(), settings(false, 0), kSteps);
  EXPECT_EQ(h, kGoldenHash) << std::hex << "0x" << h;
}

TEST(Determinism, GoldenHashReferenceSettings) {
  StepSettings s = settings(false, 0);
  s.solver.method = SolverMethod::nlgs;
  s.solver.cadence = CheckCadence::fixed;
  s.solver.first_check = 0;
  s.solver.order = SweepOrder::forward;
  s.law.overlap_recovery = 0.0;
  const std::uint64_t h = run(initial(), s, kSteps);
  EXPECT_EQ(h, kGoldenHashReference) << std::hex << "0x" << h;
}

// The same configuration run twice, by two MoreauJean objects, gives the same bits.
TEST(Determinism, SameConfigurationSameHash) {
  EXPECT_EQ(run(initial(), settings(false, 0), kSteps), run(initial(), settings(false, 0), kSteps));
}

// The World (disks, contacts with their warm-start impulses, step, time) is the whole state:
// a copy saved mid-run and continued by a fresh MoreauJean equals the straight run after every
// step, bit for bit.
TEST(Determinism, SavedStateContinuesBitForBit) {
  const StepSettings s = settings(false, 0);
  World straight = initial();
  MoreauJean mj;
  for (int k = 0; k < kSteps / 2; ++k) mj.step(straight, s);
  World saved = straight;
  MoreauJean resumed;
  for (int k = kSteps / 2; k < kSteps; ++k) {
    mj.step(straight, s);
    resumed.step(saved, s);
    ASSERT_EQ(state_hash(saved), state_hash(straight)) << "step " << k;
  }
  EXPECT_FALSE(saved.contacts.empty());
}

// The seeded shuffle: the same seed twice gives the same bits; a different seed, or no
// shuffle, gives a different trajectory (Gauss–Seidel results depend on the sweep order).
TEST(Determinism, SeededShuffleIsReproducible) {
  const std::uint64_t a = run(initial(), settings(true, 7), kSteps);
  EXPECT_EQ(a, run(initial(), settings(true, 7), kSteps));
  EXPECT_NE(a, run(initial(), settings(false, 7), kSteps));
  EXPECT_NE(a, run(initial(), settings(true, 8), kSteps));
}

}  // namespace
}  // namespace unjam
