// One frame of the whole loop as calls (full_plan.hpp). Byte counts are the buffers each m_axi
// port of the hw tops moves (src/kernels/<k>/<k>_top.cpp); element widths their word types.
#include "fpga/model/full_plan.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "fpga/model/design_timing.hpp"

namespace hf {
namespace fpga {

namespace {

constexpr int64_t kMaxSteps = 1024, kMaxBursts = 512;  // simulation granularity of one call (accelerator())

bool fpga(const FullOptions& o, Kernel k) { return o.on_fpga[static_cast<int>(k)]; }
double cpu_ns(const FrameWorkload& f, Kernel k) { return f.cpu_ms[static_cast<int>(k)] * 1e6; }

/// Adds calls to a frame plan.
class FrameBuilder {
 public:
  FrameBuilder(const Part& part) : part_(part) {}

  int add(CallPlan c, const std::string& kernel) {
    out_.plan.calls.push_back(std::move(c));
    out_.kernel.push_back(kernel);
    return static_cast<int>(out_.plan.calls.size()) - 1;
  }

  int ps_task(const std::string& kernel, const std::string& task, int level, double ns, std::vector<int> deps) {
    CallPlan c;
    c.unit = "PS";
    c.task = task;
    c.level = level;
    c.deps = std::move(deps);
    c.ps_ns = ns;
    return add(std::move(c), kernel);
  }

  /// An accelerator call: `reads` feed the kernel's one input stream, `writes` drain its outputs
  /// (one output stream each). Read DMAs take ports 0, 1, ... and writes likewise: a top's m_axi
  /// bundles sit on separate ports where the part has them.
  struct Transfer {
    std::string name;
    int64_t bytes;
    int elem_bits;
    int burst_bytes = 0;
    bool scattered = false;
  };
  int accelerator(const std::string& kernel, const std::string& task, int level, sim::KernelSpec spec,
                  std::vector<Transfer> reads, std::vector<Transfer> writes, std::vector<int> deps) {
    CallPlan c;
    c.unit = kernel;
    c.task = task;
    c.level = level;
    c.deps = std::move(deps);
    // Calls of millions of cycles are simulated in coarser steps: the kernel's loop in steps of
    // at most 1/kMaxSteps of it, a DMA's bursts grouped so that it moves at most kMaxBursts
    // groups, each FIFO deep enough for four of either. Rates (cycles, beats, DRAM time per
    // byte) stay the same; a transfer's fill and drain grow by one group (< 0.5 %).
    spec.step = std::max<int64_t>(64, (spec.iterations + kMaxSteps - 1) / kMaxSteps);
    int64_t depth = kFifoElements;
    auto per_step = [&](int64_t elems) { return elems * spec.step / std::max<int64_t>(1, spec.iterations) + 1; };
    depth = std::max(depth, 4 * per_step(spec.in_elems));
    depth = std::max(depth, 4 * per_step(spec.out_elems));
    for (std::vector<Transfer>* list : {&reads, &writes})
      for (Transfer& t : *list) {
        const int base = t.burst_bytes > 0 ? t.burst_bytes : part_.burst_bytes;
        const int64_t bursts = (t.bytes + base - 1) / base;
        const int64_t group = std::max<int64_t>(1, (bursts + kMaxBursts - 1) / kMaxBursts);
        t.burst_bytes = static_cast<int>(base * group);
        depth = std::max(depth, 4 * (int64_t(t.burst_bytes) * 8 / t.elem_bits + 1));
      }
    c.fifo_capacity.push_back(depth);
    std::vector<int> outs;
    for (size_t w = 0; w < writes.size(); ++w) {
      c.fifo_capacity.push_back(depth);
      outs.push_back(static_cast<int>(c.fifo_capacity.size()) - 1);
    }
    for (size_t r = 0; r < reads.size(); ++r) {
      const Transfer& t = reads[r];
      c.dmas.push_back({kernel + " " + t.name, false, static_cast<int>(r) % part_.ports, t.bytes, t.elem_bits, 0,
                        t.burst_bytes, t.scattered});
    }
    c.blocks.push_back({kernel, spec, 0, outs, true});
    for (size_t w = 0; w < writes.size(); ++w) {
      const Transfer& t = writes[w];
      c.dmas.push_back({kernel + " " + t.name, true, static_cast<int>(w) % part_.ports, t.bytes, t.elem_bits, outs[w],
                        t.burst_bytes});
    }
    return add(std::move(c), kernel);
  }

  FramePlan& result() { return out_; }

 private:
  const Part& part_;
  FramePlan out_;
};


/// The part of a front-end kernel's frame time that its call at `level` takes on the CPU: its
/// share of the pixels of the levels it runs on (half_sample makes levels 1 .., the rest all).
double level_share(Kernel k, int level, int levels) {
  if (k == Kernel::mm2m_sample || k == Kernel::bilateral_filter) return 1.0;
  double sum = 0;
  for (int l = k == Kernel::half_sample ? 1 : 0; l < levels; ++l) sum += std::pow(0.25, l);
  return sum > 0 ? std::pow(0.25, level) / sum : 0;
}

/// The first five: the architecture's calls (per-kernel accelerators when one of them is on the
/// CPU, with that kernel's calls as PS tasks).
struct FrontEnd {
  std::vector<int> calls;  ///< every call of the first five
};

FrontEnd add_front(FrameBuilder& b, const FullOptions& o, const FrameWorkload& f, const Part& part) {
  bool all_five = true;
  for (int k = 0; k <= static_cast<int>(Kernel::vertex2normal); ++k) all_five = all_five && o.on_fpga[k];
  ModelOptions mo = o.base;
  if (!all_five) mo.arch = Arch::coexistence;
  const ArchPlan front = plan_architecture(mo, part);
  const bool chained = mo.arch != Arch::coexistence;
  const std::string chained_label =
      std::string("first five (") + arch_name(mo.arch) +
      (mo.arch == Arch::hybrid ? std::to_string(mo.hybrid_ports) : std::string()) + ")";
  FrontEnd fe;
  std::map<int, int> index;  // front plan call -> frame plan call
  for (size_t i = 0; i < front.calls.size(); ++i) {
    CallPlan c = front.calls[i];
    const bool level0_depth = c.unit == "mm2m_sample" || c.unit == "bilateral_filter";
    // Without tracking only the depth of level 0 is made (mm2m_sample + bilateral_filter).
    if (!f.tracked && (chained ? c.level != 0 : !level0_depth)) continue;
    std::vector<int> deps;
    for (int d : c.deps)
      if (index.count(d)) deps.push_back(index.at(d));
    int at;
    const Kernel k = chained ? Kernel::mm2m_sample : parse_kernel(c.unit);
    if (!chained && !fpga(o, k)) {
      at = b.ps_task(c.unit, c.task + " (CPU)", c.level, cpu_ns(f, k) * level_share(k, c.level, o.base.levels), deps);
    } else {
      c.deps = deps;
      at = b.add(std::move(c), chained ? chained_label : std::string(kernel_name(k)));
    }
    index[static_cast<int>(i)] = at;
    fe.calls.push_back(at);
  }
  return fe;
}

}  // namespace

FramePlan full_frame_plan(const FullOptions& o, const FrameWorkload& f, const Part& part) {
  if (o.volume_resolution < 8 || o.volume_resolution > 1024)
    throw std::invalid_argument("fpga model: volume resolution " + std::to_string(o.volume_resolution) +
                                " is not in [8, 1024]");
  for (int l = 0; l < 3; ++l)
    if (f.icp_iterations[l] < 0 || f.icp_iterations[l] > 100)
      throw std::invalid_argument("fpga model: " + std::to_string(f.icp_iterations[l]) + " ICP iterations at level " +
                                  std::to_string(l) + " is not in [0, 100]");
  FrameBuilder b(part);
  const FrontEnd fe = o.with_front ? add_front(b, o, f, part) : FrontEnd{};
  const int w = o.base.sensor_width / o.base.ratio, h = o.base.sensor_height / o.base.ratio;
  const int64_t model_px = int64_t(w) * h;
  auto after = [](int call) { return call >= 0 ? std::vector<int>{call} : std::vector<int>{}; };

  // Each part waits for the one before: the pyramid complete, then the ICP chain, check_pose,
  // integrate, raycast.
  std::vector<int> before = fe.calls;
  int last = -1;  // the latest call of the tracking chain
  if (f.tracked && o.with_tracking) {
    double passes = 0;  // pixel passes of the frame: CPU time of track / reduce splits by them
    for (int l = 0; l < o.base.levels; ++l) passes += double(f.icp_iterations[l]) * (w >> l) * (h >> l);
    int iterations = 0;
    for (int l = 0; l < o.base.levels; ++l) iterations += f.icp_iterations[l];
    for (int l = o.base.levels - 1; l >= 0; --l) {
      const int64_t px = int64_t(w >> l) * (h >> l);
      for (int it = 0; it < f.icp_iterations[l]; ++it) {
        const std::vector<int> deps = last >= 0 ? after(last) : before;
        const double pass_share = passes > 0 ? px / passes : 0;
        const int t = fpga(o, Kernel::track)
                          ? b.accelerator("track", level_task("track", l), l, timing::track(w, h, l),
                                          {{"DMA frame", px * 24, timing::kTrackInBits},
                                           {"DMA model", model_px * 24, timing::kTrackInBits}},
                                          {{"DMA out", px * 32, timing::kTrackOutBits}}, deps)
                          : b.ps_task("track", level_task("track", l) + " (CPU)", l,
                                      cpu_ns(f, Kernel::track) * pass_share, deps);
        const int r = fpga(o, Kernel::reduce)
                          ? b.accelerator("reduce", level_task("reduce", l), l, timing::reduce(w, h, l),
                                          {{"DMA in", px * 32, timing::kTrackOutBits}},
                                          {{"DMA sums", 32 * 16, timing::kSumBits}}, {t})
                          : b.ps_task("reduce", level_task("reduce", l) + " (CPU)", l,
                                      cpu_ns(f, Kernel::reduce) * pass_share, {t});
        last = b.ps_task("update_pose", level_task("update_pose", l), l,
                         iterations ? cpu_ns(f, Kernel::update_pose) / iterations : 0, {r});
      }
    }
    last = b.ps_task("check_pose", "check_pose", 0, cpu_ns(f, Kernel::check_pose), last >= 0 ? after(last) : before);
  }
  if (last >= 0) before = after(last);

  if (f.integrated && o.with_integrate) {
    const std::vector<int> deps = before;
    const int64_t vox_bytes = static_cast<int64_t>(f.integrate_voxels) * 4;
    last = fpga(o, Kernel::integrate)
               ? b.accelerator("integrate", "integrate", 0,
                               timing::integrate(w, h, o.volume_resolution, f.integrate_voxels),
                               {{"DMA depth", model_px * 4, 32}, {"DMA volume in", vox_bytes, timing::kVoxelBits}},
                               {{"DMA volume out", vox_bytes, timing::kVoxelBits}}, deps)
               : b.ps_task("integrate", "integrate (CPU)", 0, cpu_ns(f, Kernel::integrate), deps);
    before = after(last);
  }
  if (f.raycast && o.with_raycast) {
    const int64_t brick_bytes = static_cast<int64_t>(f.raycast_brick_fetches) * timing::kBrickVoxels * 4;
    last = fpga(o, Kernel::raycast)
               ? b.accelerator("raycast", "raycast", 0,
                               timing::raycast(w, h, o.volume_resolution, f.raycast_steps, f.raycast_brick_fetches),
                               {{"DMA bitmap", timing::raycast_bitmap_words(o.volume_resolution) * 4, 32},
                                {"DMA bricks", brick_bytes, timing::kVoxelBits, timing::kBrickRowBytes, true}},
                               {{"DMA vertex", model_px * 12, timing::kMapPointBits},
                                {"DMA normal", model_px * 12, timing::kMapPointBits}},
                               before)
               : b.ps_task("raycast", "raycast (CPU)", 0, cpu_ns(f, Kernel::raycast), before);
  }
  return std::move(b.result());
}

}  // namespace fpga
}  // namespace hf
