#pragma once
// VTK XML image data (.vti) for ParaView: cell data, raw binary appended, 64-bit headers.
// read_vti() reads back what write_vti() writes (tests, and restarts from a frame).
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "dfsi/grid/field.hpp"
#include "dfsi/grid/grid.hpp"
#include "dfsi/io/files.hpp"

namespace dfsi::io {

template <int dim, class Real = double>
class VtiWriter {
 public:
  explicit VtiWriter(const grid::Grid<dim, Real>& g) : grid_(g) {}

  VtiWriter& add(const std::string& name, const grid::Field<dim, Real>& f) {
    arrays_.push_back({name, 1, {&f}});
    return *this;
  }
  VtiWriter& add(const std::string& name, const grid::VectorField<dim, Real>& v) {
    Array a{name, 3, {}};
    for (int c = 0; c < dim; ++c) a.components.push_back(&v[c]);
    arrays_.push_back(a);
    return *this;
  }
  void clear() { arrays_.clear(); }

  void write(const std::filesystem::path& path, double time = 0) const {
    write_atomically(
        path, [&](std::ostream& out) { write_to(out, time); }, true);
  }

 private:
  struct Array {
    std::string name;
    int ncomp;
    std::vector<const grid::Field<dim, Real>*> components;
  };

  void write_to(std::ostream& out, double time) const {
    const std::ptrdiff_t cells = grid_.cell_count();
    int n[3] = {1, 1, 1};
    double h[3] = {1, 1, 1}, o[3] = {0, 0, 0};
    for (int d = 0; d < dim; ++d) {
      n[d] = grid_.cells(d);
      h[d] = grid_.spacing(d);
      o[d] = grid_.lower(d);
    }
    if (dim == 2) h[2] = h[0];
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" "
           "header_type=\"UInt64\">\n"
        << fmt::format(
               "  <ImageData WholeExtent=\"0 {} 0 {} 0 {}\" Origin=\"{} {} {}\" "
               "Spacing=\"{} {} {}\">\n",
               n[0], n[1], dim == 3 ? n[2] : 0, o[0], o[1], o[2], h[0], h[1], h[2])
        << "    <FieldData>\n      <DataArray type=\"Float64\" Name=\"TimeValue\" "
           "NumberOfTuples=\"1\" format=\"ascii\">"
        << fmt::format("{:.17g}", time) << "</DataArray>\n    </FieldData>\n"
        << fmt::format("    <Piece Extent=\"0 {} 0 {} 0 {}\">\n      <CellData>\n", n[0], n[1], dim == 3 ? n[2] : 0);
    std::uint64_t offset = 0;
    for (const Array& a : arrays_) {
      out << fmt::format(
          "        <DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"{}\" "
          "format=\"appended\" offset=\"{}\"/>\n",
          a.name, a.ncomp, offset);
      offset += sizeof(std::uint64_t) + sizeof(double) * a.ncomp * cells;
    }
    out << "      </CellData>\n    </Piece>\n  </ImageData>\n"
        << "  <AppendedData encoding=\"raw\">\n   _";
    std::vector<double> buffer;
    for (const Array& a : arrays_) {
      buffer.assign(std::size_t(a.ncomp * cells), 0.0);
      std::size_t m = 0;
      for_each_cell(grid_.box(), [&](int i, int j, int k) {
        for (int c = 0; c < a.ncomp; ++c)
          buffer[m * a.ncomp + c] = c < int(a.components.size()) ? double((*a.components[c])(i, j, k)) : 0.0;
        ++m;
      });
      const std::uint64_t bytes = buffer.size() * sizeof(double);
      out.write(reinterpret_cast<const char*>(&bytes), sizeof bytes);
      out.write(reinterpret_cast<const char*>(buffer.data()), std::streamsize(bytes));
    }
    out << "\n  </AppendedData>\n</VTKFile>\n";
  }

  grid::Grid<dim, Real> grid_;
  std::vector<Array> arrays_;
};

// What a .vti file holds: extents, the time value, and each cell array (components interleaved).
struct VtiData {
  std::array<int, 3> cells{1, 1, 1};
  double time = 0;
  std::map<std::string, std::vector<double>> arrays;
  std::map<std::string, int> components;
};

inline VtiData read_vti(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("vti: cannot open {}", path.string());
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto attribute = [&](std::size_t from, const std::string& key) {
    const std::size_t at = text.find(key + "=\"", from);
    if (at == std::string::npos) fail("vti: {} has no attribute {}", path.string(), key);
    const std::size_t start = at + key.size() + 2;
    return text.substr(start, text.find('"', start) - start);
  };
  VtiData data;
  std::istringstream extent(attribute(0, "WholeExtent"));
  for (int d = 0; d < 3; ++d) {
    int lo = 0, hi = 0;
    extent >> lo >> hi;
    data.cells[d] = std::max(1, hi - lo);
  }
  const std::size_t t = text.find("Name=\"TimeValue\"");
  if (t != std::string::npos) data.time = std::stod(text.substr(text.find('>', t) + 1));
  const std::size_t raw = text.find("encoding=\"raw\"");
  if (raw == std::string::npos) fail("vti: {} has no raw appended data", path.string());
  const std::size_t base = text.find('_', raw) + 1;
  const std::size_t cells = std::size_t(data.cells[0]) * data.cells[1] * data.cells[2];
  for (std::size_t at = text.find("<DataArray", t == std::string::npos ? 0 : t + 1); at != std::string::npos && at < raw;
       at = text.find("<DataArray", at + 1)) {
    const std::string name = attribute(at, "Name");
    const int ncomp = std::stoi(attribute(at, "NumberOfComponents"));
    const std::size_t offset = std::stoull(attribute(at, "offset"));
    std::uint64_t bytes = 0;
    if (base + offset + sizeof bytes > text.size()) fail("vti: {} is truncated", path.string());
    std::memcpy(&bytes, text.data() + base + offset, sizeof bytes);
    if (bytes != cells * ncomp * sizeof(double) || base + offset + sizeof bytes + bytes > text.size())
      fail("vti: array {} of {} has {} bytes, expected {}", name, path.string(), bytes, cells * ncomp * sizeof(double));
    std::vector<double> values(cells * ncomp);
    std::memcpy(values.data(), text.data() + base + offset + sizeof bytes, bytes);
    data.arrays[name] = std::move(values);
    data.components[name] = ncomp;
  }
  return data;
}

}  // namespace dfsi::io
