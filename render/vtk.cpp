#include "render/vtk.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <system_error>

#include "core/error.hpp"

namespace gyro::render {

static_assert(std::endian::native == std::endian::little, "the VTK files are written little endian");

namespace fs = std::filesystem;

VtkSurface surface_from_mesh(const Mesh& mesh, int part, double merge_distance) {
  VtkSurface s;
  std::map<std::array<long long, 3>, int> index;
  std::array<int, 3> tri{};
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const auto& p = mesh.positions[v];
    const std::array<long long, 3> key{std::llround(p[0] / merge_distance),
                                       std::llround(p[1] / merge_distance),
                                       std::llround(p[2] / merge_distance)};
    const auto [it, fresh] = index.try_emplace(key, int(s.points.size()));
    if (fresh) s.points.push_back(p);
    tri[v % 3] = it->second;
    if (v % 3 == 2 && tri[0] != tri[1] && tri[1] != tri[2] && tri[0] != tri[2]) {  // drop collapsed ones
      s.triangles.push_back(tri);
      s.part.push_back(part);
    }
  }
  return s;
}

void append_surface(VtkSurface& a, const VtkSurface& b) {
  const int offset = int(a.points.size());
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  for (const auto& t : b.triangles) a.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  a.part.insert(a.part.end(), b.part.begin(), b.part.end());
}

VtkSurface disc_surface(const std::array<double, 3>& centre, const std::array<double, 3>& e1,
                        const std::array<double, 3>& e2, int segments, int part) {
  VtkSurface s;
  s.points.push_back({float(centre[0]), float(centre[1]), float(centre[2])});
  for (int n = 0; n < segments; ++n) {
    const double a = 2 * std::numbers::pi * n / segments, c = std::cos(a), sn = std::sin(a);
    s.points.push_back({float(centre[0] + c * e1[0] + sn * e2[0]), float(centre[1] + c * e1[1] + sn * e2[1]),
                        float(centre[2] + c * e1[2] + sn * e2[2])});
  }
  for (int n = 0; n < segments; ++n) {
    s.triangles.push_back({0, 1 + n, 1 + (n + 1) % segments});
    s.part.push_back(part);
  }
  return s;
}

namespace {

/// The XML head and the raw appended blocks, each preceded by its byte count (UInt64).
class AppendedFile {
 public:
  /// Adds a block; returns the offset the XML's DataArray names.
  template <class T>
  std::uint64_t add(const std::vector<T>& data) {
    const std::uint64_t offset = blocks_.size(), bytes = data.size() * sizeof(T);
    const auto* p = reinterpret_cast<const char*>(&bytes);
    blocks_.insert(blocks_.end(), p, p + sizeof bytes);
    const auto* d = reinterpret_cast<const char*>(data.data());
    blocks_.insert(blocks_.end(), d, d + bytes);
    return offset;
  }
  void write(const fs::path& file, const std::string& head, const std::string& tail) const {
    const fs::path tmp = file.parent_path() / ("." + file.filename().string() + ".tmp");
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw core::ConfigError("cannot write " + file.string() + ": cannot open " + tmp.string());
      out << head << "  <AppendedData encoding=\"raw\">\n   _";
      out.write(blocks_.data(), std::streamsize(blocks_.size()));
      out << "\n  </AppendedData>\n" << tail;
      out.close();
      if (!out) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw core::ConfigError("cannot write " + file.string() + " (" + std::to_string(blocks_.size()) +
                                " bytes of data): the disk may be full or the folder not writable");
      }
    }
    std::error_code ec;
    fs::rename(tmp, file, ec);
    if (ec)
      throw core::ConfigError("cannot rename " + tmp.string() + " to " + file.string() + ": " + ec.message());
  }

 private:
  std::vector<char> blocks_;
};

std::string data_array(const char* type, const std::string& name, int components, std::uint64_t offset) {
  std::ostringstream s;
  s << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\""
    << components << "\" format=\"appended\" offset=\"" << offset << "\"/>\n";
  return s.str();
}

const char* kHead = "<?xml version=\"1.0\"?>\n";
const char* kFileAttributes = "version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\"";

void write_text_atomic(const fs::path& file, const std::string& text) {
  const fs::path tmp = file.parent_path() / ("." + file.filename().string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw core::ConfigError("cannot write " + file.string() +
                              ": the disk may be full or the folder not writable");
    }
  }
  std::error_code ec;
  fs::rename(tmp, file, ec);
  if (ec)
    throw core::ConfigError("cannot rename " + tmp.string() + " to " + file.string() + ": " + ec.message());
}
}  // namespace

void write_vti(const fs::path& file, const VtkImage& image) {
  const auto& n = image.dims;
  if (n[0] < 1 || n[1] < 1 || n[2] < 1)
    throw core::ConfigError("write_vti " + file.string() + ": empty image");
  const std::size_t points = std::size_t(n[0]) * n[1] * n[2];
  AppendedFile data;
  std::ostringstream xml;
  xml.precision(9);
  const std::string extent =
      "0 " + std::to_string(n[0] - 1) + " 0 " + std::to_string(n[1] - 1) + " 0 " + std::to_string(n[2] - 1);
  xml << kHead << "<VTKFile type=\"ImageData\" " << kFileAttributes << ">\n"
      << "  <ImageData WholeExtent=\"" << extent << "\" Origin=\"" << image.origin[0] << " "
      << image.origin[1] << " " << image.origin[2] << "\" Spacing=\"" << image.spacing << " " << image.spacing
      << " " << image.spacing << "\" Direction=\"1 0 0 0 1 0 0 0 1\">\n"
      << "    <Piece Extent=\"" << extent << "\">\n      <PointData>\n";
  for (const VtkArray& a : image.point_data) {
    if (a.components < 1 || a.values.size() != points * std::size_t(a.components))
      throw core::ConfigError("write_vti " + file.string() + ": array " + a.name + " holds " +
                              std::to_string(a.values.size()) + " values for " + std::to_string(points) +
                              " points × " + std::to_string(a.components));
    xml << data_array("Float32", a.name, a.components, data.add(a.values));
  }
  xml << "      </PointData>\n    </Piece>\n  </ImageData>\n";
  data.write(file, xml.str(), "</VTKFile>\n");
}

void write_vtp(const fs::path& file, const VtkSurface& s) {
  if (s.part.size() != s.triangles.size())
    throw core::ConfigError("write_vtp " + file.string() + ": one part number per triangle");
  std::vector<float> points;
  points.reserve(3 * s.points.size());
  for (const auto& p : s.points) points.insert(points.end(), p.begin(), p.end());
  std::vector<std::int32_t> connectivity, offsets, part(s.part.begin(), s.part.end());
  for (const auto& t : s.triangles) {
    for (int v : t) {
      if (v < 0 || std::size_t(v) >= s.points.size())
        throw core::ConfigError("write_vtp " + file.string() + ": a triangle names point " +
                                std::to_string(v));
      connectivity.push_back(v);
    }
    offsets.push_back(std::int32_t(connectivity.size()));
  }
  AppendedFile data;
  std::ostringstream xml;
  xml << kHead << "<VTKFile type=\"PolyData\" " << kFileAttributes << ">\n  <PolyData>\n"
      << "    <Piece NumberOfPoints=\"" << s.points.size() << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" "
      << "NumberOfStrips=\"0\" NumberOfPolys=\"" << s.triangles.size() << "\">\n"
      << "      <Points>\n"
      << data_array("Float32", "Points", 3, data.add(points)) << "      </Points>\n"
      << "      <CellData Scalars=\"part\">\n"
      << data_array("Int32", "part", 1, data.add(part)) << "      </CellData>\n"
      << "      <Polys>\n"
      << data_array("Int32", "connectivity", 1, data.add(connectivity))
      << data_array("Int32", "offsets", 1, data.add(offsets)) << "      </Polys>\n"
      << "    </Piece>\n  </PolyData>\n";
  data.write(file, xml.str(), "</VTKFile>\n");
}

void write_pvd(const fs::path& file, const std::vector<PvdEntry>& entries) {
  std::ostringstream xml;
  xml.precision(9);
  xml << kHead
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const PvdEntry& e : entries)
    xml << "    <DataSet timestep=\"" << e.time_s << "\" group=\"\" part=\"" << e.part << "\" file=\""
        << e.file << "\"/>\n";
  xml << "  </Collection>\n</VTKFile>\n";
  write_text_atomic(file, xml.str());
}

}  // namespace gyro::render
