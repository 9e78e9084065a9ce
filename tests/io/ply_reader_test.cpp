// read_ply_vertices: our own binary files, ascii files from other tools, and broken files.
#include <gtest/gtest.h>

#include "io/outputs.hpp"
#include "io_test_util.hpp"

namespace hf::io {
namespace {

eval::Mesh tetrahedron() {
  eval::Mesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1.5f}};
  m.normals = {{-1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  return m;
}

TEST(PlyReader, ReadsBackWhatWritePlyWrote) {
  test::TempDir dir("ply");
  const eval::Mesh m = tetrahedron();
  write_ply(dir.str("m.ply"), m);
  const eval::Mesh back = read_ply_vertices(dir.str("m.ply"));
  ASSERT_EQ(back.vertices.size(), 4u);
  ASSERT_EQ(back.normals.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(back.vertices[i], m.vertices[i]);
    EXPECT_EQ(back.normals[i], m.normals[i]);
  }
}

TEST(PlyReader, ReadsAsciiWithExtraPropertiesAndDoubles) {
  test::TempDir dir("ply");
  std::ofstream(dir.str("a.ply")) << "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
                                     "property double z\nproperty uchar red\nelement face 0\n"
                                     "property list uchar int vertex_indices\nend_header\n"
                                     "1.5 -2 3 255\n0.25 0.5 0.75 0\n";
  const eval::Mesh m = read_ply_vertices(dir.str("a.ply"));
  ASSERT_EQ(m.vertices.size(), 2u);
  EXPECT_EQ(m.vertices[0], Eigen::Vector3f(1.5f, -2, 3));
  EXPECT_EQ(m.vertices[1], Eigen::Vector3f(0.25f, 0.5f, 0.75f));
  EXPECT_TRUE(m.normals.empty());
}

TEST(PlyReader, BrokenFilesNameThemselves) {
  test::TempDir dir("ply");
  write_ply(dir.str("good.ply"), tetrahedron());
  std::ifstream in(dir.str("good.ply"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(dir.str("cut.ply"), std::ios::binary) << bytes.substr(0, bytes.size() - 80);
  std::ofstream(dir.str("magic.ply")) << "not a ply\n";
  std::ofstream(dir.str("noend.ply")) << "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n";
  std::ofstream(dir.str("noxyz.ply")) << "ply\nformat ascii 1.0\nelement vertex 1\nproperty float q\nend_header\n1\n";
  std::ofstream(dir.str("big.ply")) << "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty float x\nend_header\n";
  for (const char* name : {"cut.ply", "magic.ply", "noend.ply", "noxyz.ply", "big.ply", "missing.ply"}) {
    try {
      read_ply_vertices(dir.str(name));
      ADD_FAILURE() << name << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

// A header claiming more vertices than the file can hold is a truncated file, not an attempt to
// allocate them all (fuzz/ply_fuzz.cpp found 4e34 vertices reserved: std::length_error).
TEST(PlyReader, AHugeVertexCountIsTruncationNotAnAllocation) {
  test::TempDir dir("ply_huge");
  const std::string header = "ply\nformat FMT 1.0\nelement vertex 42222222222222222222222222222222222\n"
                             "property float x\nproperty float y\nproperty float z\nend_header\n";
  for (const char* fmt : {"ascii", "binary_little_endian"}) {
    std::string h = header;
    h.replace(h.find("FMT"), 3, fmt);
    std::ofstream(dir.str("huge.ply"), std::ios::binary) << h << "1 0 0\n";
    EXPECT_TRUE(test::fails_naming([&] { read_ply_vertices(dir.str("huge.ply")); }, {"huge.ply"})) << fmt;
  }
  std::ofstream(dir.str("many.ply"), std::ios::binary)
      << "ply\nformat ascii 1.0\nelement vertex 4000000000000000000\nproperty float x\nproperty float y\n"
         "property float z\nend_header\n1 0 0\n";
  EXPECT_TRUE(test::fails_naming([&] { read_ply_vertices(dir.str("many.ply")); }, {"many.ply", "PLY ends after 1"}));
}

}  // namespace
}  // namespace hf::io
