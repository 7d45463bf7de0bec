// RunConfig → TOML text with a comment on every key, by walking the schema. Doubles are written
// in their shortest round-trip form, so reading the text back gives the same bits.
#include <algorithm>
#include <type_traits>

#include "config_presets.hpp"
#include "config_schema.hpp"
#include "config_text.hpp"
#include "run_config.hpp"

namespace unjam {
namespace {

constexpr std::size_t comment_column = 32;

template <class T>
std::string value_text(const T& value) {
  if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return toml_string(value);
  } else if constexpr (std::is_same_v<T, double>) {
    return toml_float(value);
  } else if constexpr (std::is_same_v<T, std::vector<double>>) {
    std::string list;
    for (const double v : value) list += (list.empty() ? "" : ", ") + toml_float(v);
    return "[" + list + "]";
  } else {
    return std::to_string(value);
  }
}

// Examples of segments shown (commented out) when a configuration has none.
const std::vector<Segment> example_segments = {{SegmentKind::rotate, 18.0, 0.001, 0},
                                               {SegmentKind::hold, 0.0, 0.0, 20000},
                                               {SegmentKind::avalanche, 0.0, 0.001, 0}};

class TomlWriter {
 public:
  // `margin` starts every line: "# " writes a commented-out example.
  TomlWriter(std::string& out, std::string margin) : out_(out), margin_(std::move(margin)) {}

  void table(std::string_view name, std::string_view comment) {
    if (name.empty()) return;
    table_ = name;
    out_ += "\n";
    comment_lines(comment);
    out_ += "[" + std::string(name) + "]\n";
  }

  template <class T>
  void field(std::string_view key, T& value, Limits, std::string_view comment) {
    line(key, value_text(value), comment);
  }

  template <class T, class E>
  void choice(std::string_view key, T& value, const Choices<E>& choices, std::string_view comment) {
    // validate() has run: every value has its name.
    line(key, toml_string(choice_name(choices, value)), comment);
  }

  void segments(std::string_view key, std::vector<Segment>& segments, std::string_view comment) {
    const std::string header = "[[" + table_ + "." + std::string(key) + "]]\n";
    if (segments.empty()) {
      out_ += "\n# " + std::string(comment) + "; for example:\n";
      TomlWriter example(out_, "# ");
      for (Segment segment : example_segments) {
        out_ += "# " + header;
        visit_segment(segment, example);
      }
      return;
    }
    out_ += "\n# " + std::string(comment) + "\n";
    for (Segment& segment : segments) {
      out_ += header;
      visit_segment(segment, *this);
    }
  }

 private:
  // A comment of several lines, separated by '\n'.
  void comment_lines(std::string_view comment) {
    while (!comment.empty()) {
      const std::size_t end = std::min(comment.find('\n'), comment.size());
      out_ += "# " + std::string(comment.substr(0, end)) + "\n";
      comment.remove_prefix(std::min(end + 1, comment.size()));
    }
  }

  void line(std::string_view key, const std::string& value, std::string_view comment) {
    std::string text = margin_ + std::string(key) + " = " + value;
    text.resize(std::max(text.size() + 2, comment_column), ' ');
    out_ += text + "# " + std::string(comment) + "\n";
  }

  std::string& out_;
  std::string margin_;
  std::string table_;
};

std::string write_config(RunConfig config, const std::string& banner) {
  std::string out = banner + "\n";
  TomlWriter writer(out, "");
  visit_fields(config, writer);
  return out;
}

}  // namespace

std::string default_config_toml() {
  std::string preset = "# preset = \"quick\"";
  preset.resize(comment_column, ' ');
  const std::string banner =
      "# unjam run configuration. Every key is optional: an absent key takes the value shown\n"
      "# here (the defaults, which are the `paper` preset) or that of the preset named below.\n" +
      preset + "# start from a preset: " + name_list(preset_names()) +
      "; the keys of this file override it\n";
  return write_config(default_config(), banner);
}

std::string resolved_config_toml(const RunConfig& config) {
  validate(config);
  const std::string banner =
      "# unjam run configuration, resolved: every value of this run.\n"
      "# Derived: contact alert distance = " +
      number_text(config.alert_factor * (config.pile.d_min / 2)) + " m (alert_factor x r_min)\n";
  return write_config(config, banner);
}

}  // namespace unjam
