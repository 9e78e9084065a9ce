// The architectures' entry points (run_architecture, run_per_kernel_hw, compare_outputs) and the
// PS-side helpers every driver shares.
#include "fpga/arch/arch_common.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "fpga/arch/arch_stages.hpp"
#include "kernels/input_checks.hpp"
// The per-kernel hw schedule (the reference), in one place.
#include "kernels/bilateral_filter/bilateral_filter_hw_variants.hpp"
#include "kernels/hw.hpp"

namespace hf::fpga {

// The architectures build the piecewise-linear range weight, the per-kernel schedule's default.
static_assert(hw::kBilateralDefaultRangeExp == hw::RangeExp::pwl,
              "the architectures' bilateral_filter uses the pwl range weight: keep it the hw schedule's default");

namespace detail {

namespace {

[[noreturn]] void reject(const std::string& what) {
  throw std::invalid_argument("fpga architectures: " + what);
}

}  // namespace

int ratio_log2(int ratio) {
  for (int l = 0; l <= 3; ++l)
    if (ratio == 1 << l) return l;
  reject("PreprocessParams::mm2m.ratio " + std::to_string(ratio) + " is not supported (1, 2, 4 or 8)");
}

std::vector<LevelSize> level_sizes(const Image<uint16_t>& raw, const PreprocessParams& p) {
  std::vector<LevelSize> s(static_cast<size_t>(std::max(p.levels, 0)));
  const int lg = ratio_log2(p.mm2m.ratio);
  for (int l = 0; l < p.levels; ++l) {
    LevelSize& z = s[static_cast<size_t>(l)];
    z.in_rows = l == 0 ? raw.height : s[l - 1].out_rows;
    z.in_cols = l == 0 ? raw.width : s[l - 1].out_cols;
    z.out_rows = arch_out_rows(l, z.in_rows, lg);
    z.out_cols = arch_out_cols(l, z.in_cols, lg);
  }
  return s;
}

void check_params(const Image<uint16_t>& raw, const PreprocessParams& p, bool hybrid) {
  check_image_shape("fpga architectures", "raw frame", raw);
  ratio_log2(p.mm2m.ratio);
  if (raw.width > kArchMaxCols || raw.height > kArchMaxRows)
    reject("raw frame " + std::to_string(raw.width) + "x" + std::to_string(raw.height) + " exceeds the designs' " +
           std::to_string(kArchMaxCols) + "x" + std::to_string(kArchMaxRows));
  if (p.levels < 1 || p.levels > 3) reject("PreprocessParams::levels " + std::to_string(p.levels) + " (1 to 3)");
  if (p.bilateral.radius != 1 && p.bilateral.radius != 2)
    reject("PreprocessParams::bilateral.radius " + std::to_string(p.bilateral.radius) +
           " has no design (1 for 3x3, 2 for 5x5)");
  if (!(p.bilateral.e_delta_m >= 0.006f))  // bf_inv_t holds 1 / (2 e_delta^2) below 16384
    reject("PreprocessParams::bilateral.e_delta_m " + std::to_string(p.bilateral.e_delta_m) + " (needs >= 0.006 m)");
  if (!(p.bilateral.gaussian_delta > 0.0f))
    reject("PreprocessParams::bilateral.gaussian_delta " + std::to_string(p.bilateral.gaussian_delta) + " (needs > 0)");
  if (hybrid && p.hybrid_ports != 2 && p.hybrid_ports != 4)
    reject("PreprocessParams::hybrid_ports " + std::to_string(p.hybrid_ports) + " (2 or 4)");
  const std::vector<LevelSize> sizes = level_sizes(raw, p);
  for (int l = 0; l < p.levels; ++l) {
    const Intrinsics K = p.K.level(l);
    const LevelSize& z = sizes[static_cast<size_t>(l)];
    if (!(K.fx > 1.0f) || !(K.fy > 1.0f))
      reject("PreprocessParams::K: level " + std::to_string(l) + "'s focal lengths must exceed 1 px (fx " +
             std::to_string(K.fx) + ", fy " + std::to_string(K.fy) + ")");
    if (z.empty()) continue;
    // depth2vertex's ray_t holds (x - cx) / fx within +-8.
    const float ray_x = std::max(std::fabs(K.cx), std::fabs(z.out_cols - 1 - K.cx)) / K.fx;
    const float ray_y = std::max(std::fabs(K.cy), std::fabs(z.out_rows - 1 - K.cy)) / K.fy;
    if (!(ray_x < 8.0f) || !(ray_y < 8.0f))
      reject("PreprocessParams::K: level " + std::to_string(l) + "'s rays exceed +-8 (depth2vertex's ray_t)");
  }
}

void clear_outputs(SevenOutputs& out) {
  out.mm2m.resize(0, 0);
  out.filtered.resize(0, 0);
  for (Image<float>& h : out.half) h.resize(0, 0);
  for (Image<Vec3f>& v : out.vertex) v.resize(0, 0);
  for (Image<Vec3f>& n : out.normal) n.resize(0, 0);
}

void shape_outputs(SevenOutputs& out, const std::vector<LevelSize>& sizes) {
  for (size_t l = 0; l < sizes.size(); ++l) {
    const LevelSize& z = sizes[l];
    if (l == 0) out.mm2m.resize(z.out_cols, z.out_rows);
    depth_of(out, static_cast<int>(l)).resize(z.out_cols, z.out_rows);
    out.vertex[l].resize(z.out_cols, z.out_rows);
    out.normal[l].resize(z.out_cols, z.out_rows);
  }
}

Image<float>& depth_of(SevenOutputs& out, int level) { return level == 0 ? out.filtered : out.half[level - 1]; }
const Image<float>& depth_of(const SevenOutputs& out, int level) {
  return level == 0 ? out.filtered : out.half[level - 1];
}

void unpack_points(Image<Vec3f>& out, const std::vector<ap_uint<128> >& buf, int rows, int cols) {
  out.resize(cols, rows);
  for (size_t i = 0; i < out.data.size(); ++i) out.data[i] = hw::unpack_point(buf[i]);
}

std::vector<ap_uint<128> > pack_points(const Image<Vec3f>& v) {
  std::vector<ap_uint<128> > buf(v.size());
  for (size_t i = 0; i < buf.size(); ++i) buf[i] = hw::pack_point(v.data[i]);
  return buf;
}

}  // namespace detail

void run_architecture(SevenOutputs& out, Arch a, const Image<uint16_t>& raw, const PreprocessParams& p) {
  detail::check_params(raw, p, a == Arch::hybrid);
  detail::clear_outputs(out);
  switch (a) {
    case Arch::coexistence: detail::run_coexistence(out, raw, p); break;
    case Arch::block: detail::run_block(out, raw, p); break;
    case Arch::hls: detail::run_hls(out, raw, p, 1); break;
    case Arch::hybrid: detail::run_hls(out, raw, p, p.hybrid_ports); break;
    default:
      throw std::invalid_argument("run_architecture: unknown architecture " + std::to_string(static_cast<int>(a)));
  }
  detail::shape_outputs(out, detail::level_sizes(raw, p));
}

void run_per_kernel_hw(SevenOutputs& out, const Image<uint16_t>& raw, const PreprocessParams& p) {
  detail::check_params(raw, p, false);
  detail::clear_outputs(out);
  // As src/pipeline/pipeline.cpp runs them: level-0 depth2vertex from the bilateral output,
  // half_sample of level l from level l - 1's depth, K.level(l). A context of its own: no state
  // shared with any other caller.
  hw::HwContext ctx;
  hw::mm2m_sample(ctx, out.mm2m, raw, p.mm2m);
  hw::bilateral_filter(ctx, out.filtered, out.mm2m, p.bilateral);
  for (int l = 1; l < p.levels; ++l)
    hw::half_sample(ctx, out.half[l - 1], detail::depth_of(out, l - 1), p.half_sample);
  for (int l = 0; l < p.levels; ++l) {
    hw::depth2vertex(ctx, out.vertex[l], detail::depth_of(out, l), p.K.level(l));
    hw::vertex2normal(ctx, out.normal[l], out.vertex[l]);
  }
}

namespace {

template <class T>
void compare_image(VerifyCounts& acc, const Image<T>& a, const Image<T>& b) {
  constexpr size_t scalars = sizeof(T) / sizeof(uint32_t);
  static_assert(sizeof(T) % sizeof(uint32_t) == 0, "images of 32-bit scalars");
  if (a.width != b.width || a.height != b.height || a.size() != b.size()) {
    const uint64_t n = static_cast<uint64_t>(std::max(a.size(), b.size())) * scalars;
    acc.elements += n;
    acc.mismatches += n;
    return;
  }
  const size_t n = a.size() * scalars;
  std::vector<uint32_t> ua(n), ub(n);
  if (n) {
    std::memcpy(ua.data(), a.data.data(), n * sizeof(uint32_t));
    std::memcpy(ub.data(), b.data.data(), n * sizeof(uint32_t));
  }
  acc.elements += n;
  for (size_t i = 0; i < n; ++i) acc.mismatches += ua[i] != ub[i];
}

}  // namespace

void compare_outputs(VerifyCounts& acc, const SevenOutputs& a, const SevenOutputs& b) {
  acc.frames++;
  compare_image(acc, a.mm2m, b.mm2m);
  compare_image(acc, a.filtered, b.filtered);
  for (int l = 0; l < 2; ++l) compare_image(acc, a.half[l], b.half[l]);
  for (int l = 0; l < 3; ++l) {
    compare_image(acc, a.vertex[l], b.vertex[l]);
    compare_image(acc, a.normal[l], b.normal[l]);
  }
}

}  // namespace hf::fpga
