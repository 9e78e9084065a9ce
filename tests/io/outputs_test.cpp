// PLY writer, shaded renders and the trajectory plot.
#include "io/outputs.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <queue>
#include <sstream>

#include "hlsfusion/kernels.hpp"

namespace hf::io {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::path(::testing::TempDir()) / ("hf_outputs_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

eval::Mesh two_triangles() {
  eval::Mesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1.5f, -2.25f, 3.125f}};
  m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0.6f, 0, 0.8f}};
  m.triangles = {{0, 1, 2}, {1, 3, 2}};
  return m;
}

template <class T>
T read_le(const std::string& bytes, size_t& pos) {
  // Bytes in file order are little-endian; assemble explicitly so the test holds on any host.
  uint32_t v = 0;
  for (size_t k = 0; k < sizeof(T); ++k) v |= static_cast<uint32_t>(static_cast<uint8_t>(bytes[pos + k])) << (8 * k);
  pos += sizeof(T);
  T out;
  std::memcpy(&out, &v, sizeof(T));
  return out;
}

TEST(WritePly, HeaderAndBinaryBodyRoundTrip) {
  const eval::Mesh m = two_triangles();
  const std::string path = temp_path("mesh.ply");
  write_ply(path, m);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string end = "end_header\n";
  const size_t body = bytes.find(end);
  ASSERT_NE(body, std::string::npos);
  std::istringstream header(bytes.substr(0, body));
  std::vector<std::string> lines;
  for (std::string l; std::getline(header, l);)
    if (l.rfind("comment", 0) != 0) lines.push_back(l);
  const std::vector<std::string> expected = {"ply",
                                             "format binary_little_endian 1.0",
                                             "element vertex 4",
                                             "property float x",
                                             "property float y",
                                             "property float z",
                                             "property float nx",
                                             "property float ny",
                                             "property float nz",
                                             "element face 2",
                                             "property list uchar int vertex_indices"};
  EXPECT_EQ(lines, expected);
  size_t pos = body + end.size();
  ASSERT_EQ(bytes.size() - pos, 4 * 24u + 2 * 13u);
  for (size_t v = 0; v < 4; ++v) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(read_le<float>(bytes, pos), m.vertices[v][k]);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(read_le<float>(bytes, pos), m.normals[v][k]);
  }
  for (const auto& t : m.triangles) {
    EXPECT_EQ(static_cast<uint8_t>(bytes[pos++]), 3);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(read_le<int32_t>(bytes, pos), static_cast<int32_t>(t[k]));
  }
  std::filesystem::remove(path);
}

TEST(WritePly, ErrorsNameThePath) {
  const std::string bad = "/nonexistent_hf_dir/sub/mesh.ply";
  try {
    write_ply(bad, two_triangles());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  eval::Mesh m = two_triangles();
  m.normals.pop_back();
  EXPECT_THROW(write_ply(temp_path("bad.ply"), m), InputError);
  m = two_triangles();
  m.triangles[1][2] = 4;
  EXPECT_THROW(write_ply(temp_path("bad.ply"), m), InputError);
}

/// A pinhole view of the plane z = 2 from the origin, with an invalid square in the middle.
struct PlaneView {
  int w = 64, h = 48;
  Image<Vec3f> vertex{w, h}, normal{w, h};
  explicit PlaneView(float nz) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        vertex(x, y) = {(x - 31.5f) / 40 * 2, (y - 23.5f) / 40 * 2, 2};
        normal(x, y) = {0, 0, nz};
        if (x >= 4 && x < 8 && y >= 4 && y < 8) normal(x, y) = {kInvalidNormal, 0, 0};
      }
  }
};

int brightness(const Rgb8& c) { return c.r + c.g + c.b; }

TEST(Shade, HeadLightOnAPlane) {
  const PlaneView v(-1);
  const Image<Rgb8> img = shade(v.vertex, v.normal, Eigen::Vector3f::Zero());
  ASSERT_EQ(img.width, v.w);
  ASSERT_EQ(img.height, v.h);
  // Centre: normal straight at the camera, full light (0.15 + 0.85 = 1) of the surface colour.
  const Rgb8 centre = img(31, 23);
  EXPECT_GT(centre.r, 200);
  EXPECT_GE(centre.r, centre.g);  // warm grey: r >= g >= b, all close
  EXPECT_GE(centre.g, centre.b);
  EXPECT_LT(centre.r - centre.b, 40);
  // A corner sees the plane at an angle: darker, by the cosine.
  const Rgb8 corner = img(0, 0);
  const Eigen::Vector3f d(v.vertex(0, 0).x, v.vertex(0, 0).y, v.vertex(0, 0).z);
  const float expect = 0.15f + 0.85f * 2 / d.norm();
  EXPECT_NEAR(corner.r, centre.r * expect, 2);
  EXPECT_LT(brightness(corner), brightness(centre));
  // Invalid normals: dark blue-grey background.
  const Rgb8 bg = img(5, 5);
  EXPECT_LT(brightness(bg), 200);
  EXPECT_GT(bg.b, bg.r);
}

TEST(Shade, TwoSidedAndChecksSizes) {
  const PlaneView front(-1), back(1);
  const Image<Rgb8> a = shade(front.vertex, front.normal, Eigen::Vector3f::Zero());
  const Image<Rgb8> b = shade(back.vertex, back.normal, Eigen::Vector3f::Zero());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(brightness(a.data[i]), brightness(b.data[i])) << "pixel " << i;
  Image<Vec3f> small(3, 3);
  EXPECT_THROW(shade(small, front.normal, Eigen::Vector3f::Zero()), InputError);
}

bool is_estimate(const Rgb8& c) { return c.b > 150 && c.r < 80 && c.g > 90 && c.g < 150; }
bool is_gt(const Rgb8& c) { return c.r > 220 && c.g > 100 && c.g < 160 && c.b < 60; }
bool is_start(const Rgb8& c) { return c.g > 140 && c.r < 80 && c.b < 80; }

struct Box {
  int x0 = INT32_MAX, y0 = INT32_MAX, x1 = -1, y1 = -1;
  size_t count = 0;
};

/// Bounding box of the largest 8-connected blob of pixels matching `pred` (the legend's
/// swatches are separate small blobs).
template <class Pred>
Box largest_blob(const Image<Rgb8>& img, Pred pred) {
  std::vector<char> seen(img.size(), 0);
  Box best;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      if (seen[y * img.width + x] || !pred(img(x, y))) continue;
      Box b;
      std::queue<std::pair<int, int>> q;
      q.push({x, y});
      seen[y * img.width + x] = 1;
      while (!q.empty()) {
        auto [cx, cy] = q.front();
        q.pop();
        ++b.count;
        b.x0 = std::min(b.x0, cx), b.x1 = std::max(b.x1, cx), b.y0 = std::min(b.y0, cy), b.y1 = std::max(b.y1, cy);
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = cx + dx, ny = cy + dy;
            if (nx < 0 || ny < 0 || nx >= img.width || ny >= img.height) continue;
            if (seen[ny * img.width + nx] || !pred(img(nx, ny))) continue;
            seen[ny * img.width + nx] = 1;
            q.push({nx, ny});
          }
      }
      if (b.count > best.count) best = b;
    }
  return best;
}

Trajectory line_xz(double x0, double z0, double x1, double z1, int n) {
  Trajectory t(n);
  for (int k = 0; k < n; ++k) {
    const double s = static_cast<double>(k) / (n - 1);
    t[k].timestamp_s = k;
    t[k].pose(0, 3) = x0 + s * (x1 - x0);
    t[k].pose(1, 3) = 0.3;
    t[k].pose(2, 3) = z0 + s * (z1 - z0);
  }
  return t;
}

TEST(PlotTrajectoriesTop, XRightZUpEqualAspect) {
  // Estimate: 2 m along +x, then 1 m along +z; ground truth: the same shifted.
  Trajectory est = line_xz(0, 0, 2, 0, 20);
  const Trajectory up = line_xz(2, 0, 2, 1, 10);
  est.insert(est.end(), up.begin() + 1, up.end());
  Trajectory gt = est;
  for (auto& p : gt) p.pose(2, 3) -= 0.4;
  const Image<Rgb8> img = plot_trajectories_top(est, gt, 800, 600);
  ASSERT_EQ(img.width, 800);
  ASSERT_EQ(img.height, 600);
  const Box e = largest_blob(img, is_estimate);
  ASSERT_GT(e.count, 100u);
  const double w = e.x1 - e.x0, h = e.y1 - e.y0;
  EXPECT_NEAR(w / h, 2.0, 0.15);  // 2 m by 1 m, equal aspect (the line width adds a little)
  EXPECT_GT(w, 300);              // fills most of the plot
  // The start (x = 0, z = 0) is at the bottom-left of the estimate's box: x right, z up.
  const Box s = largest_blob(img, is_start);
  ASSERT_GT(s.count, 10u);
  // (the marker is drawn over the line's first few pixels)
  EXPECT_LT(0.5 * (s.x0 + s.x1), e.x0);
  EXPECT_NEAR(0.5 * (s.x0 + s.x1), e.x0, 12);
  EXPECT_NEAR(0.5 * (s.y0 + s.y1), e.y1, 8);
  // Dashed ground truth: many separate dashes, below the estimate (z - 0.4).
  const Box g = largest_blob(img, is_gt);
  ASSERT_GT(g.count, 10u);
  size_t gt_pixels = 0, low = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (is_gt(img(x, y))) {
        ++gt_pixels;
        low += y > e.y1 + 20;
      }
  EXPECT_GT(gt_pixels, 3 * g.count);  // dashed: no single blob holds most of it
  EXPECT_GT(low, gt_pixels / 4);      // its first leg lies 0.4 m below the estimate's
}

TEST(PlotTrajectoriesTop, RobustToDegenerateInput) {
  const Trajectory est = line_xz(-1, 2, 3, 5, 50);
  const Image<Rgb8> a = plot_trajectories_top(est, {});
  EXPECT_EQ(a.width, 800);
  EXPECT_GT(largest_blob(a, is_estimate).count, 100u);

  size_t gt_pixels = 0;
  for (const auto& c : a.data) gt_pixels += is_gt(c);
  EXPECT_EQ(gt_pixels, 0u);  // no ground truth, and no legend entry for it

  // One pose, a static camera, nothing at all, a NaN pose: a plot, not a crash.
  const Trajectory one = line_xz(1, 1, 1, 1, 1);
  EXPECT_GT(largest_blob(plot_trajectories_top(one, {}, 400, 300), is_start).count, 10u);
  const Trajectory still = line_xz(1, 1, 1, 1, 30);
  EXPECT_GT(largest_blob(plot_trajectories_top(still, still, 400, 300), is_start).count, 10u);
  const Image<Rgb8> empty = plot_trajectories_top({}, {}, 300, 200);
  EXPECT_EQ(empty.height, 200);
  Trajectory holed = est;
  holed[10].pose(0, 3) = NAN;
  EXPECT_GT(largest_blob(plot_trajectories_top(holed, {}), is_estimate).count, 100u);
  EXPECT_THROW(plot_trajectories_top(est, {}, 10, 10), InputError);
}

}  // namespace
}  // namespace hf::io
