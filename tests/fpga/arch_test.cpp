// The chapter-5 architectures (src/fpga/arch) against the per-kernel hw schedule on real frames:
// every architecture, both bilateral radii, the thesis's 640x480 / ratio 2 and odd sizes and
// ratios, must give the seven outputs of table 5.1 bit for bit, with every stream drained.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <hls_stream.h>

#include "fpga/arch/architectures.hpp"
#include "fpga/arch/designs.hpp"
#include "hlsfusion/config.hpp"  // synthetic_fixture.hpp uses Config
#include "io/synthetic/synthetic.hpp"
#include "support/synthetic_fixture.hpp"

namespace hf::test {
namespace {

using fpga::Arch;

/// One noisy synthetic frame along the lr2 trajectory at the sensor's 640x480, rendered once.
struct SensorFrame {
  DepthFrame raw;
  Intrinsics camera;  ///< of the 640x480 frame
};

const SensorFrame& sensor_frame() {
  static const std::unique_ptr<SensorFrame> f = [] {
    auto s = std::make_unique<SensorFrame>();
    io::SyntheticDataset ds(synthetic_options(true));
    s->raw = ds.frame(300);
    s->camera = ds.info().camera;
    return s;
  }();
  return *f;
}

/// The top-left w x h of the frame (an odd size with the same camera).
Image<uint16_t> crop(const Image<uint16_t>& in, int w, int h) {
  Image<uint16_t> out(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) out(x, y) = in(x, y);
  return out;
}

fpga::PreprocessParams params(int ratio, int radius, int ports = 2) {
  const SensorFrame& f = sensor_frame();
  fpga::PreprocessParams p;
  p.mm2m = Mm2mParams{ratio, f.raw.units_per_metre};
  p.bilateral.radius = radius;
  p.K = f.camera.scaled(static_cast<float>(ratio));
  p.hybrid_ports = ports;
  return p;
}

struct Variant {
  Arch arch;
  int ports;  ///< hybrid only
  std::string name() const {
    return std::string(fpga::arch_name(arch)) + (arch == Arch::hybrid ? " x" + std::to_string(ports) : "");
  }
};
const Variant kVariants[] = {{Arch::coexistence, 2}, {Arch::block, 2}, {Arch::hls, 2}, {Arch::hybrid, 2},
                             {Arch::hybrid, 4}};

/// Every variant against run_per_kernel_hw on one frame; no stream left with data.
void expect_bit_identical(const Image<uint16_t>& raw, int ratio, int radius, const std::vector<Variant>& variants) {
  fpga::PreprocessParams p = params(ratio, radius);
  fpga::SevenOutputs ref;
  ASSERT_NO_THROW(fpga::run_per_kernel_hw(ref, raw, p));
  for (const Variant& v : variants) {
    SCOPED_TRACE(v.name() + ", " + std::to_string(raw.width) + "x" + std::to_string(raw.height) + ", ratio " +
                 std::to_string(ratio) + ", radius " + std::to_string(radius));
    p.hybrid_ports = v.ports;
    fpga::SevenOutputs out;
    const unsigned long long leftovers = hls::csim::leftover_count();
    ASSERT_NO_THROW(fpga::run_architecture(out, v.arch, raw, p));  // a read while empty throws
    EXPECT_EQ(hls::csim::leftover_count(), leftovers) << hls::csim::last_leftover();
    fpga::VerifyCounts c;
    fpga::compare_outputs(c, out, ref);
    EXPECT_EQ(c.frames, 1);
    EXPECT_GT(c.elements, 0u);
    EXPECT_EQ(c.mismatches, 0u) << c.mismatches << " of " << c.elements << " scalars differ";
  }
}

std::vector<Variant> all_variants() { return std::vector<Variant>(std::begin(kVariants), std::end(kVariants)); }

TEST(Architectures, BitIdenticalToPerKernelHwAt640x480Ratio2Radius1) {
  ASSERT_EQ(sensor_frame().raw.depth.width, 640);
  ASSERT_EQ(sensor_frame().raw.depth.height, 480);
  expect_bit_identical(sensor_frame().raw.depth, 2, 1, all_variants());
  // Table 5.1's seven maps at 320x240, 160x120, 80x60: 4 depths and 6 point maps (3 scalars each).
  fpga::SevenOutputs out;
  fpga::run_architecture(out, Arch::hls, sensor_frame().raw.depth, params(2, 1));
  fpga::VerifyCounts c;
  fpga::compare_outputs(c, out, out);
  EXPECT_EQ(c.elements, 2u * 76800 + 19200 + 4800 + 6u * (76800 + 19200 + 4800));
}

TEST(Architectures, BitIdenticalToPerKernelHwAt640x480Ratio2Radius2) {
  expect_bit_identical(sensor_frame().raw.depth, 2, 2, all_variants());
}

TEST(Architectures, BitIdenticalAtAnOddSize) {
  // 637x475 at ratio 2: 318x237, 159x118, 79x59 (rows of part words everywhere, odd half_sample inputs).
  const Image<uint16_t> raw = crop(sensor_frame().raw.depth, 637, 475);
  for (int radius : {1, 2}) expect_bit_identical(raw, 2, radius, all_variants());
}

TEST(Architectures, BitIdenticalAtRatios148) {
  const Image<uint16_t> raw = crop(sensor_frame().raw.depth, 203, 157);
  for (int ratio : {1, 4, 8})
    for (int radius : {1, 2}) expect_bit_identical(raw, ratio, radius, all_variants());
}

TEST(Architectures, TinyFramesAndFewerLevels) {
  // Levels that run out of pixels (a 9x5 frame at ratio 4: 2x1, 1x0, 0x0) and p.levels < 3.
  const Image<uint16_t> raw = crop(sensor_frame().raw.depth, 9, 5);
  expect_bit_identical(raw, 4, 1, all_variants());
  const Image<uint16_t> small = crop(sensor_frame().raw.depth, 64, 48);
  fpga::PreprocessParams p = params(2, 2);
  for (int levels : {1, 2}) {
    p.levels = levels;
    fpga::SevenOutputs ref, out;
    fpga::run_per_kernel_hw(ref, small, p);
    for (const Variant& v : kVariants) {
      p.hybrid_ports = v.ports;
      fpga::run_architecture(out, v.arch, small, p);
      fpga::VerifyCounts c;
      fpga::compare_outputs(c, out, ref);
      EXPECT_EQ(c.mismatches, 0u) << v.name() << ", levels " << levels;
      EXPECT_TRUE(out.vertex[levels].empty());
    }
  }
}

TEST(Architectures, NegativeControlADifferentRadiusDiffers) {
  // The check has teeth on these frames: the 3x3 architecture against the 5x5 reference.
  const Image<uint16_t> raw = crop(sensor_frame().raw.depth, 320, 240);
  fpga::SevenOutputs ref, out;
  fpga::run_per_kernel_hw(ref, raw, params(2, 2));
  fpga::run_architecture(out, Arch::hls, raw, params(2, 1));
  fpga::VerifyCounts c;
  fpga::compare_outputs(c, out, ref);
  EXPECT_GT(c.mismatches, c.elements / 4);
  size_t depth = 0;
  for (float d : ref.filtered.data) depth += d > 0.0f;
  EXPECT_GT(depth, ref.filtered.size() / 2) << "the frame should be mostly valid depth";
}

TEST(Architectures, CompareOutputsCatchesAFlippedBitAndASizeMismatch) {
  const Image<uint16_t> raw = crop(sensor_frame().raw.depth, 64, 48);
  const fpga::PreprocessParams p = params(2, 1);
  fpga::SevenOutputs a;
  fpga::run_per_kernel_hw(a, raw, p);
  fpga::VerifyCounts same;
  fpga::compare_outputs(same, a, a);
  EXPECT_EQ(same.mismatches, 0u);
  // 32x24 + 32x24 + 16x12 + 8x6 depths, 3 x 2 x (768 + 192 + 48) point scalars.
  EXPECT_EQ(same.elements, 2u * 768 + 192 + 48 + 6u * (768 + 192 + 48));

  fpga::SevenOutputs flipped = a;
  uint32_t bits;
  std::memcpy(&bits, &flipped.normal[1].data[37].y, sizeof bits);
  bits ^= 1u;  // the last bit of the mantissa
  std::memcpy(&flipped.normal[1].data[37].y, &bits, sizeof bits);
  fpga::VerifyCounts one;
  fpga::compare_outputs(one, flipped, a);
  EXPECT_EQ(one.mismatches, 1u);

  fpga::SevenOutputs resized = a;
  resized.half[1].resize(8, 5);
  fpga::VerifyCounts size;
  fpga::compare_outputs(size, resized, a);
  EXPECT_EQ(size.mismatches, 48u);  // every element of the larger image
  EXPECT_EQ(size.frames, 1);
}

TEST(Architectures, RejectUnsupportedParametersNamingThem) {
  const Image<uint16_t> raw = crop(sensor_frame().raw.depth, 64, 48);
  auto expect_rejected = [&](fpga::PreprocessParams p, Arch a, const std::string& name) {
    fpga::SevenOutputs out;
    try {
      fpga::run_architecture(out, a, raw, p);
      ADD_FAILURE() << name << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  for (const Variant& v : kVariants) {
    fpga::PreprocessParams p = params(2, 1, v.ports);
    p.mm2m.ratio = 3;
    expect_rejected(p, v.arch, "mm2m.ratio");
    p = params(2, 3, v.ports);
    expect_rejected(p, v.arch, "bilateral.radius");
    p = params(2, 1, v.ports);
    p.levels = 4;
    expect_rejected(p, v.arch, "levels");
    p = params(2, 1, v.ports);
    p.bilateral.e_delta_m = 0.001f;
    expect_rejected(p, v.arch, "bilateral.e_delta_m");
    p = params(2, 1, v.ports);
    p.K.fx = 0.5f;
    expect_rejected(p, v.arch, "PreprocessParams::K");
  }
  fpga::PreprocessParams p = params(2, 1, 3);
  expect_rejected(p, Arch::hybrid, "hybrid_ports");
  fpga::SevenOutputs out;
  EXPECT_THROW(fpga::run_architecture(out, Arch::hls, Image<uint16_t>(641, 480), params(2, 1)), std::invalid_argument);
  Image<uint16_t> malformed(64, 48);
  malformed.data.resize(10);
  EXPECT_THROW(fpga::run_architecture(out, Arch::block, malformed, params(2, 1)), InputError);
}

TEST(BlockDesign, LinksJoinDeclaredBlocksInDataflowOrder) {
  const auto& blocks = fpga::block_design_blocks();
  const auto& links = fpga::block_design_links();
  auto index = [&](const std::string& name) {
    for (size_t i = 0; i < blocks.size(); ++i)
      if (name == blocks[i].name) return static_cast<int>(i);
    return -1;
  };
  for (const fpga::BdLink& l : links) {
    SCOPED_TRACE(std::string(l.from) + " -> " + l.to);
    const int from = index(l.from), to = index(l.to);
    ASSERT_GE(from, 0);
    ASSERT_GE(to, 0);
    EXPECT_LT(from, to);  // the executor runs blocks in list order
    EXPECT_EQ(l.levels & ~(blocks[from].levels & blocks[to].levels), 0u);
    EXPECT_TRUE(l.bits == 32 || l.bits == 64 || l.bits == 128);
  }
  // Every level's path starts at the MM2S DMA and ends in S2MM DMAs; 5 DMAs, one MM2S channel.
  int mm2s = 0, s2mm = 0;
  for (const fpga::BdBlock& b : blocks) {
    mm2s += b.kind == fpga::BdKind::dma_mm2s;
    s2mm += b.kind == fpga::BdKind::dma_s2mm;
  }
  EXPECT_EQ(mm2s, 1);
  EXPECT_EQ(s2mm, 5);
}

TEST(Coexistence, ScheduleIsFigure56a) {
  // Each task after the tasks producing its input.
  const auto& s = fpga::coexistence_schedule();
  ASSERT_EQ(s.size(), 10u);
  for (size_t i = 1; i < s.size(); ++i) EXPECT_LE(s[i - 1].slot, s[i].slot);
}

}  // namespace
}  // namespace hf::test
