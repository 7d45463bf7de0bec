// TOML text → RunConfig. The schema is walked with a reader that takes each key's value from the
// file (absent keys keep their default or preset value) and checks its TOML type; keys that the
// schema does not name are reported with the nearest valid name. Only a file that reads cleanly
// is checked against the rules of config_check, so a type error does not also show up as a
// range error. Of all the problems found, the one on the earliest line is reported.
#include <toml++/toml.h>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <map>
#include <optional>
#include <type_traits>

#include "config_check.hpp"
#include "config_limits.hpp"
#include "config_presets.hpp"
#include "config_schema.hpp"
#include "config_text.hpp"
#include "ensemble_config.hpp"
#include "run_config.hpp"

namespace unjam {
namespace {

struct Problem {
  int line;
  std::string key;
  std::string reason;
};

struct ParseState {
  std::map<std::string, int> lines;  // dotted path of each key present in the file → its line
  std::vector<Problem> problems;
};

int line_of(const toml::node& node) {
  return static_cast<int>(node.source().begin.line);
}

std::string_view type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "nothing";
  }
}

// The key names visit_segment gives to segments of every kind.
struct KeyCollector {
  std::vector<std::string_view> keys;
  void add(std::string_view key) {
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
  }
  template <class T>
  void field(std::string_view key, T&, Limits, std::string_view) {
    add(key);
  }
  template <class T, class E>
  void choice(std::string_view key, T&, const Choices<E>&, std::string_view) {
    add(key);
  }
};

std::vector<std::string_view> all_segment_keys() {
  KeyCollector collector;
  for (const auto& kind : segment_kind_names) {
    Segment segment{kind.value};
    visit_segment(segment, collector);
  }
  return collector.keys;
}

// Schema visitor reading values from a TOML table (the root, or one segment table).
class TomlReader {
 public:
  TomlReader(const toml::table& table, std::string prefix, ParseState& state)
      : root_(table), current_(&table), prefix_(prefix), state_(state) {
    seen_.push_back({&table, std::move(prefix), {}});
  }

  // A top-level key handled outside the schema.
  void allow(std::string_view key) { seen_.front().known.push_back(key); }

  void table(std::string_view name, std::string_view) {
    if (name.empty()) return;  // the root, already current
    seen_.front().known.push_back(name);
    prefix_ = std::string(name) + ".";
    current_ = nullptr;
    seen_.push_back({nullptr, prefix_, {}});
    const toml::node* node = root_.get(name);
    if (!node) return;
    state_.lines[std::string(name)] = line_of(*node);
    if (!node->is_table()) return wrong_type(*node, std::string(name), "a table");
    current_ = node->as_table();
    seen_.back().table = current_;
  }

  template <class T>
  void field(std::string_view key, T& value, Limits, std::string_view) {
    if (const toml::node* node = find(key)) read(*node, prefix_ + std::string(key), value);
  }

  template <class T, class E>
  void choice(std::string_view key, T& value, const Choices<E>& choices, std::string_view) {
    const toml::node* node = find(key);
    if (!node) return;
    const std::string path = prefix_ + std::string(key);
    const auto* text = node->as_string();
    if (!text) return wrong_type(*node, path, "a string");
    for (const auto& c : choices.values) {
      if (c.name == text->get()) {
        value = T(c.value);
        return;
      }
    }
    problem(*node, path, unknown_name_reason(choices, text->get()));
  }

  template <class E>
  void choices(std::string_view key, std::vector<std::string>& value, const Choices<E>& choices,
               std::string_view) {
    string_array(key, value, [&](const std::string& name) -> std::optional<std::string> {
      if (choice_name(choices, name) != "?") return std::nullopt;
      return unknown_name_reason(choices, name);
    });
  }

  void names(std::string_view key, std::vector<std::string>& value, std::string_view) {
    string_array(key, value,
                 [](const std::string&) -> std::optional<std::string> { return std::nullopt; });
  }

  // An array of strings at `key`, each accepted when `reject` gives no reason; the value is set
  // only when every element is accepted.
  template <class Reject>
  void string_array(std::string_view key, std::vector<std::string>& value, Reject reject) {
    const toml::node* node = find(key);
    if (!node) return;
    const std::string path = prefix_ + std::string(key);
    const toml::array* array = node->as_array();
    if (!array) return wrong_type(*node, path, "an array of strings");
    std::vector<std::string> names;
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::node& element = *array->get(i);
      const std::string element_path = path + "[" + std::to_string(i) + "]";
      state_.lines[element_path] = line_of(element);
      const auto* text = element.as_string();
      if (!text) return wrong_type(element, element_path, "a string");
      if (const auto reason = reject(text->get())) return problem(element, path, *reason);
      names.push_back(text->get());
    }
    value = std::move(names);
  }

  // [[protocol]] tables of the ensemble file: a name and segments each.
  void custom_protocols(std::string_view key, std::vector<CustomProtocol>& value,
                        std::string_view) {
    const toml::node* node = find(key);
    if (!node) return;
    const std::string path = prefix_ + std::string(key);
    const toml::array* array = node->as_array();
    if (!array) return wrong_type(*node, path, "an array of tables ([[protocol]])");
    std::vector<CustomProtocol> protocols;
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::node& element = *array->get(i);
      const std::string element_path = path + "[" + std::to_string(i) + "]";
      if (!element.is_table()) return wrong_type(element, element_path, "a table");
      state_.lines[element_path] = line_of(element);
      TomlReader reader(*element.as_table(), element_path + ".", state_);
      CustomProtocol& p = protocols.emplace_back();
      reader.field("name", p.name, any, "");
      reader.segments("segments", p.segments, "");
      reader.report_unknown_keys();
      // A missing key's problem is placed on its table's line.
      for (const char* k : {".name", ".segments"})
        state_.lines.emplace(element_path + k, line_of(element));
    }
    value = std::move(protocols);
  }

  void segments(std::string_view key, std::vector<Segment>& value, std::string_view) {
    const toml::node* node = find(key);
    if (!node) return;
    const std::string path = prefix_ + std::string(key);
    const toml::array* array = node->as_array();
    if (!array) return wrong_type(*node, path, "an array of tables");
    std::vector<Segment> segments;
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::node& element = *array->get(i);
      const std::string element_path = path + "[" + std::to_string(i) + "]";
      if (!element.is_table()) return wrong_type(element, element_path, "a table");
      read_segment(*element.as_table(), element_path, segments.emplace_back());
    }
    value = std::move(segments);
  }

  // Reports the keys of the tables read that the schema does not name.
  void report_unknown_keys() {
    for (const Seen& seen : seen_) {
      if (!seen.table) continue;
      for (auto&& [key, node] : *seen.table) {
        const std::string_view name = key.str();
        if (std::find(seen.known.begin(), seen.known.end(), name) == seen.known.end())
          problem(node, seen.prefix + std::string(name),
                  "unknown key; " + suggestion(name, seen.known));
      }
    }
  }

  // Keys of a segment table that its kind does not use.
  void report_unused_segment_keys(std::string_view kind) {
    const std::vector<std::string_view> segment_keys = all_segment_keys();
    const Seen& seen = seen_.front();
    for (auto&& [key, node] : root_) {
      const std::string_view name = key.str();
      if (std::find(seen.known.begin(), seen.known.end(), name) != seen.known.end()) continue;
      const bool of_other_kind =
          std::find(segment_keys.begin(), segment_keys.end(), name) != segment_keys.end();
      problem(node, seen.prefix + std::string(name),
              of_other_kind ? "not used by a '" + std::string(kind) +
                                  "' segment; its keys are: " + name_list(seen.known)
                            : "unknown key; " + suggestion(name, seen.known));
    }
  }

 private:
  struct Seen {
    const toml::table* table;
    std::string prefix;
    std::vector<std::string_view> known;
  };

  const toml::node* find(std::string_view key) {
    seen_.back().known.push_back(key);
    if (!current_) return nullptr;
    const toml::node* node = current_->get(key);
    if (node) state_.lines[prefix_ + std::string(key)] = line_of(*node);
    return node;
  }

  void problem(const toml::node& node, std::string path, std::string reason) {
    state_.problems.push_back({line_of(node), std::move(path), std::move(reason)});
  }
  void wrong_type(const toml::node& node, std::string path, std::string_view expected) {
    problem(node, std::move(path),
            "expected " + std::string(expected) + ", got " + std::string(type_name(node)));
  }

  void read(const toml::node& node, const std::string& path, bool& value) {
    if (const auto* b = node.as_boolean())
      value = b->get();
    else
      wrong_type(node, path, "a boolean");
  }
  void read(const toml::node& node, const std::string& path, std::string& value) {
    if (const auto* s = node.as_string())
      value = s->get();
    else
      wrong_type(node, path, "a string");
  }
  void read(const toml::node& node, const std::string& path, double& value) {
    if (const auto* f = node.as_floating_point())
      value = f->get();
    else if (const auto* i = node.as_integer())
      value = static_cast<double>(i->get());
    else
      wrong_type(node, path, "a number");
  }
  template <class Int>
  void read(const toml::node& node, const std::string& path,
            Int& value) requires std::is_integral_v<Int> {
    const auto* i = node.as_integer();
    if (!i) return wrong_type(node, path, "an integer");
    const std::int64_t v = i->get();
    if constexpr (std::is_same_v<Int, int>) {
      if (v > INT_MAX) return problem(node, path, "must be <= 2147483647");
      if (v < INT_MIN) return problem(node, path, "must be >= -2147483648");
    }
    if constexpr (std::is_unsigned_v<Int>) {
      if (v < 0) return problem(node, path, "must be >= 0");
    }
    value = static_cast<Int>(v);
  }
  void read(const toml::node& node, const std::string& path, std::vector<double>& value) {
    const toml::array* array = node.as_array();
    if (!array) return wrong_type(node, path, "an array of numbers");
    std::vector<double> numbers(array->size());
    for (std::size_t i = 0; i < array->size(); ++i) {
      const std::string element_path = path + "[" + std::to_string(i) + "]";
      state_.lines[element_path] = line_of(*array->get(i));
      read(*array->get(i), element_path, numbers[i]);
    }
    value = std::move(numbers);
  }

  void read_segment(const toml::table& table, const std::string& path, Segment& segment) {
    state_.lines[path] = line_of(table);
    if (!table.contains("kind"))
      return problem(table, path + ".kind",
                     "missing; expected one of: " + name_list(choice_names(segment_kind_choices)));
    const std::size_t before = state_.problems.size();
    TomlReader reader(table, path + ".", state_);
    visit_segment(segment, reader);
    if (state_.problems.size() > before) return;  // with a bad kind, its keys cannot be judged
    reader.report_unused_segment_keys(choice_name(segment_kind_choices, segment.kind));
  }

  const toml::table& root_;
  const toml::table* current_;
  std::string prefix_;
  ParseState& state_;
  std::vector<Seen> seen_;
};

// The configuration the file starts from: the defaults, or the preset it names.
RunConfig starting_config(const toml::table& root, ParseState& state) {
  const toml::node* node = root.get("preset");
  if (!node) return default_config();
  state.lines["preset"] = line_of(*node);
  const auto* name = node->as_string();
  if (!name) {
    state.problems.push_back(
        {line_of(*node), "preset", "expected a string, got " + std::string(type_name(*node))});
    return default_config();
  }
  const std::optional<std::string_view> text = preset_toml(name->get());
  if (!text) {
    state.problems.push_back(
        {line_of(*node), "preset",
         "unknown preset '" + name->get() + "'; " + suggestion(name->get(), preset_names())});
    return default_config();
  }
  return parse_config(*text, "presets/" + name->get() + ".toml");
}

// Problems without a line (from the defaults or a preset) come after those with one.
int order(int line) {
  return line > 0 ? line : INT_MAX;
}

[[noreturn]] void throw_first(const std::vector<Problem>& problems, std::string_view file) {
  const Problem& p =
      *std::min_element(problems.begin(), problems.end(),
                        [](const auto& a, const auto& b) { return order(a.line) < order(b.line); });
  throw ConfigError(std::string(file), p.line, p.key, p.reason);
}

// Places a broken rule on its key's line, or on the other key's when only that one is written,
// or on the preset line when the values came from the preset.
Problem locate(const ConfigIssue& issue, const std::map<std::string, int>& lines) {
  if (const auto it = lines.find(issue.key); it != lines.end())
    return {it->second, issue.key, issue.reason};
  if (const auto it = lines.find(issue.other_key); it != lines.end())
    return {it->second, issue.other_key, issue.other_reason};
  const auto it = lines.find("preset");
  return {it != lines.end() ? it->second : 0, issue.key, issue.reason};
}

std::string one_line(std::string_view text) {
  std::string line(text);
  std::replace(line.begin(), line.end(), '\n', ' ');
  return line;
}

toml::table parse_toml(std::string_view toml_text, std::string_view file_name) {
  check_toml_nesting(toml_text, file_name);  // toml++ recurses: bound the depth first
  try {
    return toml::parse(toml_text, file_name);
  } catch (const toml::parse_error& e) {
    throw ConfigError(std::string(file_name), static_cast<int>(e.source().begin.line), "",
                      "invalid TOML: " + one_line(e.description()));
  }
}

// The first broken rule, placed on its line.
void throw_broken(const std::vector<ConfigIssue>& issues, const std::map<std::string, int>& lines,
                  std::string_view file_name) {
  std::vector<Problem> broken;
  for (const ConfigIssue& issue : issues) broken.push_back(locate(issue, lines));
  if (!broken.empty()) throw_first(broken, file_name);
}

}  // namespace

RunConfig parse_config(std::string_view toml_text, std::string_view file_name) {
  const toml::table root = parse_toml(toml_text, file_name);
  ParseState state;
  RunConfig config = starting_config(root, state);
  TomlReader reader(root, "", state);
  reader.allow("preset");
  visit_fields(config, reader);
  reader.report_unknown_keys();
  if (!state.problems.empty()) throw_first(state.problems, file_name);
  throw_broken(config_issues(config), state.lines, file_name);
  return config;
}

EnsembleSpec parse_ensemble_spec(std::string_view toml_text, std::string_view file_name) {
  const toml::table root = parse_toml(toml_text, file_name);
  ParseState state;
  EnsembleSpec spec;
  TomlReader reader(root, "", state);
  visit_ensemble_fields(spec, reader);
  reader.report_unknown_keys();
  if (!state.problems.empty()) throw_first(state.problems, file_name);
  throw_broken(ensemble_issues(spec), state.lines, file_name);
  return spec;
}

}  // namespace unjam
