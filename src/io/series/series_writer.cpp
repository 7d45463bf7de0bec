#include "series_writer.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "atomic_file.hpp"
#include "round_trip_text.hpp"

namespace unjam {
namespace {

namespace fs = std::filesystem;

std::string header_line(const std::vector<std::string>& columns) {
  std::string line;
  for (const std::string& name : columns) {
    if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos)
      throw std::invalid_argument(fmt::format("series column name '{}' is not a CSV name", name));
    if (!line.empty()) line += ',';
    line += name;
  }
  return line + '\n';
}

std::FILE* open_or_throw(const fs::path& path, const char* mode) {
  std::FILE* f = std::fopen(path.c_str(), mode);
  if (f == nullptr)
    throw IoError(fmt::format("cannot open series {}: {}", path.string(), std::strerror(errno)));
  return f;
}

// Checks that an existing series starts with `header` and that `byte_length` ends a row in it.
void check_resumable(const fs::path& path, const std::string& header, std::uint64_t byte_length) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw IoError(fmt::format("cannot resume series {}: {}", path.string(), ec.message()));
  std::ifstream in(path, std::ios::binary);
  std::string first(header.size(), '\0');
  in.read(first.data(), static_cast<std::streamsize>(first.size()));
  if (!in || first != header)
    throw IoError(fmt::format("cannot resume series {}: its header is not the expected columns",
                              path.string()));
  if (byte_length < header.size() || byte_length > size)
    throw IoError(fmt::format("cannot resume series {}: length {} outside [{}, {}]", path.string(),
                              byte_length, header.size(), size));
  char last = '\0';
  in.seekg(static_cast<std::streamoff>(byte_length - 1));
  in.get(last);
  if (!in || last != '\n')
    throw IoError(fmt::format("cannot resume series {}: length {} is not at the end of a row",
                              path.string(), byte_length));
}

}  // namespace

SeriesWriter::SeriesWriter(fs::path path, std::vector<std::string> columns, std::FILE* file,
                           std::uint64_t length)
    : path_(std::move(path)), columns_(std::move(columns)), file_(file), length_(length) {}

SeriesWriter SeriesWriter::create(const fs::path& path, std::vector<std::string> columns) {
  const std::string header = header_line(columns);
  SeriesWriter writer(path, std::move(columns), open_or_throw(path, "wb"), 0);
  writer.append(header);
  return writer;
}

SeriesWriter SeriesWriter::resume(const fs::path& path, std::vector<std::string> columns,
                                  std::uint64_t byte_length) {
  check_resumable(path, header_line(columns), byte_length);
  std::error_code ec;
  fs::resize_file(path, byte_length, ec);
  if (ec) throw IoError(fmt::format("cannot truncate series {}: {}", path.string(), ec.message()));
  return SeriesWriter(path, std::move(columns), open_or_throw(path, "ab"), byte_length);
}

void SeriesWriter::write_row(std::span<const double> values) {
  if (values.size() != columns_.size())
    throw std::invalid_argument(fmt::format("series {}: row of {} values for {} columns",
                                            path_.string(), values.size(), columns_.size()));
  std::string line;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k > 0) line += ',';
    append_round_trip(line, values[k]);
  }
  line += '\n';
  append(line);
}

void SeriesWriter::sync() {
  if (std::fflush(file_.get()) != 0 || ::fsync(::fileno(file_.get())) != 0)
    throw IoError(fmt::format("cannot sync series {}: {}", path_.string(), std::strerror(errno)));
}

void SeriesWriter::append(const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), file_.get()) != text.size() ||
      std::fflush(file_.get()) != 0)
    throw IoError(fmt::format("cannot write series {}: {}", path_.string(), std::strerror(errno)));
  length_ += text.size();
}

}  // namespace unjam
