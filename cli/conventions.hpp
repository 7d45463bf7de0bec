// The conventions every subcommand follows, set on the app before the subcommands are added (so
// they inherit them): `unjam --version`; every option's default shown in --help; an unknown
// subcommand or option named as such in the error, with the nearest valid name.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace unjam::cli {

// "unjam 0.1.0 (git abc123def456)".
std::string version_text();
void apply_conventions(CLI::App& app);
// The one-line message of a parse error (the failure message of `app`).
std::string usage_message(const CLI::App* app, const CLI::Error& e);

}  // namespace unjam::cli
