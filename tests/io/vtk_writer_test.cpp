#include "vtk_writer.hpp"

#include <gtest/gtest.h>

#include "io_test_support.hpp"
#include "snapshot_hdf5.hpp"

namespace unjam {
namespace {

// The .vtp and .pvd parse as XML (Python's ElementTree) and hold the expected arrays with the
// expected lengths and values: those of the HDF5 snapshot of the same World (check_vtk.py).
TEST(VtkWriter, VtpAndPvdParseAndMatchTheSnapshot) {
  const test::ScratchDir dir("vtk");
  const World world = test::make_test_world(71, 45, 64);  // 16 of the contacts with walls
  write_vtp(dir / "pile_1.vtp", world, 2e-4);
  write_snapshot(dir / "pile_1.h5", world, 2e-4);
  const std::vector<PvdEntry> entries = {
      {0.0, "pile_0.vtp"}, {0.1, "pile_1.vtp"}, {22.5, "a&b.vtp"}};
  write_pvd(dir / "pile.pvd", entries);
  const std::string args = (dir / "pile_1.vtp").string() + " " + (dir / "pile.pvd").string() + " " +
                           (dir / "pile_1.h5").string();
  EXPECT_EQ(test::run_python_check("check_vtk.py", args), 0);
}

TEST(VtkWriter, WorldWithoutContactsIsValid) {
  const test::ScratchDir dir("vtk_empty");
  const World world = test::make_test_world(72, 5, 0);
  write_vtp(dir / "pile_1.vtp", world, 2e-4);
  write_snapshot(dir / "pile_1.h5", world, 2e-4);
  write_pvd(dir / "pile.pvd",
            std::vector<PvdEntry>{{0.0, "pile_0.vtp"}, {0.1, "pile_1.vtp"}, {22.5, "a&b.vtp"}});
  const std::string args = (dir / "pile_1.vtp").string() + " " + (dir / "pile.pvd").string() + " " +
                           (dir / "pile_1.h5").string();
  EXPECT_EQ(test::run_python_check("check_vtk.py", args), 0);
}

}  // namespace
}  // namespace unjam
