#include "hdf5_file.hpp"

#include <fmt/format.h>

#include <utility>

#include "atomic_file.hpp"
#include "hdf5_header.hpp"

namespace unjam {
namespace {

std::mutex& hdf5_mutex() {
  static std::mutex m;
  return m;
}

// Memory and file (little-endian) types of each element type.
template <typename T>
struct H5Types;
template <>
struct H5Types<double> {
  static hid_t memory() { return H5T_NATIVE_DOUBLE; }
  static hid_t file() { return H5T_IEEE_F64LE; }
};
template <>
struct H5Types<std::int32_t> {
  static hid_t memory() { return H5T_NATIVE_INT32; }
  static hid_t file() { return H5T_STD_I32LE; }
};
template <>
struct H5Types<std::int64_t> {
  static hid_t memory() { return H5T_NATIVE_INT64; }
  static hid_t file() { return H5T_STD_I64LE; }
};
template <>
struct H5Types<std::uint8_t> {
  static hid_t memory() { return H5T_NATIVE_UINT8; }
  static hid_t file() { return H5T_STD_U8LE; }
};

// Owns one temporary HDF5 id (dataspace, dataset, type, property list, attribute).
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(Handle&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = -1; }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

[[noreturn]] void fail(const std::string& where, const std::string& name, const char* what) {
  throw IoError(fmt::format("hdf5 {}/{}: {} failed", where, name, what));
}

hid_t checked(hid_t id, const std::string& where, const std::string& name, const char* what) {
  if (id < 0) fail(where, name, what);
  return id;
}

void checked(herr_t rc, const std::string& where, const std::string& name, const char* what) {
  if (rc < 0) fail(where, name, what);
}

// Creation property list without access/modification times (they would change the bytes).
Handle untimed(hid_t plist_class, const std::string& where, const std::string& name) {
  Handle plist(checked(H5Pcreate(plist_class), where, name, "H5Pcreate"), H5Pclose);
  checked(H5Pset_obj_track_times(plist.get(), false), where, name, "H5Pset_obj_track_times");
  return plist;
}

// FNV-1a 64 of a dataset's values as little-endian bytes (the file's order on every machine we
// build for), stored as the dataset's attribute `checksum` and verified on every read, so a
// bit flip in the data is an error, not a silently different result.
template <typename T>
std::uint64_t checksum(const std::vector<T>& values) {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
  for (std::size_t k = 0; k < values.size() * sizeof(T); ++k) h = (h ^ bytes[k]) * 0x100000001B3ULL;
  return h;
}

constexpr const char* kChecksum = "checksum";

void write_checksum(hid_t set, std::uint64_t value, const std::string& where,
                    const std::string& name) {
  const Handle space(checked(H5Screate(H5S_SCALAR), where, name, "H5Screate"), H5Sclose);
  const Handle attr(
      checked(H5Acreate2(set, kChecksum, H5T_STD_U64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
              where, name, "H5Acreate checksum"),
      H5Aclose);
  checked(H5Awrite(attr.get(), H5T_NATIVE_UINT64, &value), where, name, "H5Awrite checksum");
}

// Files written before checksums have none: they are read unverified.
void verify_checksum(hid_t set, std::uint64_t value, const std::string& where,
                     const std::string& name) {
  if (H5Aexists(set, kChecksum) <= 0) return;
  const Handle attr(checked(H5Aopen(set, kChecksum, H5P_DEFAULT), where, name, "H5Aopen"),
                    H5Aclose);
  std::uint64_t stored = 0;
  checked(H5Aread(attr.get(), H5T_NATIVE_UINT64, &stored), where, name, "H5Aread checksum");
  if (stored != value)
    throw IoError(
        fmt::format("hdf5 {}/{}: checksum mismatch (stored {:016x}, data {:016x}): "
                    "the file is corrupted",
                    where, name, stored, value));
}

}  // namespace

Hdf5Session::Hdf5Session() : lock_(hdf5_mutex()) {
  H5Eget_auto2(H5E_DEFAULT, &saved_func_, &saved_data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

Hdf5Session::~Hdf5Session() {
  H5Eset_auto2(H5E_DEFAULT, saved_func_, saved_data_);
}

Hdf5Location::Hdf5Location(hid_t id, bool is_file, std::string where)
    : id_(id), is_file_(is_file), where_(std::move(where)) {}

Hdf5Location::Hdf5Location(Hdf5Location&& other) noexcept
    : id_(other.id_), is_file_(other.is_file_), where_(std::move(other.where_)) {
  other.id_ = -1;
}

Hdf5Location::~Hdf5Location() {
  if (id_ < 0) return;
  if (is_file_)
    H5Fclose(id_);
  else
    H5Gclose(id_);
}

void Hdf5Location::close() {
  const hid_t id = std::exchange(id_, -1);
  checked(is_file_ ? H5Fclose(id) : H5Gclose(id), where_, "", "close");
}

Hdf5Location Hdf5Location::create_memory_file(const std::string& name) {
  const Handle fcpl = untimed(H5P_FILE_CREATE, name, "");
  // Room for unjam's header (hdf5_header.hpp), filled by take_image once the file is complete.
  checked(H5Pset_userblock(fcpl.get(), kHdf5HeaderSize), name, "", "H5Pset_userblock");
  const Handle fapl(checked(H5Pcreate(H5P_FILE_ACCESS), name, "", "H5Pcreate"), H5Pclose);
  checked(H5Pset_fapl_core(fapl.get(), 1 << 16, false), name, "", "H5Pset_fapl_core");
  const hid_t id = checked(H5Fcreate(name.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), name, "",
                           "H5Fcreate (memory)");
  return Hdf5Location(id, true, name);
}

std::vector<std::uint8_t> Hdf5Location::take_image() {
  checked(H5Fflush(id_, H5F_SCOPE_GLOBAL), where_, "", "H5Fflush");
  // The image libhdf5 gives starts at the superblock: the user block is put in front of it.
  const ssize_t size = H5Fget_file_image(id_, nullptr, 0);
  if (size < 0) fail(where_, "", "H5Fget_file_image");
  std::vector<std::uint8_t> image(kHdf5HeaderSize + static_cast<std::size_t>(size));
  if (H5Fget_file_image(id_, image.data() + kHdf5HeaderSize, static_cast<std::size_t>(size)) !=
      size)
    fail(where_, "", "H5Fget_file_image");
  close();
  seal_hdf5_image(image);
  return image;
}

Hdf5Location Hdf5Location::open_file(const std::filesystem::path& path, Hdf5Open mode) {
  const std::string p = path.string();
  // Checked from the plain bytes before libhdf5 sees them; then libhdf5 parses exactly those
  // bytes (an image in memory), not a file that may have changed since.
  const std::vector<std::uint8_t> bytes = read_file_bytes(path);
  const Hdf5HeaderCheck header = inspect_hdf5_image(bytes, p);
  if (header.state == Hdf5HeaderState::invalid ||
      (header.state == Hdf5HeaderState::legacy && mode != Hdf5Open::accept_legacy))
    throw IoError(header.reason);
  const Handle fapl(checked(H5Pcreate(H5P_FILE_ACCESS), p, "", "H5Pcreate"), H5Pclose);
  checked(H5Pset_fapl_core(fapl.get(), 1 << 16, false), p, "", "H5Pset_fapl_core");
  checked(H5Pset_file_image(fapl.get(), const_cast<std::uint8_t*>(bytes.data()), bytes.size()), p,
          "", "H5Pset_file_image");
  // The core driver refuses an image whose name is an existing file (libhdf5 1.10): the image
  // gets a name no file can have (nothing exists under /dev/null), unique per open.
  static std::uint64_t images = 0;
  const std::string image_name = fmt::format("/dev/null/unjam-image-{}", ++images);
  const hid_t id =
      checked(H5Fopen(image_name.c_str(), H5F_ACC_RDONLY, fapl.get()), p, "", "H5Fopen");
  return Hdf5Location(id, true, p);
}

Hdf5Location Hdf5Location::create_group(const std::string& name) const {
  const Handle gcpl = untimed(H5P_GROUP_CREATE, where_, name);
  const hid_t id = checked(H5Gcreate2(id_, name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT),
                           where_, name, "H5Gcreate");
  return Hdf5Location(id, false, where_ + "/" + name);
}

Hdf5Location Hdf5Location::open_group(const std::string& name) const {
  const hid_t id = checked(H5Gopen2(id_, name.c_str(), H5P_DEFAULT), where_, name, "H5Gopen");
  return Hdf5Location(id, false, where_ + "/" + name);
}

template <typename T>
void Hdf5Location::write_array(const std::string& name, std::span<const T> values) const {
  const hsize_t dims[1] = {values.size()};
  const Handle space(checked(H5Screate_simple(1, dims, nullptr), where_, name, "H5Screate"),
                     H5Sclose);
  const Handle dcpl = untimed(H5P_DATASET_CREATE, where_, name);
  const Handle set(checked(H5Dcreate2(id_, name.c_str(), H5Types<T>::file(), space.get(),
                                      H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                           where_, name, "H5Dcreate"),
                   H5Dclose);
  write_checksum(set.get(), checksum(std::vector<T>(values.begin(), values.end())), where_, name);
  if (values.empty()) return;  // nothing to write, and no buffer to give
  checked(H5Dwrite(set.get(), H5Types<T>::memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          where_, name, "H5Dwrite");
}

template <typename T>
std::vector<T> Hdf5Location::read_array(const std::string& name) const {
  const Handle set(checked(H5Dopen2(id_, name.c_str(), H5P_DEFAULT), where_, name, "H5Dopen"),
                   H5Dclose);
  const Handle type(checked(H5Dget_type(set.get()), where_, name, "H5Dget_type"), H5Tclose);
  if (H5Tequal(type.get(), H5Types<T>::file()) <= 0) fail(where_, name, "element type check");
  const Handle space(checked(H5Dget_space(set.get()), where_, name, "H5Dget_space"), H5Sclose);
  hsize_t dims[1] = {0};
  if (H5Sget_simple_extent_ndims(space.get()) != 1) fail(where_, name, "rank-1 check");
  checked(H5Sget_simple_extent_dims(space.get(), dims, nullptr), where_, name, "extent");
  // A hostile extent must not allocate without bound: the data cannot exceed the file.
  const Handle file(checked(H5Iget_file_id(set.get()), where_, name, "H5Iget_file_id"), H5Fclose);
  hsize_t file_size = 0;
  if (H5Fget_filesize(file.get(), &file_size) < 0 || dims[0] > file_size / sizeof(T) + 1)
    fail(where_, name, fmt::format("extent check ({} values)", dims[0]).c_str());
  std::vector<T> out(dims[0]);
  if (!out.empty())
    checked(H5Dread(set.get(), H5Types<T>::memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()),
            where_, name, "H5Dread");
  verify_checksum(set.get(), checksum(out), where_, name);
  return out;
}

void Hdf5Location::write(const std::string& name, std::span<const double> v) const {
  write_array(name, v);
}
void Hdf5Location::write(const std::string& name, std::span<const std::int32_t> v) const {
  write_array(name, v);
}
void Hdf5Location::write(const std::string& name, std::span<const std::int64_t> v) const {
  write_array(name, v);
}
void Hdf5Location::write(const std::string& name, std::span<const std::uint8_t> v) const {
  write_array(name, v);
}
std::vector<double> Hdf5Location::read_doubles(const std::string& name) const {
  return read_array<double>(name);
}
std::vector<std::int32_t> Hdf5Location::read_int32s(const std::string& name) const {
  return read_array<std::int32_t>(name);
}
std::vector<std::int64_t> Hdf5Location::read_int64s(const std::string& name) const {
  return read_array<std::int64_t>(name);
}
std::vector<std::uint8_t> Hdf5Location::read_uint8s(const std::string& name) const {
  return read_array<std::uint8_t>(name);
}

template <typename T>
void Hdf5Location::set_scalar(const std::string& name, T value) const {
  const Handle space(checked(H5Screate(H5S_SCALAR), where_, name, "H5Screate"), H5Sclose);
  const Handle attr(checked(H5Acreate2(id_, name.c_str(), H5Types<T>::file(), space.get(),
                                       H5P_DEFAULT, H5P_DEFAULT),
                            where_, name, "H5Acreate"),
                    H5Aclose);
  checked(H5Awrite(attr.get(), H5Types<T>::memory(), &value), where_, name, "H5Awrite");
}

template <typename T>
T Hdf5Location::scalar(const std::string& name) const {
  const Handle attr(checked(H5Aopen(id_, name.c_str(), H5P_DEFAULT), where_, name, "H5Aopen"),
                    H5Aclose);
  const Handle type(checked(H5Aget_type(attr.get()), where_, name, "H5Aget_type"), H5Tclose);
  if (H5Tequal(type.get(), H5Types<T>::file()) <= 0) fail(where_, name, "attribute type check");
  T value{};
  checked(H5Aread(attr.get(), H5Types<T>::memory(), &value), where_, name, "H5Aread");
  return value;
}

void Hdf5Location::set_attribute(const std::string& name, double value) const {
  set_scalar(name, value);
}
void Hdf5Location::set_attribute(const std::string& name, std::int64_t value) const {
  set_scalar(name, value);
}
double Hdf5Location::double_attribute(const std::string& name) const {
  return scalar<double>(name);
}
bool Hdf5Location::has_attribute(const std::string& name) const {
  return H5Aexists(id(), name.c_str()) > 0;
}
std::int64_t Hdf5Location::int_attribute(const std::string& name) const {
  return scalar<std::int64_t>(name);
}

void Hdf5Location::set_dataset_attribute(const std::string& dataset, const std::string& name,
                                         const std::string& value) const {
  // A dataset is an object like a group for attributes: borrow this class's string writer.
  Hdf5Location object(
      checked(H5Oopen(id_, dataset.c_str(), H5P_DEFAULT), where_, dataset, "H5Oopen"), false,
      where_ + "/" + dataset);
  object.set_attribute(name, value);
  H5Oclose(std::exchange(object.id_, -1));
}

void Hdf5Location::set_attribute(const std::string& name, const std::string& value) const {
  const Handle type(checked(H5Tcopy(H5T_C_S1), where_, name, "H5Tcopy"), H5Tclose);
  checked(H5Tset_size(type.get(), value.empty() ? 1 : value.size()), where_, name, "H5Tset_size");
  checked(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), where_, name, "H5Tset_strpad");
  const Handle space(checked(H5Screate(H5S_SCALAR), where_, name, "H5Screate"), H5Sclose);
  const Handle attr(
      checked(H5Acreate2(id_, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
              where_, name, "H5Acreate"),
      H5Aclose);
  std::string padded = value.empty() ? std::string(1, '\0') : value;
  checked(H5Awrite(attr.get(), type.get(), padded.data()), where_, name, "H5Awrite");
}

std::string Hdf5Location::string_attribute(const std::string& name) const {
  const Handle attr(checked(H5Aopen(id_, name.c_str(), H5P_DEFAULT), where_, name, "H5Aopen"),
                    H5Aclose);
  const Handle type(checked(H5Aget_type(attr.get()), where_, name, "H5Aget_type"), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) != 0)
    fail(where_, name, "fixed-length string check");
  std::string value(H5Tget_size(type.get()), '\0');
  checked(H5Aread(attr.get(), type.get(), value.data()), where_, name, "H5Aread");
  value.erase(value.find_last_not_of('\0') + 1);
  return value;
}

}  // namespace unjam
