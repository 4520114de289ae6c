#include "drpack/io/exports.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "drpack/core/error.hpp"
#include "drpack/core/units.hpp"
#include "drpack/io/atomic_file.hpp"

namespace drpack {

ExportFormat parse_export_format(const std::string& name) {
  if (name == "csv") return ExportFormat::csv;
  if (name == "vtp" || name == "vtk") return ExportFormat::vtp;
  if (name == "lammps" || name == "liggghts") return ExportFormat::lammps;
  if (name == "yade") return ExportFormat::yade;
  throw InputError("format", fmt::format("'{}' is not one of csv, vtp, lammps, yade", name));
}

const char* extension(ExportFormat f) {
  switch (f) {
    case ExportFormat::csv:
      return ".csv";
    case ExportFormat::vtp:
      return ".vtp";
    case ExportFormat::lammps:
      return ".data";
    case ExportFormat::yade:
      return ".txt";
  }
  return "";
}

namespace {

int cn_of(const SpecimenData& s, std::size_t i) { return s.coordination.empty() ? 0 : s.coordination[i]; }

// What the text formats say of themselves in their header comment.
void write_header_comment(std::ostream& out, const SpecimenData& s, const char* columns) {
  fmt::print(out,
             "# drpack specimen: {} spheres; columns {}; SI units (m); particle density {} kg/m3\n"
             "# box 0..{:.17g} x 0..{:.17g} x 0..{:.17g} m (floor at z = 0)\n",
             s.radius.size(), columns, s.density, s.box.lx, s.box.ly, s.box.lz);
}

void write_csv(std::ostream& out, const SpecimenData& s) {
  write_header_comment(out, s, "x, y, z, r, cn");
  if (s.coordination.empty())
    out << "# cn: not computed for this file (0)\n";
  else
    fmt::print(
        out,
        "# cn: contacts with other spheres whose gap is at most {:.6g} m (measurement.cn_tolerance_dmin "
        "x d_min); wall contacts are not counted\n",
        s.cn_gap);
  out << "x,y,z,r,cn\n";
  for (std::size_t i = 0; i < s.radius.size(); ++i)
    fmt::print(out, "{:.17g},{:.17g},{:.17g},{:.17g},{}\n", s.position[i].x, s.position[i].y, s.position[i].z,
               s.radius[i], cn_of(s, i));
}

void write_vtp(std::ostream& out, const SpecimenData& s) {
  const std::size_t n = s.radius.size();
  fmt::print(out,
             "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
             "byte_order=\"LittleEndian\">\n<PolyData>\n<Piece NumberOfPoints=\"{}\" "
             "NumberOfVerts=\"{}\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
             n, n);
  out << "<PointData Scalars=\"radius\">\n<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
  for (double r : s.radius) fmt::print(out, "{:.17g}\n", r);
  out << "</DataArray>\n<DataArray type=\"Int32\" Name=\"cn\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) fmt::print(out, "{}\n", cn_of(s, i));
  out << "</DataArray>\n</PointData>\n<Points>\n<DataArray type=\"Float64\" "
         "NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& x : s.position) fmt::print(out, "{:.17g} {:.17g} {:.17g}\n", x.x, x.y, x.z);
  out << "</DataArray>\n</Points>\n";
  // One vertex cell per point: without cells ParaView's default view draws nothing.
  out << "<Verts>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) fmt::print(out, "{}\n", i);
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 1; i <= n; ++i) fmt::print(out, "{}\n", i);
  out << "</DataArray>\n</Verts>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

// Type 1: the spheres. Type 2 has no atoms: it is the walls' material, which LIGGGHTS's
// fix wall/gran needs as a type of its own (LAMMPS ignores it).
void write_lammps(std::ostream& out, const SpecimenData& s, int atom_types = 2) {
  fmt::print(
      out,
      "LAMMPS data file written by drpack (units si; atom_style sphere: id type diameter density x y z; "
      "type 2 is the walls' material)\n\n");
  fmt::print(out, "{} atoms\n{} atom types\n\n", s.radius.size(), atom_types);
  fmt::print(out, "0 {:.17g} xlo xhi\n0 {:.17g} ylo yhi\n0 {:.17g} zlo zhi\n\nAtoms # sphere\n\n", s.box.lx,
             s.box.ly, s.box.lz);
  for (std::size_t i = 0; i < s.radius.size(); ++i)
    fmt::print(out, "{} 1 {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", i + 1, 2.0 * s.radius[i], s.density,
               s.position[i].x, s.position[i].y, s.position[i].z);
  if (s.velocity.empty() || s.velocity.size() != s.radius.size()) return;
  out << "\nVelocities\n\n";
  const bool spin = s.angular_velocity.size() == s.radius.size();
  for (std::size_t i = 0; i < s.radius.size(); ++i) {
    const Vec3& v = s.velocity[i];
    const Vec3 w = spin ? s.angular_velocity[i] : Vec3{};
    fmt::print(out, "{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", i + 1, v.x, v.y, v.z, w.x, w.y,
               w.z);
  }
}

void write_yade(std::ostream& out, const SpecimenData& s) {
  write_header_comment(out, s, "x y z r (yade's ymport.text)");
  fmt::print(out, "# yade's default density is 1000 kg/m3: give the material density={}\n", s.density);
  for (std::size_t i = 0; i < s.radius.size(); ++i)
    fmt::print(out, "{:.17g} {:.17g} {:.17g} {:.17g}\n", s.position[i].x, s.position[i].y, s.position[i].z,
               s.radius[i]);
}

[[noreturn]] void bad_line(const std::string& path, int line, const std::string& why) {
  throw InputError(fmt::format("{}:{}", path, line), why);
}

// A number of a text file, the whole word. Unlike operator>>, it takes nan and inf (and an
// overflow as inf), so that validate_specimen refuses such a value with its reason, not as a
// malformed line.
bool parse_number(const std::string& word, double& v) {
  char* end = nullptr;
  v = std::strtod(word.c_str(), &end);
  return !word.empty() && end == word.c_str() + word.size();
}

bool read_number(std::istream& in, double& v) {
  std::string word;
  return in >> word && parse_number(word, v);
}

bool read_position(std::istream& in, Vec3& x) {
  return read_number(in, x.x) && read_number(in, x.y) && read_number(in, x.z);
}

// Both text formats are one sphere per line: x y z r, then (CSV only) cn.
SpecimenData read_sphere_lines(std::istream& in, const std::string& path, bool csv) {
  SpecimenData s;
  std::vector<int> lines;
  std::string line;
  int no = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++no;
    if (line.empty() || line[0] == '#') continue;
    if (csv && !header_seen) {  // the column names: the first line that is not a comment
      header_seen = true;
      continue;
    }
    if (csv) std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream row(line);
    Vec3 x;
    double r;
    if (!(read_position(row, x) && read_number(row, r)))
      bad_line(path, no, csv ? "expected x,y,z,r[,cn]" : "expected x y z r");
    s.position.push_back(x);
    s.radius.push_back(r);
    lines.push_back(no);
    if (!csv) continue;
    int cn = 0;
    row >> cn;
    s.coordination.push_back(cn);
  }
  validate_specimen(s, path, lines);
  return s;
}

SpecimenData read_lammps(std::istream& in, const std::string& path) {
  SpecimenData s;
  std::vector<int> lines;
  std::string line;
  int no = 0;
  std::size_t atoms = 0;
  bool in_atoms = false;
  while (std::getline(in, line)) {
    ++no;
    if (line.find("atoms") != std::string::npos && !in_atoms) {
      std::istringstream(line) >> atoms;
      continue;
    }
    double lo, hi;
    if (line.find("xlo xhi") != std::string::npos && std::istringstream(line) >> lo >> hi) s.box.lx = hi - lo;
    if (line.find("ylo yhi") != std::string::npos && std::istringstream(line) >> lo >> hi) s.box.ly = hi - lo;
    if (line.find("zlo zhi") != std::string::npos && std::istringstream(line) >> lo >> hi) s.box.lz = hi - lo;
    if (line.rfind("Atoms", 0) == 0) {
      in_atoms = true;
      continue;
    }
    if (!in_atoms || line.empty()) continue;
    std::istringstream row(line);
    long id, type;
    double d, rho;
    Vec3 x;
    if (!(row >> id >> type && read_number(row, d) && read_number(row, rho) && read_position(row, x)))
      bad_line(path, no, "expected id type diameter density x y z");
    s.position.push_back(x);
    s.radius.push_back(0.5 * d);
    s.density = rho;
    lines.push_back(no);
    if (s.position.size() == atoms) break;
  }
  if (s.position.size() != atoms)
    throw InputError(path, fmt::format("declares {} atoms but lists {}", atoms, s.position.size()));
  validate_specimen(s, path, lines);
  return s;
}

// Reads the ascii DataArray named `name` of a VTK XML file (as write_vtp writes it).
std::vector<double> vtp_array(const std::string& text, const std::string& name, const std::string& path) {
  const std::size_t at = name.empty() ? text.find("<Points>") : text.find("Name=\"" + name + "\"");
  if (at == std::string::npos) throw InputError(path, "no DataArray " + (name.empty() ? "Points" : name));
  const std::size_t begin = text.find('>', name.empty() ? text.find("<DataArray", at) : at) + 1;
  const std::size_t end = text.find("</DataArray>", begin);
  std::istringstream in(text.substr(begin, end - begin));
  std::vector<double> v;
  for (std::string word; in >> word;) {
    double x;
    if (!parse_number(word, x))
      throw InputError(
          path, fmt::format("DataArray {}: '{}' is not a number", name.empty() ? "Points" : name, word));
    v.push_back(x);
  }
  return v;
}

SpecimenData read_vtp(std::istream& in, const std::string& path) {
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto radius = vtp_array(text, "radius", path), cn = vtp_array(text, "cn", path),
             points = vtp_array(text, "", path);
  if (points.size() != 3 * radius.size() || cn.size() != radius.size())
    throw InputError(path, "the radius, cn and Points arrays differ in length");
  SpecimenData s;
  s.radius = radius;
  for (std::size_t i = 0; i < radius.size(); ++i) {
    s.position.push_back({points[3 * i], points[3 * i + 1], points[3 * i + 2]});
    if (!(std::abs(cn[i]) < 1e6))  // NaN too: the cast below would be undefined
      throw InputError(fmt::format("{} (particle {})", path, i), "the cn is not a count");
    s.coordination.push_back(static_cast<int>(cn[i]));
  }
  validate_specimen(s, path);
  return s;
}

}  // namespace

void validate_specimen(const SpecimenData& s, const std::string& source, std::span<const int> lines) {
  if (s.radius.empty()) throw InputError(source, "the file holds no spheres");
  if (s.position.size() != s.radius.size())
    throw InputError(source, fmt::format("{} positions but {} radii", s.position.size(), s.radius.size()));
  const auto sphere = [&](std::size_t i) {
    if (i < lines.size()) return fmt::format("{}:{}", source, lines[i]);
    return fmt::format("{} (particle {})", source, i);
  };
  for (std::size_t i = 0; i < s.radius.size(); ++i) {
    const Vec3& x = s.position[i];
    if (!(std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z)))
      throw InputError(sphere(i),
                       fmt::format("the position must be finite, not ({}, {}, {})", x.x, x.y, x.z));
    if (!(std::isfinite(s.radius[i]) && s.radius[i] > 0.0))
      throw InputError(sphere(i), fmt::format("the radius must be finite and > 0, not {} m", s.radius[i]));
  }
}

namespace {
// A periodic cell's spheres as other codes expect them, inside the cell: between the engine's
// wraps a sphere strays out through a face by up to half a skin.
const SpecimenData& in_cell(const SpecimenData& s, SpecimenData& wrapped) {
  if (!s.box.periodic_cell().active()) return s;
  wrapped = s;
  for (Vec3& x : wrapped.position) x = s.box.periodic_cell().wrap(x);
  return wrapped;
}
}  // namespace

void write_specimen(const std::string& path, const SpecimenData& given, ExportFormat format) {
  SpecimenData wrapped;
  const SpecimenData& s = in_cell(given, wrapped);
  write_atomically(path, [&](std::ostream& out) {
    switch (format) {
      case ExportFormat::csv:
        write_csv(out, s);
        break;
      case ExportFormat::vtp:
        write_vtp(out, s);
        break;
      case ExportFormat::lammps:
        write_lammps(out, s);
        break;
      case ExportFormat::yade:
        write_yade(out, s);
        break;
    }
  });
}

void write_lammps_data(const std::string& path, const SpecimenData& s, int atom_types) {
  SpecimenData wrapped;
  write_atomically(path, [&](std::ostream& out) { write_lammps(out, in_cell(s, wrapped), atom_types); });
}

SpecimenData read_specimen(const std::string& path, ExportFormat format) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open the specimen file");
  switch (format) {
    case ExportFormat::csv:
      return read_sphere_lines(in, path, true);
    case ExportFormat::lammps:
      return read_lammps(in, path);
    case ExportFormat::yade:
      return read_sphere_lines(in, path, false);
    case ExportFormat::vtp:
      return read_vtp(in, path);
  }
  throw InputError("format", "unknown format");
}

}  // namespace drpack
