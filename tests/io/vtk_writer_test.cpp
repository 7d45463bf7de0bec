#include "vtk_writer.hpp"

#include <gtest/gtest.h>

#include "io_test_support.hpp"
#include "snapshot_hdf5.hpp"

namespace unjam {
namespace {

// Writes the ParaView snapshot (.vtm and its blocks), the HDF5 snapshot of the same World and a
// .pvd of three entries, then runs check_vtk.py: the XML parses (Python's ElementTree), the
// appended arrays decode (zlib) and hold the snapshot's values read by h5py, in the box frame or
// rotated by -theta_g in the lab frame.
int write_and_check(const test::ScratchDir& dir, const World& world, bool lab = false) {
  write_vtk_snapshot(dir / "pile_1.vtm", world, 2e-4, {lab});
  write_snapshot(dir / "pile_1.h5", world, 2e-4);
  const std::vector<PvdEntry> entries = {
      {0.0, "pile_0.vtm"}, {0.1, "pile_1.vtm"}, {22.5, "a&b.vtm"}};  // as check_vtk.py expects
  write_pvd(dir / "pile.pvd", entries);
  return test::run_python_check(
      "check_vtk.py", (dir / "pile_1.vtm").string() + " " + (dir / "pile.pvd").string() + " " +
                          (dir / "pile_1.h5").string() + (lab ? " lab" : " box"));
}

TEST(VtkWriter, BlocksAndPvdParseAndMatchTheSnapshot) {
  const test::ScratchDir dir("vtk");
  EXPECT_EQ(write_and_check(dir, test::make_test_world(71, 45, 64)), 0);  // 16 wall contacts
}

TEST(VtkWriter, LabFrameRotatesByMinusTheTilt) {
  const test::ScratchDir dir("vtk_lab");
  World world = test::make_test_world(73, 45, 64);
  world.tilt_deg = 17.5;
  EXPECT_EQ(write_and_check(dir, world, true), 0);
}

TEST(VtkWriter, WorldWithoutContactsIsValid) {
  const test::ScratchDir dir("vtk_empty");
  EXPECT_EQ(write_and_check(dir, test::make_test_world(72, 5, 0)), 0);
}

}  // namespace
}  // namespace unjam
