#include "vtk_writer.hpp"

#include <gtest/gtest.h>

#include "io_test_support.hpp"
#include "snapshot_hdf5.hpp"

namespace unjam {
namespace {

// Writes the .vtp, the snapshot of the same World and a .pvd of three entries, then runs
// check_vtk.py: the files parse as XML (Python's ElementTree) and hold the expected arrays with
// the expected lengths and values, those of the snapshot read by h5py.
int write_and_check(const test::ScratchDir& dir, const World& world) {
  write_vtp(dir / "pile_1.vtp", world, 2e-4);
  write_snapshot(dir / "pile_1.h5", world, 2e-4);
  const std::vector<PvdEntry> entries = {
      {0.0, "pile_0.vtp"}, {0.1, "pile_1.vtp"}, {22.5, "a&b.vtp"}};  // as check_vtk.py expects
  write_pvd(dir / "pile.pvd", entries);
  return test::run_python_check("check_vtk.py", (dir / "pile_1.vtp").string() + " " +
                                                    (dir / "pile.pvd").string() + " " +
                                                    (dir / "pile_1.h5").string());
}

TEST(VtkWriter, VtpAndPvdParseAndMatchTheSnapshot) {
  const test::ScratchDir dir("vtk");
  EXPECT_EQ(write_and_check(dir, test::make_test_world(71, 45, 64)), 0);  // 16 wall contacts
}

TEST(VtkWriter, WorldWithoutContactsIsValid) {
  const test::ScratchDir dir("vtk_empty");
  EXPECT_EQ(write_and_check(dir, test::make_test_world(72, 5, 0)), 0);
}

}  // namespace
}  // namespace unjam
