// simulate_full(): each frame's plan (full_plan.hpp) on an idle SoC, and the figures read from
// the runs: frame times, per-kernel shares, what bounds the frame.
#include "fpga/model/full_system.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "fpga/model/full_plan.hpp"
#include "fpga/model/part.hpp"

namespace hf {
namespace fpga {

namespace {

/// What bounds one call of a run, and for how long: ("PS", task time) for a PS task; for an
/// accelerator call its start cost on the PS ("PS-PL calls") and the rest to the largest of its
/// compute, its busiest port direction and the DRAM's busy time during the call.
struct CallBound {
  std::string cls;     ///< compute, port, DDR, PS
  std::string detail;  ///< "port 0 read", "compute", ...
  double ns = 0;       ///< the call's time less its start cost
  double start_ns = 0; ///< its start cost on the PS
};

CallBound bound_of(const CallPlan& c, const Part& part, double cycle_ns, double duration_ns, double ddr_ns) {
  if (c.ps_ns >= 0) return {"PS", "PS", duration_ns, 0};
  const double start = std::min(duration_ns, part.call_overhead_us * 1000.0);
  double compute = 0;
  for (const BlockPlan& b : c.blocks)
    compute = std::max(compute, static_cast<double>(b.spec.iterations) / b.spec.iters_per_cycle * cycle_ns);
  const std::pair<std::string, double> cb = call_bound(c, part, cycle_ns);
  const double port = cb.first.rfind("port", 0) == 0 ? cb.second : 0;
  CallBound r{"compute", "compute", duration_ns - start, start};
  if (port > compute && port >= ddr_ns) r.cls = "port", r.detail = cb.first;
  if (ddr_ns > compute && ddr_ns > port) r.cls = r.detail = "DDR";
  return r;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t i = static_cast<size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1;
  return v[std::min(i, v.size() - 1)];
}

}  // namespace

std::string best_front_architecture(ModelOptions& o) {
  struct Candidate {
    Arch arch;
    int ports;
    const char* name;
  };
  const Candidate all[] = {{Arch::coexistence, 2, "coexistence"},
                           {Arch::block, 2, "block"},
                           {Arch::hls, 2, "hls"},
                           {Arch::hybrid, 2, "hybrid2"},
                           {Arch::hybrid, 4, "hybrid4"}};
  double best = 1e300;
  std::string name;
  ModelOptions chosen = o;
  for (const Candidate& c : all) {
    ModelOptions m = o;
    m.arch = c.arch;
    m.hybrid_ports = c.ports;
    m.frames = 3;
    // Frames of the full loop run one after another, so the first five's single-frame latency,
    // not their pipelined interval, is what the frame waits for.
    const double t = simulate(m).single_frame_latency_ms;
    if (t < best - 1e-9) best = t, name = c.name, chosen = m;
  }
  chosen.frames = o.frames;
  o = chosen;
  return name;
}

FullResult simulate_full(const FullOptions& o) {
  if (o.frames.empty()) throw std::invalid_argument("fpga model: the full system needs at least one frame of work");
  Part part = part_by_name(o.base.part);
  for (const auto& [name, value] : o.base.part_parameters) part = with_parameter(part, name, value);
  const double clock = o.base.clock_mhz == 0 ? part.clock_mhz : o.base.clock_mhz;
  if (!(clock > 0 && clock <= 1000))
    throw std::invalid_argument("fpga model: --clock-mhz " + std::to_string(o.base.clock_mhz) + " is not in (0, 1000]");
  const double cycle_ns = 1000.0 / clock;

  FullResult res;
  res.part = part.name;
  res.clock_mhz = clock;
  res.front_arch = std::string(arch_name(o.base.arch)) +
                   (o.base.arch == Arch::hybrid ? std::to_string(o.base.hybrid_ports) : std::string());

  struct KernelSum {
    std::string where;
    double ns = 0, calls = 0;
    std::map<std::string, double> bound_ns;
  };
  std::map<std::string, KernelSum> per_kernel;
  std::vector<std::string> order;
  std::map<std::string, double> class_ns;
  std::map<std::string, std::map<std::string, double>> class_kernel_ns;  // class -> kernel -> ns
  double ddr_bytes = 0, total_ns = 0;
  std::vector<std::vector<TimedActivity>> activities;

  for (const FrameWorkload& f : o.frames) {
    const FramePlan fp = full_frame_plan(o, f, part);
    const PlanRun run = run_plan_once(fp.plan, part, clock);
    res.frame_ms.push_back(run.frame_ns * 1e-6);
    res.tracked_frames += f.tracked;
    res.integrated_frames += f.integrated;
    res.raycast_frames += f.raycast;
    ddr_bytes += run.ddr_bytes;
    total_ns += run.frame_ns;
    for (size_t i = 0; i < fp.plan.calls.size(); ++i) {
      const CallPlan& c = fp.plan.calls[i];
      const double d = run.end_ns[i] - run.start_ns[i];
      const CallBound b = bound_of(c, part, cycle_ns, d, run.ddr_busy_ns[i]);
      const std::string& k = fp.kernel[i];
      if (!per_kernel.count(k)) order.push_back(k);
      KernelSum& s = per_kernel[k];
      s.where = c.ps_ns >= 0 ? "PS" : "FPGA";
      s.ns += d;
      s.calls += 1;
      s.bound_ns[b.detail] += b.ns;
      class_ns[b.cls] += b.ns;
      class_kernel_ns[b.cls][k] += b.ns;
      if (b.start_ns > 0) {
        class_ns["PS-PL calls"] += b.start_ns;
        class_kernel_ns["PS-PL calls"][k] += b.start_ns;
      }
    }
    std::vector<TimedActivity> acts;
    for (const sim::Activity& a : run.activities)
      acts.push_back({a.unit, a.task, 0, a.level, a.start_ns * 1e-6, a.end_ns * 1e-6});
    activities.push_back(std::move(acts));
  }

  const double n = static_cast<double>(o.frames.size());
  double sum = 0;
  for (double t : res.frame_ms) sum += t;
  res.mean_ms = sum / n;
  res.p90_ms = percentile(res.frame_ms, 0.9);
  res.fps = res.mean_ms > 0 ? 1000.0 / res.mean_ms : 0;
  res.ddr_mb_s = total_ns > 0 ? ddr_bytes / total_ns * 1e3 : 0;

  for (const std::string& k : order) {
    const KernelSum& s = per_kernel[k];
    std::string bound;
    double most = -1;
    for (const auto& [what, ns] : s.bound_ns)
      if (ns > most) most = ns, bound = what;
    res.kernels.push_back({k, s.where, s.ns / n * 1e-6, s.ns / n * 1e-6 / res.mean_ms, s.calls / n, bound});
  }
  double attributed = 0;
  for (const auto& [cls, ns] : class_ns) attributed += ns;
  for (const char* cls : {"compute", "port", "DDR", "PS", "PS-PL calls"})
    res.bound_share.push_back({cls, attributed > 0 ? class_ns[cls] / attributed : 0});
  const auto top = std::max_element(res.bound_share.begin(), res.bound_share.end(),
                                    [](const auto& a, const auto& b) { return a.second < b.second; });
  std::string top_kernel;
  double top_ns = -1;
  for (const auto& [k, ns] : class_kernel_ns[top->first])
    if (ns > top_ns) top_ns = ns, top_kernel = k;
  res.bottleneck = top->first + " (" + std::to_string(static_cast<int>(std::lround(top->second * 100))) +
                   " % of the frame; mostly " + top_kernel + ")";

  // The frame for the Gantt chart: the one asked for, else, of the frames that run every part
  // (all frames if none does), the one nearest their mean time.
  int g = o.gantt_frame;
  if (g < 0 || g >= static_cast<int>(n)) {
    std::vector<int> full;
    for (int i = 0; i < static_cast<int>(n); ++i)
      if (o.frames[i].tracked && o.frames[i].integrated && o.frames[i].raycast) full.push_back(i);
    if (full.empty())
      for (int i = 0; i < static_cast<int>(n); ++i) full.push_back(i);
    double mean = 0;
    for (int i : full) mean += res.frame_ms[i] / static_cast<double>(full.size());
    g = full[0];
    for (int i : full)
      if (std::abs(res.frame_ms[i] - mean) < std::abs(res.frame_ms[g] - mean)) g = i;
  }
  res.gantt_frame = g;
  res.gantt = activities[g];
  return res;
}

}  // namespace fpga
}  // namespace hf
