// unjam: contact dynamics of tilted 2D granular piles. See README.md.
#include <fmt/core.h>

#include <exception>

#include "commands.hpp"
#include "conventions.hpp"
#include "pile_exchange.hpp"
#include "run_config.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "unjam: contact dynamics (Moreau-Jean, NLGS, exact Coulomb) of tilted 2D granular piles"};
  app.require_subcommand(1);
  unjam::cli::apply_conventions(app);  // before the subcommands, which inherit it
  unjam::cli::add_config_command(app);
  unjam::cli::add_run_commands(app);
  unjam::cli::add_inspect_command(app);
  unjam::cli::add_measure_command(app);
  unjam::cli::add_ensemble_commands(app);
  unjam::cli::add_columns_command(app);
  unjam::cli::add_convert_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const unjam::PileError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return unjam::cli::kExitBadInput;
  } catch (const unjam::ConfigError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return unjam::cli::kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return unjam::cli::kExitFailure;
  }
  return 0;
}
