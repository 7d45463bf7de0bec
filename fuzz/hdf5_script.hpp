// The HDF5 reader targets fuzz unjam's validation of a file's contents, not libhdf5's parser:
// the fuzz input is a script of objects (attributes and 1-D datasets of any name, type, length
// and values, with a right, missing or wrong dataset checksum), which the harness writes as a
// valid HDF5 file with unjam's writer (so libhdf5 only ever parses files it wrote itself) and
// seals, then hands to the reader. Why not mutate HDF5 bytes and re-seal them: that fuzzes
// libhdf5's parser again, whose memory errors on corrupt metadata unjam cannot fix (the header
// of hdf5_header.hpp now keeps such bytes from it); a script reaches the same reader code, every
// check of the contents, at every length and value.
//
// Script, little-endian, entries until the input ends (a truncated entry is dropped):
//   u8 op, u8 name length, name ("attr", "group/dataset"; one level of groups)
//   op & 7: 0 root float64 attribute (8 bytes)   1 root int64 attribute (8 bytes)
//           2 root string attribute (u8 n, n bytes)
//           3 float64 dataset   4 int32 dataset   5 uint8 dataset   6 int64 dataset
//             (u16 count, then count values)
//           7 an empty group
//   (op >> 3) & 3, for datasets: 0 or 3 the right checksum, 1 none, 2 a wrong one
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "hdf5_file.hpp"

namespace unjam::fuzz {

enum Op : std::uint8_t {
  kDouble = 0,
  kInt = 1,
  kString = 2,
  kDoubles = 3,
  kInt32s = 4,
  kUint8s = 5,
  kInt64s = 6,
  kGroup = 7
};

// Builds scripts (the seeds: fuzz_seeds.cpp).
class ScriptWriter {
 public:
  void attribute(const std::string& name, double v) { head(kDouble, name), raw(&v, 8); }
  void attribute(const std::string& name, std::int64_t v) { head(kInt, name), raw(&v, 8); }
  void attribute(const std::string& name, const std::string& v) {
    head(kString, name);
    bytes_.push_back(static_cast<std::uint8_t>(v.size()));
    raw(v.data(), v.size());
  }
  template <typename T>
  void dataset(const std::string& name, const std::vector<T>& v) {
    head(op_of<T>(), name);
    const auto n = static_cast<std::uint16_t>(v.size());
    raw(&n, 2);
    raw(v.data(), sizeof(T) * n);
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  template <typename T>
  static Op op_of() {
    if constexpr (std::is_same_v<T, double>) return kDoubles;
    if constexpr (std::is_same_v<T, std::int32_t>) return kInt32s;
    if constexpr (std::is_same_v<T, std::uint8_t>) return kUint8s;
    return kInt64s;
  }
  void head(Op op, const std::string& name) {
    bytes_.push_back(op);
    bytes_.push_back(static_cast<std::uint8_t>(name.size()));
    raw(name.data(), name.size());
  }
  void raw(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::uint8_t*>(p);
    bytes_.insert(bytes_.end(), b, b + n);
  }
  std::vector<std::uint8_t> bytes_;
};

namespace detail {

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> in) : in_(in) {}
  bool take(void* out, std::size_t n) {
    if (in_.size() - at_ < n) return false;
    if (n == 0) return true;  // an empty dataset: no buffer to copy to
    std::memcpy(out, in_.data() + at_, n);
    at_ += n;
    return true;
  }
  bool done() const { return at_ == in_.size(); }

 private:
  std::span<const std::uint8_t> in_;
  std::size_t at_ = 0;
};

template <typename T>
bool write_dataset(Reader& in, const Hdf5Location& where, const std::string& name, int sum) {
  std::uint16_t n = 0;
  if (!in.take(&n, 2)) return false;
  std::vector<T> values(n);
  if (!in.take(values.data(), sizeof(T) * n)) return false;
  where.write(name, std::span<const T>(values));
  if (sum == 1) H5Adelete_by_name(where.id(), name.c_str(), "checksum", H5P_DEFAULT);
  if (sum == 2) {  // one bit off
    const hid_t attr =
        H5Aopen_by_name(where.id(), name.c_str(), "checksum", H5P_DEFAULT, H5P_DEFAULT);
    std::uint64_t v = 0;
    H5Aread(attr, H5T_NATIVE_UINT64, &v);
    v ^= 1;
    H5Awrite(attr, H5T_NATIVE_UINT64, &v);
    H5Aclose(attr);
  }
  return true;
}

}  // namespace detail

// The sealed HDF5 image the script describes; throws IoError where unjam's writer refuses a
// name (an empty one, one already used): such inputs are not interesting.
inline std::vector<std::uint8_t> build_hdf5(std::span<const std::uint8_t> script) {
  const Hdf5Session session;
  Hdf5Location file = Hdf5Location::create_memory_file("fuzz.h5");
  std::map<std::string, Hdf5Location> groups;
  detail::Reader in(script);
  while (!in.done()) {
    std::uint8_t op = 0, length = 0;
    if (!in.take(&op, 1) || !in.take(&length, 1)) break;
    std::string name(length, '\0');
    if (!in.take(name.data(), length)) break;
    if (name.empty() || name.find('\0') != std::string::npos || name.front() == '/') break;
    const std::size_t slash = name.find('/');
    if (slash != std::string::npos &&
        (slash + 1 == name.size() || name.find('/', slash + 1) != std::string::npos ||
         (op & 7) < kDoubles))
      break;
    const Hdf5Location* where = &file;
    std::string leaf = name;
    if (slash != std::string::npos || (op & 7) == kGroup) {
      const std::string group = name.substr(0, slash);
      if (!groups.contains(group)) groups.emplace(group, file.create_group(group));
      where = &groups.at(group);
      leaf = slash == std::string::npos ? "" : name.substr(slash + 1);
    }
    const int sum = (op >> 3) & 3;
    bool ok = true;
    switch (op & 7) {
      case kDouble: {
        double v = 0;
        if ((ok = in.take(&v, 8))) file.set_attribute(name, v);
        break;
      }
      case kInt: {
        std::int64_t v = 0;
        if ((ok = in.take(&v, 8))) file.set_attribute(name, v);
        break;
      }
      case kString: {
        std::uint8_t n = 0;
        std::string v;
        if ((ok = in.take(&n, 1))) v.resize(n);
        if (ok && (ok = in.take(v.data(), n))) file.set_attribute(name, v);
        break;
      }
      case kDoubles:
        ok = detail::write_dataset<double>(in, *where, leaf, sum);
        break;
      case kInt32s:
        ok = detail::write_dataset<std::int32_t>(in, *where, leaf, sum);
        break;
      case kUint8s:
        ok = detail::write_dataset<std::uint8_t>(in, *where, leaf, sum);
        break;
      case kInt64s:
        ok = detail::write_dataset<std::int64_t>(in, *where, leaf, sum);
        break;
      default:
        break;  // the group exists now
    }
    if (!ok) break;
  }
  groups.clear();
  return file.take_image();
}

// One fuzz input of a reader target: the script's file written under `file`, then read by
// `read`, which must return or throw IoError (anything else is a finding).
template <class Read>
int fuzz_reader(std::span<const std::uint8_t> script, const std::filesystem::path& file,
                Read read) {
  std::vector<std::uint8_t> image;
  try {
    image = build_hdf5(script);
  } catch (const IoError&) {
    return 0;  // a script unjam's writer refuses (a name used twice): nothing to read
  }
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(image.data()),
             static_cast<std::streamsize>(image.size()));
  try {
    read(file);
  } catch (const IoError&) {
  }
  return 0;
}

}  // namespace unjam::fuzz
