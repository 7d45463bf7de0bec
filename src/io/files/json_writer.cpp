#include "json_writer.hpp"

#include <fmt/format.h>

#include <cmath>

#include "round_trip_text.hpp"

namespace unjam {
namespace {

std::string indent(int depth) {
  return std::string(2 * static_cast<std::size_t>(depth), ' ');
}

std::string block_of(const std::vector<std::string>& lines, char open, char close, int depth) {
  std::string out(1, open);
  out += '\n';
  for (std::size_t i = 0; i < lines.size(); ++i)
    out += indent(depth + 1) + lines[i] + (i + 1 < lines.size() ? ",\n" : "\n");
  return out + indent(depth) + close;
}

}  // namespace

std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\')
      out += {'\\', c};
    else if (static_cast<unsigned char>(c) < 0x20)
      out += fmt::format("\\u{:04x}", static_cast<int>(c));
    else
      out += c;
  }
  return out + "\"";
}

std::string json_number(double value) {
  if (!std::isfinite(value)) return "null";
  std::string out;
  append_round_trip(out, value);
  return out;
}

JsonObject& JsonObject::add(std::string_view key, std::string value) {
  members_.emplace_back(json_string(key), std::move(value));
  return *this;
}

std::string JsonObject::block(int depth) const {
  std::vector<std::string> lines;
  for (const auto& [key, value] : members_) lines.push_back(key + ": " + value);
  return block_of(lines, '{', '}', depth);
}

std::string JsonObject::inline_text() const {
  std::string out = "{";
  for (std::size_t i = 0; i < members_.size(); ++i)
    out += (i ? ", " : "") + members_[i].first + ": " + members_[i].second;
  return out + "}";
}

std::string json_block_array(const std::vector<std::string>& elements, int depth) {
  return block_of(elements, '[', ']', depth);
}

}  // namespace unjam
