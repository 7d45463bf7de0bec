#include "byte_stream.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <limits>

#include "contact.hpp"

namespace unjam {
namespace {

// The layout is fixed by the format, not by the host: least significant byte first.
TEST(ByteStream, IntegersAreLittleEndian) {
  ByteWriter w;
  w.put<std::uint32_t>(0x01020304u);
  w.put<std::int16_t>(-2);
  EXPECT_EQ(w.bytes(), (std::vector<std::uint8_t>{0x04, 0x03, 0x02, 0x01, 0xFE, 0xFF}));
}

// 1.0 is 0x3FF0000000000000 in IEEE-754 binary64.
TEST(ByteStream, DoubleIsItsIeeeBitsLittleEndian) {
  ByteWriter w;
  w.put(1.0);
  EXPECT_EQ(w.bytes(), (std::vector<std::uint8_t>{0, 0, 0, 0, 0, 0, 0xF0, 0x3F}));
}

TEST(ByteStream, ValuesRoundTripBitExactly) {
  const double awkward[] = {0.1, -0.0, std::numeric_limits<double>::denorm_min(),
                            std::numeric_limits<double>::infinity(),
                            std::bit_cast<double>(0x7FF8DEADBEEF0001ULL)};  // NaN with payload
  ByteWriter w;
  for (double v : awkward) w.put(v);
  w.put<std::int64_t>(-123456789012345LL);
  w.put(ContactStatus::slide);
  w.put(true);
  w.put_vector(std::vector<std::int32_t>{-1, 0, 7});
  w.put_string("θ_g = 0.5°");
  w.put_vector(std::vector<double>{});

  ByteReader r(w.bytes());
  for (double v : awkward)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(r.get<double>()), std::bit_cast<std::uint64_t>(v));
  EXPECT_EQ(r.get<std::int64_t>(), -123456789012345LL);
  EXPECT_EQ(r.get<ContactStatus>(), ContactStatus::slide);
  EXPECT_TRUE(r.get<bool>());
  EXPECT_EQ(r.get_vector<std::int32_t>(), (std::vector<std::int32_t>{-1, 0, 7}));
  EXPECT_EQ(r.get_string(), "θ_g = 0.5°");
  EXPECT_TRUE(r.get_vector<double>().empty());
  EXPECT_TRUE(r.at_end());
}

TEST(ByteStream, ReadingPastTheEndThrows) {
  ByteWriter w;
  w.put<std::uint16_t>(7);
  ByteReader r(w.bytes());
  EXPECT_THROW(r.get<std::uint32_t>(), ByteStreamError);
}

// A corrupt length prefix must be rejected before it allocates.
TEST(ByteStream, ImpossibleVectorLengthThrows) {
  ByteWriter w;
  w.put<std::uint64_t>(1ULL << 60);
  w.put(1.0);
  ByteReader r(w.bytes());
  EXPECT_THROW(r.get_vector<double>(), ByteStreamError);
}

}  // namespace
}  // namespace unjam
