// Physical sanity limits and the TOML nesting bound: each refused with its key and its reason.
#include "config_limits.hpp"

#include <gtest/gtest.h>

#include <string>

namespace unjam {
namespace {

std::string error_of(const std::string& toml) {
  try {
    parse_config(toml, "t.toml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigLimits, PhysicallyMeaninglessSettingsAreRefusedWithTheReason) {
  EXPECT_NE(error_of("[time]\nh = 1.0\n").find("free-fall time sqrt(d_min/g)"), std::string::npos);
  EXPECT_NE(error_of("[pile]\ndisks = 1\n").find("pile.disks: must be within [2"),
            std::string::npos);
  EXPECT_NE(error_of("gravity = 1e300\n").find("gravity: must be within"), std::string::npos);
  EXPECT_NE(error_of("[pile]\ndensity = 1e9\n").find("pile.density"), std::string::npos);
  EXPECT_NE(error_of("[pile]\nbox_length = 1e9\n").find("pile.box_length"), std::string::npos);
  EXPECT_EQ(error_of("[time]\nh = 1e-3\n"), "");  // 0.07 of the fall time: allowed
}

TEST(ConfigLimits, EnsemblePilesBounded) {
  std::string what;
  try {
    parse_ensemble_spec("base = \"quick\"\npiles = 2000000000\n", "e.toml");
  } catch (const ConfigError& e) {
    what = e.what();
  }
  EXPECT_NE(what.find("e.toml:2: piles: must be within [1, "), std::string::npos) << what;
}

TEST(ConfigLimits, NestingBoundedBeforeParsing) {
  EXPECT_NE(error_of("a" + std::string(200000, '.') + " = 1\n").find("nested deeper"),
            std::string::npos);
  EXPECT_NE(error_of("x = " + std::string(100000, '[')).find("t.toml:1: nested deeper"),
            std::string::npos);
  // Brackets and dots inside strings and comments, and numbers, do not count.
  EXPECT_EQ(error_of("[pile]\nfile = \"" + std::string(100, '[') + "\" # " + std::string(100, '{') +
                     "\n[output]\nsnapshot_angles = [1.5, 2.5]\n"),
            "");
  EXPECT_EQ(error_of("[pile]\nfile = '''" + std::string(100, '.') + "'''\n"), "");
}

}  // namespace
}  // namespace unjam
