// The full-system model (issue 10): its first five are the chapter-5 architecture's own
// prediction, integrate's and raycast's calls take the hw cost model's time for the same counts
// plus what the SoC adds, the ICP loop pays a PS-PL round trip per iteration, and kernels left
// on the CPU cost the PS their time.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <stdexcept>

#include "eval/hw_cost_model.hpp"
#include "fpga/model/full_system.hpp"
#include "fpga/model/part.hpp"
#include "support/compare.hpp"

namespace hf::fpga {
namespace {

using test::relative_error;

constexpr int kW = 320, kH = 240;

/// A frame that tracks with the given iterations and nothing after (check_pose free).
FrameWorkload front_only() {
  FrameWorkload f;
  f.tracked = true;
  return f;
}

FullOptions options(Arch a, const std::string& part = "zynq7020", int hybrid_ports = 2) {
  FullOptions o;
  o.base.arch = a;
  o.base.part = part;
  o.base.hybrid_ports = hybrid_ports;
  return o;
}

double frame_ms(FullOptions o, const FrameWorkload& f) {
  o.frames = {f};
  return simulate_full(o).mean_ms;
}

/// A frame that runs every part: `iterations` per level, integrate's box, raycast's march.
FrameWorkload every_part(std::array<int, 3> iterations, double voxels, double steps, double fetches) {
  FrameWorkload f = front_only();
  f.icp_iterations = iterations;
  f.integrated = true;
  f.integrate_voxels = voxels;
  f.raycast = true;
  f.raycast_steps = steps;
  f.raycast_brick_fetches = fetches;
  return f;
}

TEST(FullSystem, FirstFiveAloneEqualTheChapter5Prediction) {
  for (Arch a : {Arch::coexistence, Arch::block, Arch::hls, Arch::hybrid}) {
    FullOptions o = options(a);
    ModelOptions m = o.base;
    m.frames = 3;
    const double ch5 = simulate(m).single_frame_latency_ms;
    EXPECT_LT(std::abs(relative_error(frame_ms(o, front_only()), ch5)), 1e-3) << arch_name(a) << ": chapter 5 says " << ch5;
  }
}

TEST(FullSystem, IntegrateAndRaycastTakeTheCostModelsTimePlusTheSocs) {
  const Part& part = part_by_name("zynq7020");
  FullOptions o = options(Arch::block);
  FrameWorkload base = front_only();
  const double t0 = frame_ms(o, base);

  FrameWorkload with_integrate = base;
  with_integrate.integrated = true;
  with_integrate.integrate_voxels = 1.6e6;
  eval::HwCostInputs ci;
  ci.integrate_voxels_per_frame = with_integrate.integrate_voxels;
  const double cost_integrate = eval::hw_cost_integrate(ci).ms;
  const double integrate = frame_ms(o, with_integrate) - t0;
  // The compute is the cost model's; the SoC adds the call's start and the DMAs' fill and drain.
  auto expect_cost_model_plus_start = [&](double ms, double cost, const char* kernel) {
    EXPECT_GE(ms, cost) << kernel;
    EXPECT_LT(relative_error(ms, cost + part.call_overhead_us * 1e-3), 0.02)
        << kernel << ": " << ms << " ms against the cost model's " << cost;
  };
  expect_cost_model_plus_start(integrate, cost_integrate, "integrate");

  FrameWorkload with_raycast = base;
  with_raycast.raycast = true;
  with_raycast.raycast_steps = 35.5 * kW * kH;
  with_raycast.raycast_brick_fetches = 1710;
  ci.raycast_steps_per_frame = with_raycast.raycast_steps;
  ci.raycast_brick_fetches_per_frame = with_raycast.raycast_brick_fetches;
  const double cost_raycast = eval::hw_cost_raycast(ci).ms;
  const double raycast = frame_ms(o, with_raycast) - t0;
  expect_cost_model_plus_start(raycast, cost_raycast, "raycast");
}

TEST(FullSystem, RaycastBecomesDramBoundWhenEveryStepRefillsABrick) {
  // Scattered 36-byte brick rows: with as many refills as steps' worth of bricks the DRAM, not
  // the march, sets the time, and the model says so.
  FullOptions o = options(Arch::block);
  FrameWorkload f = front_only();
  f.raycast = true;
  f.raycast_steps = 2e5;
  f.raycast_brick_fetches = 2e4;
  o.frames = {f};
  const FullResult r = simulate_full(o);
  eval::HwCostInputs ci;
  ci.raycast_steps_per_frame = f.raycast_steps;
  ci.raycast_brick_fetches_per_frame = f.raycast_brick_fetches;
  const FullKernelTime* ray = nullptr;
  for (const FullKernelTime& k : r.kernels)
    if (k.kernel == "raycast") ray = &k;
  ASSERT_NE(ray, nullptr);
  EXPECT_GT(ray->ms_per_frame, 2 * eval::hw_cost_raycast(ci).ms);
  EXPECT_TRUE(ray->bound == "DDR" || ray->bound.rfind("port", 0) == 0) << ray->bound;
}

TEST(FullSystem, EveryIcpIterationPaysItsCallsAndThePsSolve) {
  const Part& part = part_by_name("zynq7020");
  FullOptions o = options(Arch::block);
  FrameWorkload f = front_only();
  const double t0 = frame_ms(o, f);
  f.icp_iterations = {4, 0, 0};
  f.cpu_ms[static_cast<int>(Kernel::update_pose)] = 4 * 0.05;  // 50 us per solve on the PS
  o.frames = {f};
  const FullResult r = simulate_full(o);
  const double per_iteration = (r.mean_ms - t0) / 4;
  eval::HwCostInputs ci;
  ci.icp_iterations[0] = 1, ci.icp_iterations[1] = ci.icp_iterations[2] = 0;
  const double compute = eval::hw_cost_track(ci).ms + eval::hw_cost_reduce(ci).ms;
  EXPECT_GT(per_iteration, compute + 2 * part.call_overhead_us * 1e-3 + 0.05);
  double calls = 0, ps = 0;
  for (const auto& [cls, share] : r.bound_share) {
    if (cls == "PS-PL calls") calls = share;
    if (cls == "PS") ps = share;
  }
  EXPECT_GT(calls, 0);
  EXPECT_GT(ps, 0);
  for (const FullKernelTime& k : r.kernels) {
    if (k.kernel == "track") {
      EXPECT_DOUBLE_EQ(k.calls_per_frame, 4);
    }
  }
}

TEST(FullSystem, AKernelOnTheCpuCostsThePsItsTime) {
  FullOptions o = options(Arch::coexistence);
  FrameWorkload f = front_only();
  f.integrated = true;
  f.integrate_voxels = 1e6;
  f.cpu_ms[static_cast<int>(Kernel::integrate)] = 250;
  const double on_fpga = frame_ms(o, f);
  o.on_fpga[static_cast<int>(Kernel::integrate)] = false;
  const double on_cpu = frame_ms(o, f);
  eval::HwCostInputs ci;
  ci.integrate_voxels_per_frame = f.integrate_voxels;
  EXPECT_NEAR(on_cpu - on_fpga, 250 - eval::hw_cost_integrate(ci).ms, 0.5);
  // A front-end kernel on the CPU forces per-kernel accelerators and shows as PS time.
  o.on_fpga[static_cast<int>(Kernel::bilateral_filter)] = false;
  f.cpu_ms[static_cast<int>(Kernel::bilateral_filter)] = 100;
  o.frames = {f};
  const FullResult r = simulate_full(o);
  bool found = false;
  for (const FullKernelTime& k : r.kernels)
    if (k.kernel == "bilateral_filter") {
      found = true;
      EXPECT_EQ(k.where, "PS");
      EXPECT_NEAR(k.ms_per_frame, 100, 1e-6);
    }
  EXPECT_TRUE(found);
}

TEST(FullSystem, FasterPartGivesFasterFramesAndP90IsAnUpperPercentile) {
  const FrameWorkload f = every_part({10, 5, 4}, 1.6e6, 2.7e6, 1700);
  FrameWorkload light = f;
  light.integrate_voxels = 4e5;
  FullOptions z7 = options(Arch::block), zu = options(Arch::block, "zu9eg");
  z7.frames = zu.frames = {f, light, f, light, f};
  const FullResult a = simulate_full(z7), b = simulate_full(zu);
  EXPECT_LT(b.mean_ms, a.mean_ms);
  EXPECT_GE(a.p90_ms, a.mean_ms);
  EXPECT_DOUBLE_EQ(a.p90_ms, *std::max_element(a.frame_ms.begin(), a.frame_ms.end()));
  EXPECT_NEAR(a.fps, 1000 / a.mean_ms, 1e-9);
}

TEST(FullSystem, BadWorkIsRefused) {
  FullOptions o = options(Arch::block);
  EXPECT_THROW(simulate_full(o), std::invalid_argument);  // no frames
  FrameWorkload f = front_only();
  f.icp_iterations = {-1, 0, 0};
  o.frames = {f};
  EXPECT_THROW(simulate_full(o), std::invalid_argument);
  o.frames = {front_only()};
  o.volume_resolution = 3;
  EXPECT_THROW(simulate_full(o), std::invalid_argument);
}

TEST(FullSystem, BestFrontEndIsTheShortestSingleFrame) {
  ModelOptions m;
  const std::string name = best_front_architecture(m);
  ModelOptions c;
  c.arch = Arch::coexistence;
  c.frames = 3;
  ModelOptions chosen = m;
  chosen.frames = 3;
  EXPECT_LE(simulate(chosen).single_frame_latency_ms, simulate(c).single_frame_latency_ms);
  EXPECT_NE(name, "");
}

TEST(FullSystem, AFrameIsTheSumOfItsFourParts) {
  // The offload search relies on it: the parts run one after another.
  FrameWorkload f = every_part({3, 2, 2}, 5e5, 1e6, 900);
  for (int k = 0; k < kKernelCount; ++k) f.cpu_ms[k] = 1.0 + k;
  for (int variant = 0; variant < 3; ++variant) {
    FullOptions o = options(Arch::coexistence);
    if (variant == 1) o.on_fpga[static_cast<int>(Kernel::track)] = o.on_fpga[static_cast<int>(Kernel::raycast)] = false;
    if (variant == 2) o.on_fpga[static_cast<int>(Kernel::half_sample)] = o.on_fpga[static_cast<int>(Kernel::integrate)] = false;
    const double whole = frame_ms(o, f);
    double parts = 0;
    for (int p = 0; p < 4; ++p) {
      FullOptions q = o;
      q.with_front = p == 0, q.with_tracking = p == 1, q.with_integrate = p == 2, q.with_raycast = p == 3;
      parts += frame_ms(q, f);
    }
    EXPECT_LT(std::abs(relative_error(parts, whole)), 1e-3) << "variant " << variant << ": " << parts << " vs " << whole;
  }
}

}  // namespace
}  // namespace hf::fpga
