// The named presets a configuration may start from (`preset = "quick"`): the files
// presets/<name>.toml, embedded in the library at build time so a run needs no source tree.
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace unjam {

// "paper" (the paper's 4000-disk experiment, all defaults) and "quick" (a 1000-disk pile).
std::span<const std::string_view> preset_names();
// The TOML text of a preset; nullopt for an unknown name.
std::optional<std::string_view> preset_toml(std::string_view name);

}  // namespace unjam
