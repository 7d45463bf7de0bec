// unjam's header in the HDF5 user block (hdf5_header.hpp): every HDF5 file is checked from its
// plain bytes (length, CRC-32) before libhdf5 parses it, and a file without the header is
// refused with the command that converts it.
#include "hdf5_header.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "hdf5_rehash.hpp"
#include "io_test_support.hpp"
#include "problem_dump.hpp"
#include "snapshot_hdf5.hpp"

namespace unjam {
namespace {

constexpr double kH = 2e-4;
// Written by unjam before the header existed (the fuzz seed of that time).
const std::filesystem::path kLegacyPile =
    std::filesystem::path(UNJAM_IO_TEST_DIR) / "data" / "legacy_three_disks.h5";

// The IoError message of read_snapshot(path), "" if it reads.
std::string snapshot_error(const std::filesystem::path& path) {
  try {
    read_snapshot(path);
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

void expect_one_line_about(const std::string& message, const std::filesystem::path& path,
                           const std::string& what) {
  EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0U) << message;  // names the file first
  EXPECT_NE(message.find(what), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(message.find(" failed"), std::string::npos) << "libhdf5 parsed it: " << message;
}

struct SnapshotFile {
  test::ScratchDir dir;
  std::filesystem::path path;
  std::vector<std::uint8_t> bytes;
  explicit SnapshotFile(const std::string& name) : dir(name), path(dir / "s.h5") {
    write_snapshot(path, test::make_test_world(31, 30, 40), kH);
    bytes = read_file_bytes(path);
  }
  void write(const std::vector<std::uint8_t>& b) const { write_file_atomically(path, b); }
};

TEST(Hdf5Header, EveryFileStartsWithTheSealedHeader) {
  const SnapshotFile f("header_sealed");
  ASSERT_GT(f.bytes.size(), kHdf5HeaderSize);
  EXPECT_EQ(std::string(f.bytes.begin(), f.bytes.begin() + 16), "unjam hdf5 file\n");
  std::uint64_t length = 0;
  std::memcpy(&length, f.bytes.data() + 24, 8);
  EXPECT_EQ(length, f.bytes.size());
  EXPECT_EQ(std::memcmp(f.bytes.data() + kHdf5HeaderSize, "\x89HDF\r\n\x1a\n", 8), 0);
  EXPECT_EQ(inspect_hdf5_image(f.bytes, "s.h5").state, Hdf5HeaderState::valid);
  EXPECT_EQ(snapshot_error(f.path), "");
  const test::ScratchDir dir("header_problem");
  write_contact_problem(dir / "p.h5", test::make_test_problem(3, 6, 8));
  EXPECT_EQ(inspect_hdf5_image(read_file_bytes(dir / "p.h5"), "p.h5").state,
            Hdf5HeaderState::valid);
}

// A flipped bit anywhere (header fields, padding, superblock, metadata, data, last byte) is one
// line naming the file, before libhdf5 runs.
TEST(Hdf5Header, AFlippedBitAnywhereIsRefusedBeforeParsing) {
  const SnapshotFile f("header_flip");
  const std::size_t n = f.bytes.size();
  const std::pair<std::size_t, const char*> cases[] = {
      {3, "not an unjam HDF5 file"}, {16, "header version"},      {21, "header size"},
      {25, "the header says"},       {33, "checksum mismatch"},   {300, "header byte 300"},
      {512, "checksum mismatch"},    {1000, "checksum mismatch"}, {n / 2, "checksum mismatch"},
      {n - 1, "checksum mismatch"}};
  for (const auto& [at, what] : cases) {
    std::vector<std::uint8_t> b = f.bytes;
    b[at] ^= 0x10;
    f.write(b);
    expect_one_line_about(snapshot_error(f.path), f.path, what);
  }
}

TEST(Hdf5Header, TruncatedOrExtendedFilesAreRefused) {
  const SnapshotFile f("header_truncated");
  for (const std::size_t size : {f.bytes.size() - 1, std::size_t{1000}, std::size_t{511}}) {
    f.write(std::vector<std::uint8_t>(f.bytes.begin(), f.bytes.begin() + size));
    expect_one_line_about(snapshot_error(f.path), f.path, "truncated");
  }
  f.write(std::vector<std::uint8_t>(f.bytes.begin(), f.bytes.begin() + 10));
  expect_one_line_about(snapshot_error(f.path), f.path, "truncated");
  f.write(std::vector<std::uint8_t>{});
  expect_one_line_about(snapshot_error(f.path), f.path, "empty");
  std::vector<std::uint8_t> longer = f.bytes;
  longer.push_back(0);
  f.write(longer);
  expect_one_line_about(snapshot_error(f.path), f.path, "extended");
}

TEST(Hdf5Header, OtherFilesAreNotParsed) {
  const test::ScratchDir dir("header_other");
  write_file_atomically(dir / "t.h5", std::string_view("x, y, r\n0.1, 0.1, 0.01\n"));
  expect_one_line_about(snapshot_error(dir / "t.h5"), dir / "t.h5", "not an unjam HDF5 file");
  // The contact-problem reader goes through the same gate.
  try {
    read_contact_problem(dir / "t.h5");
    ADD_FAILURE() << "read a text file";
  } catch (const IoError& e) {
    expect_one_line_about(e.what(), dir / "t.h5", "not an unjam HDF5 file");
  }
}

// A file of an older unjam is refused with the command that converts it; the conversion
// validates it and gives the bytes the writer gives today.
TEST(Hdf5Header, ALegacyFileIsRefusedUntilRehashed) {
  const test::ScratchDir dir("header_legacy");
  const std::filesystem::path pile = dir / "pile.h5";
  std::filesystem::copy_file(kLegacyPile, pile);
  expect_one_line_about(snapshot_error(pile), pile, "unjam convert --rehash " + pile.string());
  EXPECT_EQ(rehash_hdf5_file(pile), RehashOutcome::rehashed);
  const Snapshot s = read_snapshot(pile);
  EXPECT_EQ(s.world.disks.size(), 3U);
  write_snapshot(dir / "fresh.h5", s.world, s.h, s.run_state);
  EXPECT_EQ(read_file_bytes(pile), read_file_bytes(dir / "fresh.h5"));
  EXPECT_EQ(rehash_hdf5_file(pile), RehashOutcome::already_valid);
}

// The body of today's file without the header is a legacy file (HDF5 finds the superblock at 0).
std::vector<std::uint8_t> without_header(const std::vector<std::uint8_t>& bytes) {
  return {bytes.begin() + kHdf5HeaderSize, bytes.end()};
}

TEST(Hdf5Header, RehashRefusesCorruptedFilesAndLeavesThemUnchanged) {
  const SnapshotFile f("header_rehash_bad");
  // A legacy file whose data fail their dataset checksum: not blessed.
  const World world = test::make_test_world(31, 30, 40);
  std::vector<std::uint8_t> legacy = without_header(f.bytes);
  f.write(legacy);
  EXPECT_EQ(rehash_hdf5_file(f.path), RehashOutcome::rehashed);  // the intact one converts
  const std::vector<std::uint8_t> rehashed = read_file_bytes(f.path);
  EXPECT_EQ(rehashed, f.bytes);
  // Flip a byte of the last disk array's values (the dataset checksums catch it).
  std::vector<std::uint8_t> bad = legacy;
  const double x0 = world.disks.x[0];
  const auto* x0_bytes = reinterpret_cast<const std::uint8_t*>(&x0);
  const auto at = std::search(bad.begin(), bad.end(), x0_bytes, x0_bytes + 8);
  ASSERT_NE(at, bad.end());
  at[0] ^= 0x01;
  f.write(bad);
  EXPECT_THROW(rehash_hdf5_file(f.path), IoError);
  EXPECT_EQ(read_file_bytes(f.path), bad);
  // A file with a header that does not match is never re-blessed.
  std::vector<std::uint8_t> flipped = f.bytes;
  flipped.back() ^= 0x01;
  f.write(flipped);
  try {
    rehash_hdf5_file(f.path);
    ADD_FAILURE() << "rehashed a corrupted file";
  } catch (const IoError& e) {
    expect_one_line_about(e.what(), f.path, "checksum mismatch");
  }
  EXPECT_EQ(read_file_bytes(f.path), flipped);
}

TEST(Hdf5Header, ALegacyContactProblemRehashes) {
  const test::ScratchDir dir("header_problem_legacy");
  const ContactProblem p = test::make_test_problem(5, 7, 9);
  write_contact_problem(dir / "p.h5", p);
  const std::vector<std::uint8_t> sealed = read_file_bytes(dir / "p.h5");
  write_file_atomically(dir / "p.h5", without_header(sealed));
  EXPECT_THROW(read_contact_problem(dir / "p.h5"), IoError);
  EXPECT_EQ(rehash_hdf5_file(dir / "p.h5"), RehashOutcome::rehashed);
  EXPECT_EQ(read_file_bytes(dir / "p.h5"), sealed);
  EXPECT_EQ(test::hash_problem(read_contact_problem(dir / "p.h5")), test::hash_problem(p));
}

}  // namespace
}  // namespace unjam
