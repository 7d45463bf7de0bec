#include "series_writer.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "atomic_file.hpp"
#include "io_test_support.hpp"

namespace unjam {
namespace {

const std::vector<std::string> kColumns = {"step", "theta_deg", "nu"};

std::vector<double> row(int k) {
  return {static_cast<double>(k), 0.001 * k, std::sqrt(2.0) / (k + 1)};
}

std::string file_text(const std::filesystem::path& p) {
  const std::vector<std::uint8_t> b = read_file_bytes(p);
  return std::string(b.begin(), b.end());
}

// The values read back by the C library's strtod (an independent parser) have the same bits.
TEST(SeriesWriter, HeaderThenRowsThatReadBackBitExactly) {
  const test::ScratchDir dir("series_exact");
  const std::vector<std::vector<double>> rows = {
      {0.0, 0.1, -0.0},
      {1e-300, std::numeric_limits<double>::denorm_min(), 1.0 / 3.0},
      {123456789012.0, -2.5e-7, std::numeric_limits<double>::max()}};
  SeriesWriter w = SeriesWriter::create(dir / "s.csv", kColumns);
  for (const auto& r : rows) w.write_row(r);
  std::istringstream in(file_text(dir / "s.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "step,theta_deg,nu");
  for (const auto& r : rows) {
    ASSERT_TRUE(std::getline(in, line));
    std::istringstream cells(line);
    std::string cell;
    for (double want : r) {
      ASSERT_TRUE(std::getline(cells, cell, ','));
      const double got = std::strtod(cell.c_str(), nullptr);
      EXPECT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(want)) << cell;
    }
  }
  EXPECT_FALSE(std::getline(in, line));
}

// Each row is flushed: the file on disk has byte_length() bytes after every row.
TEST(SeriesWriter, ByteLengthIsTheFileSizeAfterEveryRow) {
  const test::ScratchDir dir("series_length");
  SeriesWriter w = SeriesWriter::create(dir / "s.csv", kColumns);
  for (int k = 0; k < 5; ++k) {
    w.write_row(row(k));
    EXPECT_EQ(w.byte_length(), std::filesystem::file_size(dir / "s.csv"));
  }
  w.sync();
  EXPECT_EQ(w.byte_length(), std::filesystem::file_size(dir / "s.csv"));
}

// A run interrupted after row 6 with its checkpoint taken after row 4 resumes from there; the
// file ends byte-identical to the uninterrupted one.
TEST(SeriesWriter, ResumeTruncatesAndContinuesByteIdentically) {
  const test::ScratchDir dir("series_resume");
  {
    SeriesWriter w = SeriesWriter::create(dir / "full.csv", kColumns);
    for (int k = 0; k < 10; ++k) w.write_row(row(k));
  }
  std::uint64_t at_checkpoint = 0;
  {
    SeriesWriter w = SeriesWriter::create(dir / "cut.csv", kColumns);
    for (int k = 0; k < 5; ++k) w.write_row(row(k));
    at_checkpoint = w.byte_length();
    for (int k = 5; k < 7; ++k) w.write_row(row(k));  // lost with the crash
  }
  SeriesWriter w = SeriesWriter::resume(dir / "cut.csv", kColumns, at_checkpoint);
  EXPECT_EQ(w.byte_length(), at_checkpoint);
  for (int k = 5; k < 10; ++k) w.write_row(row(k));
  EXPECT_EQ(file_text(dir / "cut.csv"), file_text(dir / "full.csv"));
}

TEST(SeriesWriter, ResumeRejectsAMidRowLengthOrAnotherHeader) {
  const test::ScratchDir dir("series_reject");
  std::uint64_t length = 0;
  {
    SeriesWriter w = SeriesWriter::create(dir / "s.csv", kColumns);
    w.write_row(row(1));
    length = w.byte_length();
  }
  EXPECT_THROW(SeriesWriter::resume(dir / "s.csv", kColumns, length - 1), IoError);
  EXPECT_THROW(SeriesWriter::resume(dir / "s.csv", kColumns, length + 1), IoError);
  EXPECT_THROW(SeriesWriter::resume(dir / "s.csv", {"step", "nu"}, length), IoError);
  EXPECT_THROW(SeriesWriter::resume(dir / "absent.csv", kColumns, length), IoError);
  EXPECT_EQ(std::filesystem::file_size(dir / "s.csv"), length);  // untouched by the failures
}

TEST(SeriesWriter, RejectsBadColumnsAndRowsOfTheWrongWidth) {
  const test::ScratchDir dir("series_bad");
  EXPECT_THROW(SeriesWriter::create(dir / "a.csv", {"a,b"}), std::invalid_argument);
  SeriesWriter w = SeriesWriter::create(dir / "b.csv", kColumns);
  EXPECT_THROW(w.write_row(std::vector<double>{1.0, 2.0}), std::invalid_argument);
}

}  // namespace
}  // namespace unjam
