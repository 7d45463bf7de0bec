// Writes the seed corpus of the HDF5 targets from pile files (read as `unjam convert --rehash`
// reads them, so files of any unjam version serve):
//   fuzz_seeds OUT_DIR PILE.h5...
// OUT_DIR/snapshot/<pile>: the pile as a script (hdf5_script.hpp); OUT_DIR/problem_dump/<pile>:
// a contact problem of its disks and contacts as a script; OUT_DIR/hdf5_header/<pile>.*: the
// sealed snapshot and problem files, the file without its header, a truncated one.
#include <cstdio>
#include <filesystem>
#include <string>

#include "atomic_file.hpp"
#include "contact_table_hdf5.hpp"
#include "disk_arrays.hpp"
#include "hdf5_header.hpp"
#include "hdf5_script.hpp"
#include "problem_dump.hpp"
#include "snapshot_hdf5.hpp"
#include "world.hpp"

namespace {

using unjam::fuzz::ScriptWriter;
namespace fs = std::filesystem;

template <typename T, typename F>
std::vector<T> column(const std::vector<unjam::Contact>& contacts, F field) {
  std::vector<T> out;
  for (const unjam::Contact& c : contacts) out.push_back(static_cast<T>(c.*field));
  return out;
}

void contact_table(ScriptWriter& s, const std::vector<unjam::Contact>& c) {
  using unjam::Contact;
  for (const auto& [name, field] : unjam::kBodyColumns)
    s.dataset(std::string("contacts/") + name, column<std::int32_t>(c, field));
  for (const auto& [name, field] : unjam::kDoubleColumns)
    s.dataset(std::string("contacts/") + name, column<double>(c, field));
  for (const auto& [name, field] : unjam::kSlipColumns)
    s.dataset(std::string("contacts/") + name, column<double>(c, field));
  s.dataset("contacts/status", column<std::uint8_t>(c, &Contact::status));
}

std::vector<std::uint8_t> snapshot_script(const unjam::Snapshot& snap) {
  const unjam::World& w = snap.world;
  ScriptWriter s;
  s.attribute("format", std::string("unjam-snapshot"));
  s.attribute("version", std::int64_t{1});
  s.attribute("h", snap.h);
  s.attribute("box_length", w.box.length);
  s.attribute("gravity", w.gravity);
  s.attribute("tilt_deg", w.tilt_deg);
  s.attribute("step", static_cast<std::int64_t>(w.step));
  s.attribute("time", w.time);
  for (const auto& [name, array] : unjam::kDiskArrays)
    s.dataset(std::string("disks/") + name, w.disks.*array);
  contact_table(s, w.contacts);
  if (!snap.run_state.empty()) s.dataset("run/state", snap.run_state);
  return s.bytes();
}

unjam::ContactProblem problem_of(const unjam::Snapshot& snap) {
  unjam::ContactProblem p;
  p.h = snap.h;
  p.overlap_recovery = 0.5;
  const unjam::Disks& d = snap.world.disks;
  for (std::size_t i = 0; i < d.size(); ++i)
    p.bodies.push_back({d.vx[i], d.vy[i], d.w[i], d.inv_m[i]});
  for (int wall = 0; wall < 3; ++wall) p.bodies.push_back({0, 0, 0, 0});
  p.contacts = snap.world.contacts;
  return p;
}

std::vector<std::uint8_t> problem_script(const unjam::ContactProblem& p) {
  ScriptWriter s;
  s.attribute("format", std::string("unjam-contact-problem"));
  s.attribute("version", std::int64_t{1});
  s.attribute("h", p.h);
  s.attribute("overlap_recovery", p.overlap_recovery);
  const std::pair<const char*, double unjam::BodyVelocity::*> columns[] = {
      {"vx", &unjam::BodyVelocity::vx},
      {"vy", &unjam::BodyVelocity::vy},
      {"w", &unjam::BodyVelocity::w},
      {"inv_m", &unjam::BodyVelocity::inv_m}};
  for (const auto& [name, field] : columns) {
    std::vector<double> v;
    for (const auto& b : p.bodies) v.push_back(b.*field);
    s.dataset(std::string("bodies/") + name, v);
  }
  contact_table(s, p.contacts);
  return s.bytes();
}

// The script must give back what it was made from: the harness's writer and the seeds agree.
void check_round_trip(const fs::path& dir, const unjam::Snapshot& snap,
                      const unjam::ContactProblem& problem) {
  unjam::write_file_atomically(dir / "check.h5", unjam::fuzz::build_hdf5(snapshot_script(snap)));
  if (unjam::state_hash(unjam::read_snapshot(dir / "check.h5").world) !=
      unjam::state_hash(snap.world))
    throw unjam::IoError("the snapshot script does not give back its world");
  unjam::write_file_atomically(dir / "check.h5", unjam::fuzz::build_hdf5(problem_script(problem)));
  const unjam::ContactProblem back = unjam::read_contact_problem(dir / "check.h5");
  if (back.bodies.size() != problem.bodies.size() ||
      back.contacts.size() != problem.contacts.size() || back.h != problem.h)
    throw unjam::IoError("the contact-problem script does not give back its problem");
  fs::remove(dir / "check.h5");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: fuzz_seeds OUT_DIR PILE.h5...\n");
    return 2;
  }
  const fs::path out = argv[1];
  for (const char* target : {"snapshot", "problem_dump", "hdf5_header"})
    fs::create_directories(out / target);
  for (int i = 2; i < argc; ++i) {
    const fs::path pile = argv[i];
    const std::string stem = pile.stem().string();
    const unjam::Snapshot snap = unjam::read_snapshot(pile, unjam::Hdf5Open::accept_legacy);
    const unjam::ContactProblem problem = problem_of(snap);
    check_round_trip(out, snap, problem);
    unjam::write_file_atomically(out / "snapshot" / stem, snapshot_script(snap));
    unjam::write_file_atomically(out / "problem_dump" / stem, problem_script(problem));
    const fs::path header = out / "hdf5_header";
    unjam::write_snapshot(header / (stem + ".h5"), snap.world, snap.h, snap.run_state);
    unjam::write_contact_problem(header / (stem + ".problem.h5"), problem);
    const std::vector<std::uint8_t> sealed = unjam::read_file_bytes(header / (stem + ".h5"));
    unjam::write_file_atomically(
        header / (stem + ".legacy.h5"),
        std::vector<std::uint8_t>(sealed.begin() + unjam::kHdf5HeaderSize, sealed.end()));
    unjam::write_file_atomically(header / (stem + ".truncated.h5"),
                                 std::vector<std::uint8_t>(sealed.begin(), sealed.end() - 7));
    std::printf("%s: seeds written\n", pile.string().c_str());
  }
  return 0;
}
