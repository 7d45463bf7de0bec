// The sample series of a run as CSV: a header line of column names, then one row per sample,
// flushed as soon as it is written. Numbers are the shortest text that reads back to the same
// double, so two identical runs write identical bytes. A resumed run truncates the file to the
// byte length recorded in its checkpoint and appends from there.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace unjam {

class SeriesWriter {
 public:
  // Creates (replacing any old file) `path` holding the header line of `columns`. Column names
  // are non-empty and contain no comma, quote or line break (std::invalid_argument otherwise).
  static SeriesWriter create(const std::filesystem::path& path, std::vector<std::string> columns);
  // Reopens a series written by an earlier run: its header must be `columns`, `byte_length`
  // must lie on a row boundary inside the file (a value of byte_length() taken then); the file
  // is truncated to it and rows are appended after it. Throws IoError otherwise.
  static SeriesWriter resume(const std::filesystem::path& path, std::vector<std::string> columns,
                             std::uint64_t byte_length);

  // Appends one row (one value per column, std::invalid_argument otherwise) and flushes it.
  void write_row(std::span<const double> values);
  // Forces the rows written so far to the disk (fsync): call it before recording byte_length()
  // in a checkpoint, so that a machine crash cannot leave the file shorter than recorded.
  void sync();
  // Bytes in the file so far, header included.
  std::uint64_t byte_length() const { return length_; }
  const std::vector<std::string>& columns() const { return columns_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  SeriesWriter(std::filesystem::path path, std::vector<std::string> columns, std::FILE* file,
               std::uint64_t length);
  void append(const std::string& text);

  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::unique_ptr<std::FILE, FileCloser> file_;
  std::uint64_t length_ = 0;
};

}  // namespace unjam
