// PLY vertex reader (ascii and binary_little_endian), enough to score a mesh written by this or
// another tool: the vertex element must come first; faces are not needed for vertex-based scores.
#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>

#include "io/outputs.hpp"

namespace hf::io {
namespace {

struct Property {
  std::string name;
  int bytes = 0;
  char kind = 'f';  // 'f' float, 'i' signed, 'u' unsigned
};

Property scalar_property(const std::string& type, const std::string& name, const std::string& path) {
  static const struct { const char* names[2]; int bytes; char kind; } kTypes[] = {
      {{"char", "int8"}, 1, 'i'},    {{"uchar", "uint8"}, 1, 'u'},  {{"short", "int16"}, 2, 'i'},
      {{"ushort", "uint16"}, 2, 'u'}, {{"int", "int32"}, 4, 'i'},    {{"uint", "uint32"}, 4, 'u'},
      {{"float", "float32"}, 4, 'f'}, {{"double", "float64"}, 8, 'f'}};
  for (const auto& t : kTypes)
    if (type == t.names[0] || type == t.names[1]) return {name, t.bytes, t.kind};
  throw InputError(path + ": unsupported PLY property type '" + type + "'");
}

double decode(const unsigned char* p, const Property& prop) {
  switch (prop.kind) {
    case 'f': {
      if (prop.bytes == 4) { float f; std::memcpy(&f, p, 4); return f; }
      double d; std::memcpy(&d, p, 8); return d;
    }
    case 'u': { uint64_t v = 0; std::memcpy(&v, p, prop.bytes); return static_cast<double>(v); }
    default: {
      int64_t v = 0;
      std::memcpy(&v, p, prop.bytes);
      const int shift = 64 - 8 * prop.bytes;
      return static_cast<double>((v << shift) >> shift);  // sign-extend
    }
  }
}

}  // namespace

eval::Mesh read_ply_vertices(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open PLY file");
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0) throw InputError(path + ": not a PLY file (no 'ply' magic)");
  std::string format;
  size_t vertex_count = 0;
  bool in_vertex = false, seen_vertex = false, first_element = true;
  std::vector<Property> props;
  while (true) {
    if (!std::getline(in, line)) throw InputError(path + ": PLY header has no end_header");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    if (word == "format") {
      ls >> format;
    } else if (word == "element") {
      std::string name;
      long long count = -1;
      ls >> name >> count;
      if (count < 0) throw InputError(path + ": malformed PLY element line '" + line + "'");
      in_vertex = name == "vertex";
      if (in_vertex) {
        if (!first_element) throw InputError(path + ": the vertex element must come first in the PLY file");
        vertex_count = static_cast<size_t>(count);
        seen_vertex = true;
      }
      first_element = false;
    } else if (word == "property" && in_vertex) {
      std::string type, name;
      ls >> type >> name;
      if (type == "list") throw InputError(path + ": list properties on vertices are not supported");
      props.push_back(scalar_property(type, name, path));
    } else if (word == "end_header") {
      break;
    }
  }
  if (!seen_vertex) throw InputError(path + ": PLY file has no vertex element");
  if (format != "ascii" && format != "binary_little_endian")
    throw InputError(path + ": PLY format '" + format + "' is not supported (ascii or binary_little_endian)");
  int ix = -1, iy = -1, iz = -1, inx = -1, iny = -1, inz = -1;
  size_t stride = 0;
  for (size_t i = 0; i < props.size(); ++i) {
    const std::string& n = props[i].name;
    const int k = static_cast<int>(i);
    if (n == "x") ix = k; else if (n == "y") iy = k; else if (n == "z") iz = k;
    else if (n == "nx") inx = k; else if (n == "ny") iny = k; else if (n == "nz") inz = k;
    stride += props[i].bytes;
  }
  if (ix < 0 || iy < 0 || iz < 0) throw InputError(path + ": PLY vertices have no x, y, z properties");
  const bool normals = inx >= 0 && iny >= 0 && inz >= 0;

  // The header's count is not trusted for the allocation (fuzz/ply_fuzz.cpp found a count of
  // 4e34 reserved at once): every vertex takes at least one byte of what is left of the file.
  const std::streampos body = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streamoff left = in.tellg() - body;
  in.seekg(body);
  eval::Mesh mesh;
  mesh.vertices.reserve(std::min(vertex_count, static_cast<size_t>(std::max<std::streamoff>(left, 0))));
  std::vector<double> values(props.size());
  std::vector<unsigned char> row(stride);
  for (size_t v = 0; v < vertex_count; ++v) {
    if (format == "ascii") {
      if (!std::getline(in, line)) throw InputError(path + ": PLY ends after " + std::to_string(v) + " of " + std::to_string(vertex_count) + " vertices");
      std::istringstream ls(line);
      for (double& x : values)
        if (!(ls >> x)) throw InputError(path + ": malformed PLY vertex " + std::to_string(v) + ": '" + line + "'");
    } else {
      if (!in.read(reinterpret_cast<char*>(row.data()), static_cast<std::streamsize>(stride)))
        throw InputError(path + ": PLY is truncated after " + std::to_string(v) + " of " + std::to_string(vertex_count) + " vertices");
      size_t off = 0;
      for (size_t i = 0; i < props.size(); ++i) {
        values[i] = decode(row.data() + off, props[i]);
        off += props[i].bytes;
      }
    }
    const Eigen::Vector3f p(static_cast<float>(values[ix]), static_cast<float>(values[iy]), static_cast<float>(values[iz]));
    if (!p.allFinite()) throw InputError(path + ": PLY vertex " + std::to_string(v) + " is not finite");
    mesh.vertices.push_back(p);
    if (normals)
      mesh.normals.emplace_back(static_cast<float>(values[inx]), static_cast<float>(values[iny]), static_cast<float>(values[inz]));
  }
  return mesh;
}

}  // namespace hf::io
