#include "pile_exchange.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>

#include "atomic_file.hpp"
#include "force_columns.hpp"
#include "round_trip_text.hpp"
#include "world_check.hpp"

namespace unjam {
namespace {

// How far a disk may cross a wall, relative to its radius: 1e-3 of its diameter, the overlap
// SPEC §2.3 allows (resting piles of unjam and of other codes overlap their walls by the
// solver's residual; the velocity-level law keeps an overlap, it does not push it out).
constexpr double kWallTolerance = 2e-3;

std::string prefix(const std::string& where) {
  return where.empty() ? "" : where + ": ";
}

[[noreturn]] void fail(const std::string& where, const std::string& reason) {
  throw PileError(prefix(where) + reason);
}

void check_length(const std::string& where, const char* name, std::size_t n, std::size_t want,
                  bool optional) {
  if (n == want || (optional && n == 0)) return;
  fail(where, fmt::format("{} has {} values for {} disks (x)", name, n, want));
}

void check_finite(const std::string& where, const char* name, const std::vector<double>& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      fail(where, fmt::format("disk {}: {} = {} is not finite", i, name, v[i]));
}

void check_disk(const std::string& where, const PileArrays& p, std::size_t i, double mass) {
  const double r = p.r[i], L = p.box_length, tol = kWallTolerance * r;
  if (!(r > 0)) fail(where, fmt::format("disk {}: radius {} m is not > 0", i, r));
  if (!(mass > 0) || !std::isfinite(mass))
    fail(where, fmt::format("disk {}: mass {} kg/m is not > 0", i, mass));
  if (p.x[i] - r < -tol || p.x[i] + r > L + tol || p.y[i] - r < -tol)
    fail(where, fmt::format("disk {} at ({}, {}) m with radius {} m is not inside the box "
                            "[0, {}] m x [0, inf)",
                            i, p.x[i], p.y[i], r, L));
}

std::vector<double> or_zeros(const std::vector<double>& v, std::size_t n) {
  return v.empty() ? std::vector<double>(n, 0.0) : v;
}

std::string number(double v) {
  std::string s;
  append_round_trip(s, v);
  return s;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  if (sep == ' ') {
    while (in >> field) out.push_back(field);
    return out;
  }
  while (std::getline(in, field, sep)) {
    const auto b = field.find_first_not_of(" \t\r"), e = field.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : field.substr(b, e - b + 1));
  }
  return out;
}

double parse_number(const std::string& text, const std::string& where) {
  double v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end) fail(where, fmt::format("'{}' is not a number", text));
  return v;
}

std::vector<std::string> lines_of(const std::filesystem::path& path) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(path);
  std::vector<std::string> lines;
  std::istringstream in(std::string(bytes.begin(), bytes.end()));
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

}  // namespace

World world_from_arrays(const PileArrays& p, const std::string& where) {
  const std::size_t n = p.x.size();
  if (n == 0) fail(where, "the pile has no disks");
  check_length(where, "y", p.y.size(), n, false);
  check_length(where, "r", p.r.size(), n, false);
  const std::pair<const char*, const std::vector<double>*> optional[] = {
      {"vx", &p.vx}, {"vy", &p.vy}, {"w", &p.w}, {"phi", &p.phi}, {"m", &p.m}};
  for (const auto& [name, v] : optional) check_length(where, name, v->size(), n, true);
  for (const auto& [name, v] : {std::pair{"x", &p.x}, {"y", &p.y}, {"r", &p.r}})
    check_finite(where, name, *v);
  for (const auto& [name, v] : optional) check_finite(where, name, *v);
  if (!(p.box_length > 0) || !std::isfinite(p.box_length))
    fail(where, fmt::format("box length {} m is not > 0", p.box_length));
  if (p.m.empty() && (!(p.density > 0) || !std::isfinite(p.density)))
    fail(where, fmt::format("density {} kg/m^3 is not > 0", p.density));
  if (!(p.gravity >= 0) || !std::isfinite(p.gravity))
    fail(where, fmt::format("gravity {} m/s^2 is not >= 0", p.gravity));
  World world;
  world.box.length = p.box_length;
  world.gravity = p.gravity;
  Disks& d = world.disks;
  for (std::size_t i = 0; i < n; ++i) {
    const double mass = p.m.empty() ? p.density * kPi * p.r[i] * p.r[i] : p.m[i];
    check_disk(where, p, i, mass);
    d.add({p.x[i], p.y[i]}, p.r[i], 1.0);
    d.m[i] = mass;
    d.inv_m[i] = 1.0 / mass;
    d.inv_i[i] = 2.0 / (mass * p.r[i] * p.r[i]);
  }
  if (!(p.box_length > 2 * d.max_radius()))
    fail(where, fmt::format("box length {} m is not larger than the largest diameter {} m",
                            p.box_length, 2 * d.max_radius()));
  d.vx = or_zeros(p.vx, n);
  d.vy = or_zeros(p.vy, n);
  d.w = or_zeros(p.w, n);
  d.phi = or_zeros(p.phi, n);
  // The checks every reader of a state makes: two disks at least, overlaps, one density.
  if (const auto fault = check_world(world))
    fail(where, fmt::format("{}[{}]: {}", fault->dataset, fault->index, fault->reason));
  return world;
}

PileArrays pile_arrays(const World& world) {
  const Disks& d = world.disks;
  PileArrays p{d.x, d.y, d.r, d.vx, d.vy, d.w, d.phi, d.m, world.box.length, 0.0, world.gravity};
  return p;
}

World read_pile_csv(const std::filesystem::path& path, std::optional<double> box_length,
                    double density) {
  const std::string file = path.string();
  const std::vector<std::string> lines = lines_of(path);
  std::optional<double> file_length;
  std::size_t k = 0;
  for (; k < lines.size() && (lines[k].empty() || lines[k][0] == '#'); ++k) {
    const std::vector<std::string> words =
        split(lines[k].substr(std::min<std::size_t>(1, lines[k].size())), ' ');
    if (words.size() == 3 && words[0] == "box_length" && words[1] == "=")
      file_length = parse_number(words[2], fmt::format("{}:{}", file, k + 1));
  }
  if (k == lines.size()) fail(file, "no header line (x,y,r)");
  const std::vector<std::string> header = split(lines[k], ',');
  std::map<std::string, std::vector<double>> columns;
  for (const std::string& name : header) {
    if (name != "x" && name != "y" && name != "r" && name != "vx" && name != "vy" && name != "w" &&
        name != "phi" && name != "m")
      fail(fmt::format("{}:{}", file, k + 1),
           fmt::format("unknown column '{}' (x, y, r, vx, vy, w, phi, m)", name));
    if (columns.count(name)) fail(fmt::format("{}:{}", file, k + 1), "column '" + name + "' twice");
    columns[name];
  }
  for (const char* need : {"x", "y", "r"})
    if (!columns.count(need))
      fail(fmt::format("{}:{}", file, k + 1), fmt::format("no column '{}' in the header", need));
  for (std::size_t line = k + 1; line < lines.size(); ++line) {
    if (lines[line].empty() || lines[line][0] == '#') continue;
    const std::string where = fmt::format("{}:{}", file, line + 1);
    const std::vector<std::string> fields = split(lines[line], ',');
    if (fields.size() != header.size())
      fail(where, fmt::format("{} fields for {} columns", fields.size(), header.size()));
    for (std::size_t c = 0; c < header.size(); ++c)
      columns[header[c]].push_back(parse_number(fields[c], where));
  }
  PileArrays p;
  p.x = columns["x"], p.y = columns["y"], p.r = columns["r"];
  p.vx = columns["vx"], p.vy = columns["vy"], p.w = columns["w"], p.phi = columns["phi"];
  p.m = columns["m"];
  if (!box_length && !file_length)
    fail(file, "no box length: give one (--box-length) or a '# box_length = L' line");
  p.box_length = box_length ? *box_length : *file_length;
  p.density = density;
  return world_from_arrays(p, file);
}

void write_pile_csv(const std::filesystem::path& path, const World& world) {
  const Disks& d = world.disks;
  std::string out =
      "# unjam pile, SI units: x, y, r [m], vx, vy [m/s], w [rad/s], phi [rad], "
      "m [kg/m]\n# box_length = " +
      number(world.box.length) + "\nx,y,r,vx,vy,w,phi,m\n";
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double v[] = {d.x[i], d.y[i], d.r[i], d.vx[i], d.vy[i], d.w[i], d.phi[i], d.m[i]};
    for (std::size_t c = 0; c < std::size(v); ++c) {
      if (c) out += ',';
      append_round_trip(out, v[c]);
    }
    out += '\n';
  }
  write_file_atomically(path, out);
}

namespace {

struct LammpsBox {
  double xlo = NAN, xhi = NAN, ylo = NAN;
};

// The section starting after line `k` (its title), up to the next title: the non-empty lines.
std::vector<std::vector<std::string>> section(const std::vector<std::string>& lines, std::size_t& k,
                                              std::size_t count) {
  std::vector<std::vector<std::string>> rows;
  for (++k; k < lines.size() && rows.size() < count; ++k) {
    const std::string body = lines[k].substr(0, lines[k].find('#'));
    std::vector<std::string> words = split(body, ' ');
    if (!words.empty()) rows.push_back(std::move(words));
  }
  return rows;
}

// A LAMMPS file carries ρ, read back as m = ρπr² (in that order of operations): the ρ near
// m / (πr²) that gives m back exactly if one exists within a few ulps (always, for a pile read
// from a LAMMPS file or built from a density), so import → export → import is exact.
double density_of(double m, double r) {
  double rho = m / (kPi * r * r);
  for (int k = 0; k <= 4; ++k)
    for (double dir : {-1.0, 1.0}) {
      double trial = rho;
      for (int s = 0; s < k; ++s) trial = std::nextafter(trial, dir * INFINITY);
      if (trial * kPi * r * r == m) return trial;
    }
  return rho;
}

}  // namespace

World read_lammps_data(const std::filesystem::path& path) {
  const std::string file = path.string();
  const std::vector<std::string> lines = lines_of(path);
  std::size_t atoms = 0;
  LammpsBox box;
  std::map<long, std::vector<double>> atom_rows, velocity_rows;  // by atom id: ordered
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::string where = fmt::format("{}:{}", file, k + 1);
    const std::vector<std::string> w = split(lines[k].substr(0, lines[k].find('#')), ' ');
    if (w.empty()) continue;
    if (w.size() == 2 && w[1] == "atoms")
      atoms = static_cast<std::size_t>(parse_number(w[0], where));
    if (w.size() == 4 && w[2] == "xlo")
      box.xlo = parse_number(w[0], where), box.xhi = parse_number(w[1], where);
    if (w.size() == 4 && w[2] == "ylo") box.ylo = parse_number(w[0], where);
    const bool is_atoms = w[0] == "Atoms", is_velocities = w[0] == "Velocities";
    if (!is_atoms && !is_velocities) continue;
    if (is_atoms && lines[k].find('#') != std::string::npos &&
        lines[k].find("sphere") == std::string::npos)
      fail(where, "Atoms section is not atom_style sphere");
    const std::size_t title = k;
    for (const auto& row : section(lines, k, atoms)) {
      const std::string at = fmt::format("{}:{}", file, title + 1);
      if (row.size() < 7)
        fail(at, fmt::format("{} section: a line has {} fields, 7 expected", w[0], row.size()));
      std::vector<double> v;
      for (const std::string& s : row) v.push_back(parse_number(s, at));
      auto& rows = is_atoms ? atom_rows : velocity_rows;
      rows[static_cast<long>(v[0])] = v;
    }
    --k;
  }
  if (std::isnan(box.xlo) || std::isnan(box.ylo)) fail(file, "no 'xlo xhi' or 'ylo yhi' line");
  if (atom_rows.size() != atoms)
    fail(file, fmt::format("{} atoms declared, {} in the Atoms section", atoms, atom_rows.size()));
  PileArrays p;
  p.box_length = box.xhi - box.xlo;
  for (const auto& [id, v] : atom_rows) {  // id type diameter density x y z
    const double r = v[2] / 2;
    p.r.push_back(r);
    p.m.push_back(v[3] * kPi * r * r);
    p.x.push_back(v[4] - box.xlo);
    p.y.push_back(v[5] - box.ylo);
    if (const auto it = velocity_rows.find(id); it != velocity_rows.end()) {
      p.vx.push_back(it->second[1]);  // id vx vy vz wx wy wz
      p.vy.push_back(it->second[2]);
      p.w.push_back(it->second[6]);
    }
  }
  if (!velocity_rows.empty() && p.vx.size() != p.x.size())
    fail(file, "the Velocities section does not list every atom");
  return world_from_arrays(p, file);
}

void write_lammps_data(const std::filesystem::path& path, const World& world) {
  const Disks& d = world.disks;
  double top = 0, r_max = d.size() ? d.max_radius() : 0;
  for (std::size_t i = 0; i < d.size(); ++i) top = std::max(top, d.y[i] + d.r[i]);
  std::string out = "LAMMPS data file from unjam (units si, atom_style sphere, dimension 2)\n\n";
  out += fmt::format("{} atoms\n1 atom types\n\n", d.size());
  out += "0 " + number(world.box.length) + " xlo xhi\n0 " + number(top) + " ylo yhi\n" +
         number(-r_max) + " " + number(r_max) + " zlo zhi\n\nAtoms # sphere\n\n";
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double rho = density_of(d.m[i], d.r[i]);
    out += fmt::format("{} 1 {} {} {} {} 0\n", i + 1, number(2 * d.r[i]), number(rho),
                       number(d.x[i]), number(d.y[i]));
  }
  out += "\nVelocities\n\n";
  for (std::size_t i = 0; i < d.size(); ++i)
    out +=
        fmt::format("{} {} {} 0 0 0 {}\n", i + 1, number(d.vx[i]), number(d.vy[i]), number(d.w[i]));
  write_file_atomically(path, out);
}

void write_contacts_csv(const std::filesystem::path& path, const World& world, double h) {
  const ForceColumns f = force_columns(world.contacts, h);
  std::string out = "a,b,nx,ny,gap,mu,rn,rt,N,T,mobilisation,status\n";
  for (std::size_t k = 0; k < world.contacts.size(); ++k) {
    const Contact& c = world.contacts[k];
    out += fmt::format("{},{}", c.a, c.b);
    for (double v :
         {c.nx, c.ny, c.gap, c.mu, c.rn, c.rt, f.normal[k], f.tangential[k], f.mobilisation[k]}) {
      out += ',';
      append_round_trip(out, v);
    }
    out += fmt::format(",{}\n", static_cast<int>(c.status));
  }
  write_file_atomically(path, out);
}

}  // namespace unjam
