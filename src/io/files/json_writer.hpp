// JSON text, written one way for every file a run or an ensemble writes (summary.json,
// provenance.json, ensemble.json, `unjam columns --json`): numbers in their shortest round-trip
// form, so the same values always give the same bytes.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace unjam {

// A JSON string with its quotes; '"' and '\' escaped, control characters as \u00XX.
std::string json_string(std::string_view text);
// The shortest round-trip form of `value`; null when it is not finite.
std::string json_number(double value);

// An object built member by member; each value is JSON text already (json_string, json_number,
// std::to_string, another object's text).
class JsonObject {
 public:
  JsonObject& add(std::string_view key, std::string value);
  // One member a line, indented by 2 (depth + 1) spaces: "{\n  \"a\": 1,\n  \"b\": 2\n}".
  std::string block(int depth = 0) const;
  // On one line: {"a": 1, "b": 2}.
  std::string inline_text() const;

 private:
  std::vector<std::pair<std::string, std::string>> members_;
};

// An array of JSON texts, one element a line, indented by 2 (depth + 1) spaces.
std::string json_block_array(const std::vector<std::string>& elements, int depth = 0);

}  // namespace unjam
