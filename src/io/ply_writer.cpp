// Binary little-endian PLY writer for triangle meshes (positions, normals, faces).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "io/outputs.hpp"

namespace hf::io {
namespace {

// PLY binary_little_endian wants little-endian bytes whatever the host; append them explicitly.
void push_u32(std::vector<uint8_t>& buf, uint32_t v) {
  for (int k = 0; k < 4; ++k) buf.push_back(static_cast<uint8_t>(v >> (8 * k)));
}
void push_f32(std::vector<uint8_t>& buf, float f) {
  uint32_t v;
  std::memcpy(&v, &f, 4);
  push_u32(buf, v);
}

}  // namespace

void write_ply(const std::string& path, const eval::Mesh& mesh) {
  const size_t nv = mesh.vertices.size();
  if (mesh.normals.size() != nv)
    throw InputError("cannot write PLY file '" + path + "': mesh has " + std::to_string(nv) + " vertices but " +
                     std::to_string(mesh.normals.size()) + " normals");
  if (nv > static_cast<size_t>(INT32_MAX))
    throw InputError("cannot write PLY file '" + path + "': " + std::to_string(nv) + " vertices exceed int indices");
  for (size_t f = 0; f < mesh.triangles.size(); ++f)
    for (uint32_t id : mesh.triangles[f])
      if (id >= nv)
        throw InputError("cannot write PLY file '" + path + "': triangle " + std::to_string(f) + " uses vertex " +
                         std::to_string(id) + " of " + std::to_string(nv));

  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!file) throw InputError("cannot write PLY file '" + path + "': " + std::strerror(errno));

  const std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment written by hlsfusion\nelement vertex " + std::to_string(nv) +
      "\nproperty float x\nproperty float y\nproperty float z\n"
      "property float nx\nproperty float ny\nproperty float nz\n"
      "element face " +
      std::to_string(mesh.triangles.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  bool ok = std::fwrite(header.data(), 1, header.size(), file.get()) == header.size();

  // Written in blocks so a million-vertex mesh needs neither one huge buffer nor a call per value.
  std::vector<uint8_t> buf;
  constexpr size_t kBlock = 1 << 16;
  auto flush = [&] {
    // An empty mesh leaves buf empty, and fwrite's pointer must not be null even for 0 bytes.
    if (buf.empty()) return;
    ok = ok && std::fwrite(buf.data(), 1, buf.size(), file.get()) == buf.size();
    buf.clear();
  };
  for (size_t i = 0; i < nv && ok; ++i) {
    for (int k = 0; k < 3; ++k) push_f32(buf, mesh.vertices[i][k]);
    for (int k = 0; k < 3; ++k) push_f32(buf, mesh.normals[i][k]);
    if (buf.size() >= kBlock) flush();
  }
  for (size_t f = 0; f < mesh.triangles.size() && ok; ++f) {
    buf.push_back(3);
    for (uint32_t id : mesh.triangles[f]) push_u32(buf, id);
    if (buf.size() >= kBlock) flush();
  }
  flush();
  const int close_rc = std::fclose(file.release());
  if (!ok || close_rc != 0) throw InputError("cannot write PLY file '" + path + "': " + std::strerror(errno));
}

}  // namespace hf::io
