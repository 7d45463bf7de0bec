// unjam: contact dynamics of tilted 2D granular piles. See README.md.
#include <fmt/core.h>

#include <csignal>
#include <exception>

#include "commands.hpp"
#include "conventions.hpp"
#include "one_line.hpp"
#include "pile_exchange.hpp"
#include "run_config.hpp"

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) fails a write with EFBIG, reported like a full disk.
  std::signal(SIGXFSZ, SIG_IGN);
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
  unjam::cli::add_movie_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    // A usage error: one line naming the word and its nearest valid one (conventions.hpp), and
    // exit 2, not CLI11's two lines and codes 105-109.
    std::string message = unjam::cli::usage_message(&app, e);
    if (!message.empty() && message.back() == '\n') message.pop_back();
    fmt::print(stderr, "{}\n", unjam::one_line(message));
    return unjam::cli::kExitBadInput;
  } catch (const unjam::PileError& e) {
    fmt::print(stderr, "error: {}\n", unjam::one_line(e.what()));
    return unjam::cli::kExitBadInput;
  } catch (const unjam::ConfigError& e) {
    fmt::print(stderr, "{}\n", unjam::one_line(e.what()));
    return unjam::cli::kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", unjam::one_line(e.what()));
    return unjam::cli::kExitFailure;
  }
  return 0;
}
