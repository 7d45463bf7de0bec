#include "checkpoint.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "atomic_file.hpp"
#include "io_test_support.hpp"
#include "moreau_jean.hpp"

namespace unjam {
namespace {

namespace fs = std::filesystem;

const std::vector<std::uint8_t> kRunState = {1, 2, 3, 0, 255, 42};

void write_bytes(const fs::path& p, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

void flip_byte(const fs::path& p, std::size_t offset) {
  std::vector<std::uint8_t> bytes = read_file_bytes(p);
  bytes.at(offset) ^= 0x10;
  write_bytes(p, bytes);
}

TEST(Checkpoint, RoundTripIsBitExact) {
  const test::ScratchDir dir("ckpt_round_trip");
  const World world = test::make_test_world(31, 80, 150);
  EXPECT_FALSE(has_checkpoint(dir.path()));
  const SavedCheckpoint saved = save_checkpoint(dir.path(), world, kRunState);
  EXPECT_EQ(saved.generation, 0);
  EXPECT_EQ(saved.sequence, 1u);
  EXPECT_TRUE(has_checkpoint(dir.path()));
  const LoadedCheckpoint back = load_checkpoint(dir.path());
  EXPECT_EQ(test::hash_world(back.world), test::hash_world(world));
  EXPECT_EQ(state_hash(back.world), state_hash(world));  // the hash the run layer checks
  EXPECT_EQ(back.run_state, kRunState);
  EXPECT_EQ(back.generation, 0);
  EXPECT_EQ(back.sequence, 1u);
  EXPECT_TRUE(back.warning.empty()) << back.warning;
}

// Each save replaces the older generation; the newest is loaded.
TEST(Checkpoint, GenerationsAlternateAndTheNewestIsLoaded) {
  const test::ScratchDir dir("ckpt_alternate");
  for (int k = 0; k < 3; ++k) {
    const SavedCheckpoint s = save_checkpoint(dir.path(), test::make_test_world(40 + k, 10, 12),
                                              {static_cast<std::uint8_t>(k)});
    EXPECT_EQ(s.generation, k % 2);
    EXPECT_EQ(s.sequence, static_cast<std::uint64_t>(k + 1));
  }
  const LoadedCheckpoint back = load_checkpoint(dir.path());
  EXPECT_EQ(test::hash_world(back.world), test::hash_world(test::make_test_world(42, 10, 12)));
  EXPECT_EQ(back.run_state, std::vector<std::uint8_t>{2});
  EXPECT_EQ(back.generation, 0);
}

class CheckpointFallback : public ::testing::Test {
 protected:
  CheckpointFallback() : dir_("ckpt_fallback") {
    save_checkpoint(dir_.path(), older_, {1});
    save_checkpoint(dir_.path(), newer_, {2});
  }
  void expect_older_with_warning(const std::string& reason) {
    const LoadedCheckpoint back = load_checkpoint(dir_.path());
    EXPECT_EQ(test::hash_world(back.world), test::hash_world(older_));
    EXPECT_EQ(back.run_state, std::vector<std::uint8_t>{1});
    EXPECT_EQ(back.generation, 0);
    EXPECT_NE(back.warning.find("checkpoint.1"), std::string::npos) << back.warning;
    EXPECT_NE(back.warning.find(reason), std::string::npos) << back.warning;
  }
  fs::path newest() const { return checkpoint_path(dir_.path(), 1); }

  test::ScratchDir dir_;
  World older_ = test::make_test_world(51, 30, 40);
  World newer_ = test::make_test_world(52, 30, 40);
};

TEST_F(CheckpointFallback, TruncatedNewestFallsBackToOlder) {
  std::vector<std::uint8_t> bytes = read_file_bytes(newest());
  bytes.resize(bytes.size() - 100);
  write_bytes(newest(), bytes);
  expect_older_with_warning("truncated");
}

TEST_F(CheckpointFallback, HeaderOnlyNewestFallsBackToOlder) {
  std::vector<std::uint8_t> bytes = read_file_bytes(newest());
  bytes.resize(20);
  write_bytes(newest(), bytes);
  expect_older_with_warning("truncated");
}

TEST_F(CheckpointFallback, CorruptPayloadByteIsCaughtByTheChecksum) {
  flip_byte(newest(), fs::file_size(newest()) / 2);
  expect_older_with_warning("checksum");
}

// The checksum covers the header too: a flipped sequence number is caught.
TEST_F(CheckpointFallback, CorruptHeaderByteIsCaughtByTheChecksum) {
  flip_byte(newest(), 17);
  expect_older_with_warning("checksum");
}

// After a fallback the next save overwrites the unusable generation, keeping the usable one.
TEST_F(CheckpointFallback, NextSaveReplacesTheUnusableGeneration) {
  flip_byte(newest(), 100);
  const SavedCheckpoint s = save_checkpoint(dir_.path(), newer_, {3});
  EXPECT_EQ(s.generation, 1);
  EXPECT_EQ(s.sequence, 2u);
  const LoadedCheckpoint back = load_checkpoint(dir_.path());
  EXPECT_EQ(back.run_state, std::vector<std::uint8_t>{3});
  EXPECT_TRUE(back.warning.empty()) << back.warning;
}

TEST_F(CheckpointFallback, BothUnusableThrows) {
  flip_byte(newest(), 100);
  flip_byte(checkpoint_path(dir_.path(), 0), 100);
  EXPECT_THROW(load_checkpoint(dir_.path()), IoError);
}

TEST(Checkpoint, EmptyDirectoryThrows) {
  const test::ScratchDir dir("ckpt_empty");
  EXPECT_THROW(load_checkpoint(dir.path()), IoError);
}

// Restore-and-continue equals the uninterrupted run bit for bit, after every step: the
// checkpoint holds all the state a step depends on, warm-start impulses included.
TEST(Checkpoint, ResumedDynamicsEqualUninterruptedAfterEveryStep) {
  const test::ScratchDir dir("ckpt_resume");
  World world = test::make_test_world(61, 60, 0);
  StepSettings settings;
  settings.detection.alert = 0.1 * world.disks.min_radius();
  MoreauJean engine;
  for (int k = 0; k < 60; ++k) engine.step(world, settings);
  save_checkpoint(dir.path(), world, {});
  World resumed = load_checkpoint(dir.path()).world;
  ASSERT_GT(resumed.contacts.size(), 20u);
  // The disks fall onto each other with random velocities: contacts have slid, so the
  // comparison below (hash_world covers slip and slip_total) checks restored, nonzero slips.
  double slip = 0;
  for (const Contact& c : resumed.contacts) slip += c.slip;
  ASSERT_GT(slip, 0.0);
  MoreauJean fresh_engine;
  for (int k = 0; k < 40; ++k) {
    engine.step(world, settings);
    fresh_engine.step(resumed, settings);
    ASSERT_EQ(test::hash_world(resumed), test::hash_world(world)) << "step " << world.step;
  }
}

// A checkpoint of format version 1 (written before the contacts held their slips: a copy of the
// fuzz corpus's three_disks.0) still loads, every slip 0; saved again (version 2) and loaded, it
// is the same state.
TEST(Checkpoint, VersionOneLoadsWithZeroSlips) {
  const test::ScratchDir dir("ckpt_v1");
  fs::copy_file(fs::path(UNJAM_IO_TEST_DIR) / "data" / "checkpoint_v1_three_disks",
                checkpoint_path(dir.path(), 0));
  const LoadedCheckpoint v1 = load_checkpoint(dir.path());
  ASSERT_FALSE(v1.world.contacts.empty());
  for (const Contact& c : v1.world.contacts) {
    EXPECT_EQ(c.slip, 0.0);
    EXPECT_EQ(c.slip_total, 0.0);
  }
  const test::ScratchDir again("ckpt_v1_again");
  save_checkpoint(again.path(), v1.world, v1.run_state);
  const LoadedCheckpoint v2 = load_checkpoint(again.path());
  EXPECT_EQ(test::hash_world(v2.world), test::hash_world(v1.world));
  EXPECT_EQ(v2.run_state, v1.run_state);
}

}  // namespace
}  // namespace unjam
