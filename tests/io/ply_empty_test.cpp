// An empty mesh (a run that integrated nothing) is a valid PLY: UBSan once caught the writer
// passing a null buffer to fwrite for it.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/outputs.hpp"

namespace hf::io {
namespace {

TEST(PlyWriter, EmptyMeshIsAValidFile) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("hf_empty_" + std::to_string(::getpid()) + ".ply")).string();
  write_ply(path, eval::Mesh{});
  const eval::Mesh back = read_ply_vertices(path);
  std::filesystem::remove(path);
  EXPECT_TRUE(back.vertices.empty());
}

}  // namespace
}  // namespace hf::io
