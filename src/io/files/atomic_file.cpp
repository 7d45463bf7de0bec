#include "atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <regex>

namespace unjam {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& path, std::string_view what) {
  throw IoError(fmt::format("cannot write {}: {}", path.string(), what));
}

std::string errno_text() {
  return std::strerror(errno);
}

fs::path directory_of(const fs::path& path) {
  return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

// A name no other writer (thread or process) uses at the same time: ".<name>.tmp.<pid>.<k>".
fs::path temporary_path(const fs::path& path) {
  static std::atomic<std::uint64_t> counter{0};
  return directory_of(path) /
         fmt::format(".{}.tmp.{}.{}", path.filename().string(), ::getpid(), counter.fetch_add(1));
}

void write_all(int fd, std::span<const std::uint8_t> bytes, const fs::path& path) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(path, errno_text());
    done += static_cast<std::size_t>(n);
  }
}

void fsync_path(const fs::path& p, int flags, const fs::path& path) {
  const int fd = ::open(p.c_str(), flags);
  if (fd < 0) fail(path, fmt::format("open {}: {}", p.string(), errno_text()));
  const int rc = ::fsync(fd);
  const std::string err = errno_text();
  ::close(fd);
  if (rc != 0) fail(path, fmt::format("fsync {}: {}", p.string(), err));
}

// fsync the temporary, rename it over the final name, fsync the directory that holds both.
void commit(const fs::path& temp, const fs::path& path) {
  fsync_path(temp, O_RDONLY, path);
  if (::rename(temp.c_str(), path.c_str()) != 0) fail(path, errno_text());
  fsync_path(directory_of(path), O_RDONLY | O_DIRECTORY, path);
}

}  // namespace

void write_file_atomically_with(const fs::path& path,
                                const std::function<void(const fs::path& temp)>& write) {
  const fs::path temp = temporary_path(path);
  try {
    write(temp);
    commit(temp, path);
  } catch (const std::exception& e) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    if (dynamic_cast<const IoError*>(&e) != nullptr) throw;
    fail(path, e.what());
  } catch (...) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw;
  }
}

void write_file_atomically(const fs::path& path, std::span<const std::uint8_t> bytes) {
  write_file_atomically_with(path, [&](const fs::path& temp) {
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) fail(path, errno_text());
    try {
      write_all(fd, bytes, path);
    } catch (...) {
      ::close(fd);
      throw;
    }
    if (::close(fd) != 0) fail(path, errno_text());
  });
}

void write_file_atomically(const fs::path& path, std::string_view text) {
  write_file_atomically(path, std::span<const std::uint8_t>(
                                  reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

void require_regular_file(const fs::path& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec) throw IoError(fmt::format("cannot read {}: {}", path.string(), ec.message()));
  if (!fs::is_regular_file(st))
    throw IoError(fmt::format("cannot read {}: not a regular file", path.string()));
}

std::vector<std::uint8_t> read_file_bytes(const fs::path& path) {
  require_regular_file(path);
  // O_NONBLOCK: should the file be swapped for a FIFO after the check, open does not block.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw IoError(fmt::format("cannot read {}: {}", path.string(), errno_text()));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw IoError(fmt::format("cannot read {}: not a regular file", path.string()));
  }
  std::vector<std::uint8_t> out;
  std::uint8_t buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string err = errno_text();
      ::close(fd);
      throw IoError(fmt::format("cannot read {}: {}", path.string(), err));
    }
    if (n == 0) break;
    out.insert(out.end(), buffer, buffer + n);
  }
  ::close(fd);
  return out;
}

bool is_temporary_name(const std::string& filename) {
  static const std::regex temporary(R"(^\..+\.tmp\.[0-9]+\.[0-9]+$)");
  return std::regex_match(filename, temporary);
}

std::size_t remove_stale_temporaries(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> stale;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
    if (entry.is_regular_file() && is_temporary_name(entry.path().filename().string()))
      stale.push_back(entry.path());
  for (const auto& p : stale) std::filesystem::remove(p);
  return stale.size();
}

}  // namespace unjam
