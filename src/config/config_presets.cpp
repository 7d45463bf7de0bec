#include "config_presets.hpp"

#include <array>

#include "config_presets_data.hpp"

namespace unjam {
namespace {
constexpr std::array<std::string_view, 2> names = {"paper", "quick"};
constexpr std::array<std::string_view, 2> texts = {preset_data::paper, preset_data::quick};
}  // namespace

std::span<const std::string_view> preset_names() {
  return names;
}

std::optional<std::string_view> preset_toml(std::string_view name) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return texts[i];
  return std::nullopt;
}

}  // namespace unjam
