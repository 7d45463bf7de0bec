// A thin RAII layer over the HDF5 C API for what the io formats need: groups, 1-D datasets of
// doubles and integers, scalar attributes. Every failure throws IoError naming the file and
// the object. Files carry no timestamps, so the same content always gives the same bytes.
//
// The serial HDF5 library is not thread-safe: every use goes through an Hdf5Session, which
// holds a process-wide lock (and silences HDF5's own error printing) for its lifetime.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <mutex>
#include <span>
#include <string>
#include <vector>

namespace unjam {

// How open_file treats a file without unjam's header (hdf5_header.hpp).
enum class Hdf5Open {
  checked,        // refused with one line saying how to convert it (every reader)
  accept_legacy,  // opened unverified: for `unjam convert --rehash` only, which validates it
};

class Hdf5Session {
 public:
  Hdf5Session();
  ~Hdf5Session();
  Hdf5Session(const Hdf5Session&) = delete;
  Hdf5Session& operator=(const Hdf5Session&) = delete;

 private:
  std::unique_lock<std::mutex> lock_;
  H5E_auto2_t saved_func_ = nullptr;
  void* saved_data_ = nullptr;
};

// A file or a group: somewhere datasets, groups and attributes live.
class Hdf5Location {
 public:
  Hdf5Location(const Hdf5Location&) = delete;
  Hdf5Location& operator=(const Hdf5Location&) = delete;
  Hdf5Location(Hdf5Location&& other) noexcept;
  Hdf5Location& operator=(Hdf5Location&&) = delete;
  ~Hdf5Location();

  // An existing file opened read-only, after its header (length, CRC-32) is checked from the
  // plain bytes: a failure is one IoError line "FILE: reason" before libhdf5 parses anything.
  static Hdf5Location open_file(const std::filesystem::path& path,
                                Hdf5Open mode = Hdf5Open::checked);

  // A new file in memory (HDF5's core driver, no backing store): `name` is for messages.
  // take_image() then gives its bytes for write_file_atomically, so a full disk fails in our
  // checked write, never inside HDF5 (whose failed close left a broken file id that crashed
  // the program at exit).
  static Hdf5Location create_memory_file(const std::string& name);
  // The bytes of a file made by create_memory_file, its header sealed (seal_hdf5_image);
  // closes it.
  std::vector<std::uint8_t> take_image();

  // Closes now, throwing IoError if HDF5 cannot flush (the destructor closes silently).
  void close();

  Hdf5Location create_group(const std::string& name) const;
  Hdf5Location open_group(const std::string& name) const;

  // 1-D little-endian datasets (float64, int32, int64, uint8).
  void write(const std::string& name, std::span<const double> values) const;
  void write(const std::string& name, std::span<const std::int32_t> values) const;
  void write(const std::string& name, std::span<const std::int64_t> values) const;
  void write(const std::string& name, std::span<const std::uint8_t> values) const;
  std::vector<double> read_doubles(const std::string& name) const;
  std::vector<std::int32_t> read_int32s(const std::string& name) const;
  std::vector<std::int64_t> read_int64s(const std::string& name) const;
  std::vector<std::uint8_t> read_uint8s(const std::string& name) const;

  // Scalar attributes of this location.
  void set_attribute(const std::string& name, double value) const;
  void set_attribute(const std::string& name, std::int64_t value) const;
  void set_attribute(const std::string& name, const std::string& value) const;
  double double_attribute(const std::string& name) const;
  bool has_attribute(const std::string& name) const;
  std::int64_t int_attribute(const std::string& name) const;
  std::string string_attribute(const std::string& name) const;
  // A string attribute of the dataset `dataset` of this location (units: "m", "rad/s", ...).
  void set_dataset_attribute(const std::string& dataset, const std::string& name,
                             const std::string& value) const;

  hid_t id() const { return id_; }
  // "<file>:<object>", for messages.
  const std::string& where() const { return where_; }

 private:
  Hdf5Location(hid_t id, bool is_file, std::string where);
  template <typename T>
  void write_array(const std::string& name, std::span<const T> values) const;
  template <typename T>
  std::vector<T> read_array(const std::string& name) const;
  template <typename T>
  void set_scalar(const std::string& name, T value) const;
  template <typename T>
  T scalar(const std::string& name) const;

  hid_t id_ = -1;
  bool is_file_ = false;
  std::string where_;
};

}  // namespace unjam
