#include "checkpoint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <optional>

#include "atomic_file.hpp"
#include "byte_stream.hpp"
#include "state_hash.hpp"
#include "world_bytes.hpp"
#include "world_check.hpp"

namespace unjam {
namespace {

namespace fs = std::filesystem;

constexpr std::array<std::uint8_t, 8> kMagic = {'U', 'N', 'J', 'A', 'M', 'C', 'K', 'P'};
// 2: each contact also holds its accumulated slips; version 1 files are still read (slips 0).
constexpr std::uint32_t kVersion = 2;
constexpr std::uint32_t kVersionWithoutSlip = 1;
constexpr std::size_t kHashedHeaderBytes = 32;  // magic .. payload length
constexpr std::size_t kHeaderBytes = 40;        // plus the checksum

std::uint64_t checksum(std::span<const std::uint8_t> header,
                       std::span<const std::uint8_t> payload) {
  StateHash h;
  h.add(header);
  h.add(payload);
  return h.value();
}

// One generation's file, checked: usable with its sequence number, or the reason it is not.
struct Checked {
  fs::path path;
  bool exists = false;
  std::optional<std::uint64_t> sequence;  // set when the file is usable
  std::uint32_t version = 0;              // its format version, once the header is read
  std::vector<std::uint8_t> bytes;
  std::string problem;
};

std::string header_problem(std::span<const std::uint8_t> bytes, std::uint64_t& sequence,
                           std::uint32_t& version) {
  if (bytes.size() < kHeaderBytes)
    return fmt::format("truncated: {} bytes, shorter than the header", bytes.size());
  ByteReader in(bytes);
  const std::span<const std::uint8_t> magic = in.get_raw(kMagic.size());
  if (!std::equal(magic.begin(), magic.end(), kMagic.begin())) return "not a checkpoint file";
  version = in.get<std::uint32_t>();
  if (version != kVersion && version != kVersionWithoutSlip)
    return fmt::format("format version {}, expected {} or {}", version, kVersionWithoutSlip,
                       kVersion);
  in.get<std::uint32_t>();
  sequence = in.get<std::uint64_t>();
  const auto length = in.get<std::uint64_t>();
  const auto stored = in.get<std::uint64_t>();
  if (length != in.remaining())
    return fmt::format("truncated: {} payload bytes, header says {}", in.remaining(), length);
  if (stored != checksum(bytes.first(kHashedHeaderBytes), bytes.subspan(kHeaderBytes)))
    return "checksum mismatch";
  return {};
}

Checked check_generation(const fs::path& dir, int generation) {
  Checked c;
  c.path = checkpoint_path(dir, generation);
  std::error_code ec;
  c.exists = fs::exists(c.path, ec);
  if (!c.exists) return c;
  try {
    c.bytes = read_file_bytes(c.path);
  } catch (const IoError& e) {
    c.problem = e.what();
    return c;
  }
  std::uint64_t sequence = 0;
  c.problem = header_problem(c.bytes, sequence, c.version);
  if (c.problem.empty()) c.sequence = sequence;
  return c;
}

std::vector<std::uint8_t> encode(const World& world, const std::vector<std::uint8_t>& run_state,
                                 std::uint64_t sequence) {
  ByteWriter payload;
  put_world(payload, world);
  payload.put_vector(run_state);
  ByteWriter file;
  file.put_raw(kMagic);
  file.put(kVersion);
  file.put<std::uint32_t>(0);
  file.put(sequence);
  file.put<std::uint64_t>(payload.bytes().size());
  file.put(checksum(file.bytes(), payload.bytes()));
  file.put_raw(payload.bytes());
  return file.take();
}

// Decodes a usable generation into `out`; returns the problem if the payload does not decode.
std::string decode(const Checked& c, LoadedCheckpoint& out) {
  try {
    ByteReader in(std::span<const std::uint8_t>(c.bytes).subspan(kHeaderBytes));
    out.world = get_world(in, c.version == kVersionWithoutSlip ? WorldBytesFormat::without_slip
                                                               : WorldBytesFormat::with_slip);
    out.run_state = in.get_vector<std::uint8_t>();
    if (!in.at_end()) return fmt::format("{} bytes after the payload", in.remaining());
    if (const auto fault = check_world(out.world))
      return fmt::format("{}[{}]: {}", fault->dataset, fault->index, fault->reason);
  } catch (const ByteStreamError& e) {
    return e.what();
  }
  out.sequence = *c.sequence;
  return {};
}

}  // namespace

fs::path checkpoint_path(const fs::path& dir, int generation) {
  return dir / fmt::format("checkpoint.{}", generation);
}

bool has_checkpoint(const fs::path& dir) {
  std::error_code ec;
  return fs::exists(checkpoint_path(dir, 0), ec) || fs::exists(checkpoint_path(dir, 1), ec);
}

SavedCheckpoint save_checkpoint(const fs::path& dir, const World& world,
                                const std::vector<std::uint8_t>& run_state) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(fmt::format("cannot create {}: {}", dir.string(), ec.message()));
  const std::array<Checked, 2> g = {check_generation(dir, 0), check_generation(dir, 1)};
  // Keep the newest usable generation; overwrite the other one.
  const int keep = g[1].sequence.value_or(0) > g[0].sequence.value_or(0) ? 1 : 0;
  const bool any = g[0].sequence || g[1].sequence;
  SavedCheckpoint saved;
  saved.generation = any ? 1 - keep : 0;
  saved.sequence = std::max(g[0].sequence.value_or(0), g[1].sequence.value_or(0)) + 1;
  write_file_atomically(checkpoint_path(dir, saved.generation),
                        encode(world, run_state, saved.sequence));
  return saved;
}

LoadedCheckpoint load_checkpoint(const fs::path& dir) {
  std::array<Checked, 2> g = {check_generation(dir, 0), check_generation(dir, 1)};
  const int newest = g[1].sequence.value_or(0) > g[0].sequence.value_or(0) ? 1 : 0;
  for (int k : {newest, 1 - newest}) {
    if (!g[k].sequence) continue;
    LoadedCheckpoint out;
    g[k].problem = decode(g[k], out);
    if (!g[k].problem.empty()) {
      g[k].sequence.reset();
      continue;
    }
    out.generation = k;
    const Checked& other = g[1 - k];
    if (other.exists && !other.sequence)
      out.warning =
          fmt::format("checkpoint {} is unusable ({}); loaded {} (step {})", other.path.string(),
                      other.problem, g[k].path.string(), out.world.step);
    return out;
  }
  auto state = [](const Checked& c) { return c.exists ? c.problem : std::string("missing"); };
  throw IoError(fmt::format("no usable checkpoint in {}: {}: {}; {}: {}", dir.string(),
                            g[0].path.filename().string(), state(g[0]),
                            g[1].path.filename().string(), state(g[1])));
}

}  // namespace unjam
