#include "snapshot_hdf5.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

#include "atomic_file.hpp"
#include "io_test_support.hpp"
#include "problem_dump.hpp"

namespace unjam {
namespace {

constexpr double kH = 2e-4;

TEST(SnapshotHdf5, RoundTripIsBitExact) {
  const test::ScratchDir dir("snapshot_round_trip");
  const World world = test::make_test_world(11, 60, 90);
  write_snapshot(dir / "s.h5", world, kH);
  const Snapshot back = read_snapshot(dir / "s.h5");
  EXPECT_EQ(test::hash_world(back.world), test::hash_world(world));
  EXPECT_EQ(state_hash(back.world), state_hash(world));  // the hash the run layer checks
  EXPECT_EQ(back.h, kH);
  EXPECT_EQ(back.world.contacts.size(), world.contacts.size());
}

TEST(SnapshotHdf5, EmptyContactListRoundTrips) {
  const test::ScratchDir dir("snapshot_empty");
  const World world = test::make_test_world(12, 7, 0);
  write_snapshot(dir / "s.h5", world, kH);
  EXPECT_EQ(test::hash_world(read_snapshot(dir / "s.h5").world), test::hash_world(world));
}

// HDF5 stores object times unless told not to; they would make a resumed run's snapshots differ
// from an uninterrupted run's. Two writes of the same World a second apart (HDF5 times have a
// resolution of one second) must give the same bytes.
TEST(SnapshotHdf5, SameWorldGivesSameBytes) {
  const test::ScratchDir dir("snapshot_bytes");
  const World world = test::make_test_world(13, 20, 30);
  write_snapshot(dir / "a.h5", world, kH);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  write_snapshot(dir / "b.h5", world, kH);
  EXPECT_EQ(read_file_bytes(dir / "a.h5"), read_file_bytes(dir / "b.h5"));
}

// h5py, the analysis tool, reads the layout; N = rn/h and T = rt/h exactly and |T|/(μN) = 1 on
// sliding contacts (see check_snapshot.py).
TEST(SnapshotHdf5, ReadableByH5pyWithTheDerivedForces) {
  const test::ScratchDir dir("snapshot_h5py");
  const World world = test::make_test_world(14, 40, 64);
  write_snapshot(dir / "s.h5", world, kH);
  const std::string args =
      (dir / "s.h5").string() + " 40 " + std::to_string(world.contacts.size()) + " 0.0002";
  EXPECT_EQ(test::run_python_check("check_snapshot.py", args), 0);
}

TEST(SnapshotHdf5, RejectsOtherFilesAndBadTimeStep) {
  const test::ScratchDir dir("snapshot_reject");
  write_contact_problem(dir / "p.h5", test::make_test_problem(1, 5, 5));
  EXPECT_THROW(read_snapshot(dir / "p.h5"), IoError);
  EXPECT_THROW(read_snapshot(dir / "absent.h5"), IoError);
  EXPECT_THROW(write_snapshot(dir / "s.h5", test::make_test_world(1, 3, 0), 0.0),
               std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "s.h5"));
}

}  // namespace
}  // namespace unjam
