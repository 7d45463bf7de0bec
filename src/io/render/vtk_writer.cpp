#include "vtk_writer.hpp"

#include <fmt/format.h>
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "atomic_file.hpp"
#include "force_columns.hpp"
#include "round_trip_text.hpp"

namespace unjam {
namespace {

// A VTK XML file whose arrays go, zlib-compressed, into one appended raw block. Rejected: inline
// base64 (a third larger, and still to be decoded) and uncompressed raw (the contact arrays of a
// 4000-disk pile compress about threefold).
class AppendedXml {
 public:
  explicit AppendedXml(const char* type) {
    xml_ = fmt::format(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"{}\" version=\"1.0\" "
        "byte_order=\"LittleEndian\" header_type=\"UInt64\" "
        "compressor=\"vtkZLibDataCompressor\">\n",
        type);
  }
  void text(const std::string& s) { xml_ += s; }

  template <typename T>
  void array(const char* type, const char* name, int components, std::span<const T> values) {
    xml_ += fmt::format(
        "        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" "
        "format=\"appended\" offset=\"{}\"/>\n",
        type, name, components, data_.size());
    append_block(values.data(), values.size() * sizeof(T));
  }

  std::string finish() const {
    return xml_ + "  <AppendedData encoding=\"raw\">\n   _" + data_ +
           "\n  </AppendedData>\n</VTKFile>\n";
  }

 private:
  // One compressed block: UInt64 header [blocks, block size, last block size, compressed
  // size], then the compressed bytes; an empty array is the header [0, 0, 0].
  void append_block(const void* bytes, std::size_t size) {
    std::vector<std::uint64_t> header{0, 0, 0};
    std::vector<Bytef> compressed;
    if (size > 0) {
      uLongf length = compressBound(static_cast<uLong>(size));
      compressed.resize(length);
      if (compress2(compressed.data(), &length, static_cast<const Bytef*>(bytes),
                    static_cast<uLong>(size), 6) != Z_OK)
        throw IoError("zlib could not compress a VTK array");
      compressed.resize(length);
      header = {1, size, size, length};
    }
    data_.append(reinterpret_cast<const char*>(header.data()), header.size() * 8);
    data_.append(reinterpret_cast<const char*>(compressed.data()), compressed.size());
  }

  std::string xml_, data_;
};

// Positions and vectors in the chosen frame: the lab frame rotates by −θ_g.
struct Frame {
  double c = 1, s = 0;
  Frame(const World& w, const VtkOptions& o) {
    if (!o.lab_frame) return;
    const double a = -w.tilt_deg * std::acos(-1.0) / 180.0;
    c = std::cos(a);
    s = std::sin(a);
  }
  void put(std::vector<double>& out, double x, double y) const {
    out.insert(out.end(), {c * x - s * y, s * x + c * y, 0.0});
  }
};

void field_data(AppendedXml& f, const World& world) {
  f.text("    <FieldData>\n");
  f.array<double>("Float64", "TimeValue", 1, std::span<const double>(&world.time, 1));
  f.array<double>("Float64", "theta_g", 1, std::span<const double>(&world.tilt_deg, 1));
  const std::int64_t step = world.step;
  f.array<std::int64_t>("Int64", "step", 1, std::span<const std::int64_t>(&step, 1));
  f.text("    </FieldData>\n");
}

void piece_start(AppendedXml& f, std::size_t points, std::size_t verts, std::size_t lines) {
  f.text(
      fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"{}\" "
                  "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
                  points, verts, lines));
}

// Cells (Verts or Lines) of `size` points each, numbered consecutively by `connectivity`.
void cells(AppendedXml& f, const char* kind, const std::vector<std::int64_t>& connectivity,
           int size) {
  std::vector<std::int64_t> offsets;
  for (std::size_t k = 1; k <= connectivity.size() / size; ++k)
    offsets.push_back(static_cast<std::int64_t>(k * size));
  f.text(fmt::format("      <{}>\n", kind));
  f.array<std::int64_t>("Int64", "connectivity", 1, connectivity);
  f.array<std::int64_t>("Int64", "offsets", 1, offsets);
  f.text(fmt::format("      </{}>\n", kind));
}

std::string disks_file(const World& world, const Frame& frame) {
  const Disks& d = world.disks;
  std::vector<double> xyz, velocity, speed;
  std::vector<std::int32_t> id;
  std::vector<std::int64_t> verts;
  for (std::size_t i = 0; i < d.size(); ++i) {
    frame.put(xyz, d.x[i], d.y[i]);
    frame.put(velocity, d.vx[i], d.vy[i]);
    speed.push_back(std::hypot(d.vx[i], d.vy[i]));
    id.push_back(static_cast<std::int32_t>(i));
    verts.push_back(static_cast<std::int64_t>(i));
  }
  AppendedXml f("PolyData");
  f.text("  <PolyData>\n");
  field_data(f, world);
  piece_start(f, d.size(), d.size(), 0);
  f.text("      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n");
  f.array<std::int32_t>("Int32", "id", 1, id);
  f.array<double>("Float64", "radius", 1, d.r);
  f.array<double>("Float64", "velocity", 3, velocity);
  f.array<double>("Float64", "speed", 1, speed);
  f.array<double>("Float64", "angular_velocity", 1, d.w);
  f.text("      </PointData>\n      <Points>\n");
  f.array<double>("Float64", "Points", 3, xyz);
  f.text("      </Points>\n");
  cells(f, "Verts", verts, 1);
  f.text("    </Piece>\n  </PolyData>\n");
  return f.finish();
}

// The contacts of one kind (grain–grain or grain–wall) with their cell data.
std::string contacts_file(const World& world, double h, const Frame& frame, bool walls) {
  const Disks& d = world.disks;
  const auto n = static_cast<std::int32_t>(d.size());
  const ForceColumns forces = force_columns(world.contacts, h);
  std::vector<double> xyz, normal, force, N, T, mobilisation, slip, slip_total;
  std::vector<std::int32_t> id, a, b, wall, status;
  std::vector<std::int64_t> lines;
  if (!walls)
    for (std::int32_t i = 0; i < n; ++i) frame.put(xyz, d.x[i], d.y[i]);
  for (std::size_t k = 0; k < world.contacts.size(); ++k) {
    const Contact& c = world.contacts[k];
    if ((c.a >= n) != walls) continue;
    if (walls) {
      const Vec2 foot = world.box.project(static_cast<Wall>(c.a - n), d.centre(c.b));
      lines.insert(lines.end(), {static_cast<std::int64_t>(xyz.size() / 3),
                                 static_cast<std::int64_t>(xyz.size() / 3 + 1)});
      frame.put(xyz, foot.x, foot.y);
      frame.put(xyz, d.x[c.b], d.y[c.b]);
    } else {
      lines.insert(lines.end(), {c.a, c.b});
    }
    id.push_back(static_cast<std::int32_t>(k));
    a.push_back(c.a);
    b.push_back(c.b);
    wall.push_back(walls ? c.a - n : -1);
    status.push_back(static_cast<std::int32_t>(c.status));
    N.push_back(forces.normal[k]);
    T.push_back(forces.tangential[k]);
    mobilisation.push_back(forces.mobilisation[k]);
    slip.push_back(c.slip);
    slip_total.push_back(c.slip_total);
    frame.put(normal, c.nx, c.ny);
    // t = (−n_y, n_x): the force on b is N n + T t.
    frame.put(force, N.back() * c.nx - T.back() * c.ny, N.back() * c.ny + T.back() * c.nx);
  }
  AppendedXml f("PolyData");
  f.text("  <PolyData>\n");
  field_data(f, world);
  piece_start(f, xyz.size() / 3, 0, id.size());
  f.text("      <CellData Scalars=\"N\" Vectors=\"force\">\n");
  f.array<std::int32_t>("Int32", "id", 1, id);
  f.array<std::int32_t>("Int32", "a", 1, a);
  f.array<std::int32_t>("Int32", "b", 1, b);
  f.array<std::int32_t>("Int32", "wall", 1, wall);
  f.array<double>("Float64", "N", 1, N);
  f.array<double>("Float64", "T", 1, T);
  f.array<double>("Float64", "mobilisation", 1, mobilisation);
  f.array<std::int32_t>("Int32", "status", 1, status);
  f.array<double>("Float64", "slip", 1, slip);
  f.array<double>("Float64", "slip_total", 1, slip_total);
  f.array<double>("Float64", "normal", 3, normal);
  f.array<double>("Float64", "force", 3, force);
  f.text("      </CellData>\n      <Points>\n");
  f.array<double>("Float64", "Points", 3, xyz);
  f.text("      </Points>\n");
  cells(f, "Lines", lines, 2);
  f.text("    </Piece>\n  </PolyData>\n");
  return f.finish();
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

void write_vtk_snapshot(const std::filesystem::path& vtm, const World& world, double h,
                        const VtkOptions& options) {
  const Frame frame(world, options);
  const std::string stem = vtm.stem().string();
  const std::filesystem::path blocks = vtm.parent_path() / stem;
  std::filesystem::create_directories(blocks);
  write_file_atomically(blocks / "disks.vtp", disks_file(world, frame));
  write_file_atomically(blocks / "contacts.vtp", contacts_file(world, h, frame, false));
  write_file_atomically(blocks / "wall_contacts.vtp", contacts_file(world, h, frame, true));
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n  <vtkMultiBlockDataSet>\n";
  int index = 0;
  for (const char* block : {"disks", "contacts", "wall_contacts"})
    out += fmt::format("    <DataSet index=\"{}\" name=\"{}\" file=\"{}\"/>\n", index++, block,
                       xml_attribute_text(stem + "/" + block + ".vtp"));
  out += "  </vtkMultiBlockDataSet>\n</VTKFile>\n";
  write_file_atomically(vtm, out);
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
