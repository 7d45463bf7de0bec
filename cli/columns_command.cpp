// unjam columns [--json]: the interface between the program and python/unjam, from its one
// source in C++: the series.csv columns (series_columns.hpp) and the paper's protocols
// (protocol_catalogue.hpp). python/unjam/columns.json is this command's --json output.
#include <fmt/core.h>

#include "commands.hpp"
#include "json_writer.hpp"
#include "protocol_catalogue.hpp"
#include "series_columns.hpp"

namespace unjam::cli {
namespace {

std::string columns_json() {
  std::vector<std::string> columns, protocols;
  for (const SeriesColumn& c : series_columns())
    columns.push_back(JsonObject()
                          .add("name", json_string(c.name))
                          .add("unit", json_string(c.unit))
                          .add("kind", json_string(column_kind_name(c.kind)))
                          .add("axial", c.axial ? "true" : "false")
                          .inline_text());
  for (const StandardProtocol& p : standard_protocols())
    protocols.push_back(JsonObject()
                            .add("name", json_string(p.name))
                            .add("preset", json_string(preset_name(p.preset)))
                            .add("angle", json_number(p.angle_deg))
                            .inline_text());
  return JsonObject()
             .add("columns", json_block_array(columns, 1))
             .add("protocols", json_block_array(protocols, 1))
             .block() +
         "\n";
}

void print_table() {
  fmt::print("{:<16} {:<5} {}\n", "column", "unit", "kind");
  for (const SeriesColumn& c : series_columns())
    fmt::print("{:<16} {:<5} {}{}\n", c.name, c.unit, column_kind_name(c.kind),
               c.axial ? " (axial)" : "");
  fmt::print("\n{:<16} {:<7} {}\n", "protocol", "preset", "angle [deg]");
  for (const StandardProtocol& p : standard_protocols())
    fmt::print("{:<16} {:<7} {}\n", p.name, preset_name(p.preset), json_number(p.angle_deg));
}

}  // namespace

void add_columns_command(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd =
      app.add_subcommand("columns", "the series.csv columns (name, unit, kind) and the protocols");
  cmd->add_flag("--json", *json, "print them as JSON (python/unjam/columns.json)");
  cmd->callback([json] {
    if (*json)
      fmt::print("{}", columns_json());
    else
      print_table();
  });
}

}  // namespace unjam::cli
