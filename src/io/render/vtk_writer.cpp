#include "vtk_writer.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <vector>

#include "atomic_file.hpp"
#include "force_columns.hpp"
#include "round_trip_text.hpp"

namespace unjam {
namespace {

// The points and lines of a snapshot: disk centres, then the foot points of wall contacts.
struct Geometry {
  std::vector<double> xyz;                 // 3 per point
  std::vector<std::int32_t> body;          // per point
  std::vector<std::int32_t> connectivity;  // 2 per contact
};

Geometry geometry(const World& world) {
  const Disks& d = world.disks;
  const auto n = static_cast<std::int32_t>(d.size());
  Geometry g;
  for (std::int32_t i = 0; i < n; ++i) {
    g.xyz.insert(g.xyz.end(), {d.x[i], d.y[i], 0.0});
    g.body.push_back(i);
  }
  for (const Contact& c : world.contacts) {
    if (c.a < n) {
      g.connectivity.insert(g.connectivity.end(), {c.a, c.b});
      continue;
    }
    const Vec2 foot = world.box.project(static_cast<Wall>(c.a - n), d.centre(c.b));
    g.connectivity.insert(g.connectivity.end(), {static_cast<std::int32_t>(g.body.size()), c.b});
    g.xyz.insert(g.xyz.end(), {foot.x, foot.y, 0.0});
    g.body.push_back(c.a);
  }
  return g;
}

template <typename T>
void append_value(std::string& out, T v) {
  if constexpr (std::is_floating_point_v<T>)
    append_round_trip(out, v);
  else
    out += fmt::format("{}", v);
}

// <DataArray> with `values` in ASCII, eight to a line.
template <typename T>
void append_array(std::string& out, const char* type, const char* name, int components,
                  std::span<const T> values) {
  out += fmt::format(
      "        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" "
      "format=\"ascii\">\n          ",
      type, name, components);
  for (std::size_t k = 0; k < values.size(); ++k) {
    append_value(out, values[k]);
    out += (k + 1) % 8 == 0 && k + 1 < values.size() ? "\n          " : " ";
  }
  out += "\n        </DataArray>\n";
}

void append_point_data(std::string& out, const Disks& d, const Geometry& g) {
  const std::size_t points = g.body.size(), feet = points - d.size();
  std::vector<double> radius(d.r), omega(d.w), velocity;
  radius.resize(points, 0.0);
  omega.resize(points, 0.0);
  for (std::size_t i = 0; i < d.size(); ++i)
    velocity.insert(velocity.end(), {d.vx[i], d.vy[i], 0.0});
  velocity.resize(velocity.size() + 3 * feet, 0.0);
  out += "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  append_array<double>(out, "Float64", "radius", 1, radius);
  append_array<double>(out, "Float64", "velocity", 3, velocity);
  append_array<double>(out, "Float64", "angular_velocity", 1, omega);
  append_array<std::int32_t>(out, "Int32", "body", 1, g.body);
  out += "      </PointData>\n";
}

void append_cell_data(std::string& out, const World& world, double h) {
  const ForceColumns f = force_columns(world.contacts, h);
  std::vector<std::int32_t> status;
  for (const Contact& c : world.contacts) status.push_back(static_cast<std::int32_t>(c.status));
  out += "      <CellData Scalars=\"N\">\n";
  append_array<double>(out, "Float64", "N", 1, f.normal);
  append_array<double>(out, "Float64", "T", 1, f.tangential);
  append_array<double>(out, "Float64", "mobilisation", 1, f.mobilisation);
  append_array<std::int32_t>(out, "Int32", "status", 1, status);
  out += "      </CellData>\n";
}

void append_field_data(std::string& out, const World& world) {
  out += "    <FieldData>\n";
  append_array<double>(out, "Float64", "TimeValue", 1, std::span<const double>(&world.time, 1));
  append_array<double>(out, "Float64", "tilt_deg", 1, std::span<const double>(&world.tilt_deg, 1));
  const std::int64_t step = world.step;
  append_array<std::int64_t>(out, "Int64", "step", 1, std::span<const std::int64_t>(&step, 1));
  out += "    </FieldData>\n";
}

std::string xml_attribute_text(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

void write_vtp(const std::filesystem::path& path, const World& world, double h) {
  const Geometry g = geometry(world);
  std::vector<std::int32_t> offsets;
  for (std::size_t k = 1; k <= world.contacts.size(); ++k)
    offsets.push_back(static_cast<std::int32_t>(2 * k));
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <PolyData>\n";
  append_field_data(out, world);
  out += fmt::format(
      "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"{}\" "
      "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
      g.body.size(), world.contacts.size());
  append_point_data(out, world.disks, g);
  append_cell_data(out, world, h);
  out += "      <Points>\n";
  append_array<double>(out, "Float64", "Points", 3, g.xyz);
  out += "      </Points>\n      <Lines>\n";
  append_array<std::int32_t>(out, "Int32", "connectivity", 1, g.connectivity);
  append_array<std::int32_t>(out, "Int32", "offsets", 1, offsets);
  out += "      </Lines>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  write_file_atomically(path, out);
}

void write_pvd(const std::filesystem::path& path, std::span<const PvdEntry> entries) {
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const PvdEntry& e : entries) {
    out += "    <DataSet timestep=\"";
    append_round_trip(out, e.timestep);
    out += fmt::format("\" group=\"\" part=\"0\" file=\"{}\"/>\n", xml_attribute_text(e.file));
  }
  out += "  </Collection>\n</VTKFile>\n";
  write_file_atomically(path, out);
}

}  // namespace unjam
