#include "conventions.hpp"

#include <fmt/core.h>

#include <sstream>
#include <string_view>
#include <vector>

#include "config_text.hpp"
#include "git_revision.hpp"

#ifndef UNJAM_VERSION
#define UNJAM_VERSION "unknown"
#endif

namespace unjam::cli {
namespace {

// The words CLI11 lists after "...not expected: ".
std::vector<std::string> unexpected_words(const std::string& what) {
  std::vector<std::string> words;
  const std::size_t colon = what.find(": ");
  if (colon == std::string::npos) return words;
  std::istringstream in(what.substr(colon + 2));
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// The deepest subcommand given on the command line ("unjam" when none).
const CLI::App* selected(const CLI::App* app) {
  for (const CLI::App* sub : app->get_subcommands()) return selected(sub);
  return app;
}

// "unjam run": the root is named unjam whatever argv[0] was.
std::string command_path(const CLI::App* app) {
  std::string path = app->get_parent() ? app->get_name() : "unjam";
  for (const CLI::App* p = app->get_parent(); p; p = p->get_parent())
    path = (p->get_parent() ? p->get_name() : "unjam") + " " + path;
  return path;
}

std::string unknown_word(const CLI::App* root, const std::string& word) {
  const CLI::App* where = selected(root);
  const std::string path = command_path(where);
  if (word.starts_with("-")) {
    std::vector<std::string> names;
    for (const CLI::Option* o : where->get_options())
      for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
    std::vector<std::string_view> views(names.begin(), names.end());
    const auto near = nearest_name(word.substr(0, word.find('=')), views);
    return fmt::format("{}: unknown option '{}'{}; see '{} --help'", path, word,
                       near ? fmt::format(" (did you mean '{}'?)", *near) : "", path);
  }
  if (where == root) {
    std::vector<std::string> names;
    for (const CLI::App* sub : root->get_subcommands({})) names.push_back(sub->get_name());
    std::vector<std::string_view> views(names.begin(), names.end());
    return fmt::format("unjam: unknown subcommand '{}'; {}", word, suggestion(word, views));
  }
  return fmt::format("{}: unexpected argument '{}'; see '{} --help'", path, word, path);
}

}  // namespace

std::string version_text() {
  return fmt::format("unjam {} (git {})", UNJAM_VERSION, UNJAM_GIT_REVISION);
}

std::string usage_message(const CLI::App* app, const CLI::Error& e) {
  const std::string what = e.what();
  if (what.find(" not expected: ") != std::string::npos) {
    const std::vector<std::string> words = unexpected_words(what);
    if (!words.empty()) return "error: " + unknown_word(app, words.front()) + "\n";
  }
  // `unjam foo`: CLI11 reports the missing subcommand before the word it could not place.
  if (selected(app) == app && !app->remaining().empty())
    return "error: " + unknown_word(app, app->remaining().front()) + "\n";
  return fmt::format("error: {}: {}; see '{} --help'\n", command_path(selected(app)), e.what(),
                     command_path(selected(app)));
}

void apply_conventions(CLI::App& app) {
  app.set_version_flag("--version", version_text(), "print the version and git revision");
  app.option_defaults()->always_capture_default();
  app.failure_message(usage_message);
}

}  // namespace unjam::cli
