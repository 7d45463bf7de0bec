#include "problem_dump.hpp"

#include <gtest/gtest.h>

#include "atomic_file.hpp"
#include "io_test_support.hpp"
#include "moreau_jean.hpp"
#include "nlgs.hpp"
#include "snapshot_hdf5.hpp"

namespace unjam {
namespace {

TEST(ProblemDump, RoundTripIsBitExact) {
  const test::ScratchDir dir("problem_round_trip");
  const ContactProblem p = test::make_test_problem(21, 50, 120);
  write_contact_problem(dir / "p.h5", p);
  const ContactProblem back = read_contact_problem(dir / "p.h5");
  EXPECT_EQ(test::hash_problem(back), test::hash_problem(p));
  EXPECT_EQ(back.bodies.size(), p.bodies.size());
}

// The point of a dump: the reloaded problem of a real step solves to the same impulses and
// velocities, bit for bit, as the problem captured in memory.
TEST(ProblemDump, ReplayedStepSolvesIdentically) {
  const test::ScratchDir dir("problem_replay");
  World world = test::make_test_world(22, 40, 0);  // lattice with gaps: the disks fall and touch
  for (double& v : world.disks.vy) v = -0.5;
  StepSettings settings;
  settings.detection.alert = 0.1 * world.disks.min_radius();
  MoreauJean engine;
  for (int k = 0; k < 20; ++k) engine.step(world, settings);
  engine.capture_next_problem();
  engine.step(world, settings);
  ASSERT_TRUE(engine.captured_problem().has_value());
  ContactProblem in_memory = *engine.captured_problem();
  ASSERT_GT(in_memory.contacts.size(), 10u);
  write_contact_problem(dir / "p.h5", in_memory);
  ContactProblem replayed = read_contact_problem(dir / "p.h5");
  SolverSettings solver = settings.solver;
  solve_contacts(in_memory, solver);
  solve_contacts(replayed, solver);
  EXPECT_EQ(test::hash_problem(replayed), test::hash_problem(in_memory));
}

TEST(ProblemDump, ReadingASnapshotOrAMissingFileThrows) {
  const test::ScratchDir dir("problem_reject");
  write_snapshot(dir / "s.h5", test::make_test_world(23, 5, 5), 2e-4);
  EXPECT_THROW(read_contact_problem(dir / "s.h5"), IoError);
  EXPECT_THROW(read_contact_problem(dir / "absent.h5"), IoError);
}

}  // namespace
}  // namespace unjam
