// Fuzz target: the run and ensemble configuration parsers (TOML text). Any input must give a
// configuration or a ConfigError, never a crash, a hang or undefined behaviour.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "ensemble_config.hpp"
#include "run_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    unjam::parse_config(text, "fuzz.toml");
  } catch (const unjam::ConfigError&) {
  }
  try {
    unjam::parse_ensemble_spec(text, "fuzz.toml");
  } catch (const unjam::ConfigError&) {
  }
  return 0;
}
