// simulate(): the PS program that runs an architecture's calls frame after frame on the timed
// SoC, and the figures read from the run.
//
// The PS starts a call when the calls it depends on have finished and its accelerator is free
// (calls on one accelerator run in issue order); starting costs the part's call overhead on the
// PS, one call at a time. Frames: the chained architectures run one frame's level calls after
// the other's; coexistence pipelines frames (figure 5.6b): frame f+1 is released when frame f's
// first call on the busiest accelerator starts, plus that accelerator's slack in the contention-
// free plan, so the busiest accelerator never waits for work and never queues frames.
#include "fpga/model/soc_model.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <memory>
#include <stdexcept>
#include <tuple>

#include "fpga/model/arch_plans.hpp"
#include "fpga/model/part.hpp"
#include "fpga/model/soc_sim.hpp"

namespace hf {
namespace fpga {

namespace {

struct CallRun {
  double start_ns = -1, end_ns = -1;
  double ddr_start_ns = 0, ddr_end_ns = 0;  // the DRAM's busy time when the call started and ended
  bool started = false, done = false;
};

/// Busy times of every shared resource, to take a steady-state window as a difference.
struct BusySnapshot {
  double t_ns = 0, ddr_ns = 0, ddr_bytes = 0, ps_ns = 0;
  std::vector<double> port_read, port_write;
};

class Run {
 public:
  Run(const ArchPlan& plan, const Part& part, double clock_mhz, int frames)
      : plan_(plan), part_(part), soc_(part, clock_mhz), frames_(frames),
        calls_(static_cast<size_t>(frames) * plan.calls.size()), release_ns_(frames, plan.frame_pipelined ? -1 : 0) {
    release_ns_[0] = 0;
  }

  /// Frame release for pipelined frames. In the contention-free plan the busiest accelerator
  /// `unit` starts a frame's first call `offset_ns` after the frame's release, and frames are
  /// `period_ns` apart. Frames are released on that plan until the accelerator starts its first
  /// call, then relative to its actual starts: when it starts frame f, frame f + m is released so
  /// that, were the plan exact, the accelerator would find it ready just as it finishes frame
  /// f + m - 1 (m = the frames in flight ahead of it).
  void set_pipelining(const std::string& unit, double period_ns, double offset_ns) {
    bottleneck_unit_ = unit;
    ahead_ = std::max(1, static_cast<int>(std::ceil(offset_ns / period_ns - 1e-9)));
    if (offset_ns == 0) ahead_ = 1;
    lead_ns_ = ahead_ * period_ns - offset_ns;
    for (int g = 0; g < std::min(ahead_, frames_); ++g) release_ns_[g] = g * period_ns;
  }

  /// The PS issues the calls strictly in `order` (frame, call), waiting on each until it is ready;
  /// every frame is released at once, so only the order and the dependences pace it.
  void set_issue_order(std::vector<std::pair<int, int>> order) {
    order_ = std::move(order);
    std::fill(release_ns_.begin(), release_ns_.end(), 0.0);
  }

  void simulate() {
    sc_core::sc_spawn([this] { order_.empty() ? ps_program() : ps_in_order(); });
    soc_.run();
    for (size_t k = 0; k < calls_.size(); ++k)
      if (!calls_[k].done)  // every block waits on another: a wiring bug, never a result
        throw std::logic_error("fpga model: the simulation stalled before " + plan_.calls[k % plan_.calls.size()].task +
                               " of frame " + std::to_string(k / plan_.calls.size()) + " finished");
  }

  CallRun& call(int frame, int i) { return calls_[static_cast<size_t>(frame) * plan_.calls.size() + i]; }
  const std::deque<sim::Activity>& activities() const { return activities_; }
  double ddr_busy_ns() { return soc_.ddr().busy_ns(); }
  double ddr_bytes() { return soc_.ddr().bytes_read() + soc_.ddr().bytes_written(); }
  double ps_busy_ns() { return soc_.ps().busy_ns(); }
  const BusySnapshot& window_start() const { return snap_start_; }
  const BusySnapshot& window_end() const { return snap_end_; }
  double frame_start_ns(int f) { return call(f, 0).start_ns; }
  double frame_end_ns(int f) {
    double e = 0;
    for (size_t i = 0; i < plan_.calls.size(); ++i) e = std::max(e, call(f, static_cast<int>(i)).end_ns);
    return e;
  }

 private:
  bool ready(int f, int i) {
    if (release_ns_[f] < 0 || soc_.now_ns() + 1e-3 < release_ns_[f]) return false;  // SystemC time is in ps
    const CallPlan& c = plan_.calls[i];
    for (int d : c.deps)
      if (!call(f, d).done) return false;
    // Calls on one accelerator run in issue order: every earlier one on the unit must be done.
    for (int g = 0; g <= f; ++g)
      for (int j = 0; j < (g == f ? i : static_cast<int>(plan_.calls.size())); ++j)
        if (plan_.calls[j].unit == c.unit && !call(g, j).done) return false;
    return true;
  }

  /// Wakes the PS program at time t_ns (a frame's release).
  void wake_at(double t_ns) {
    sc_core::sc_spawn([this, t_ns] {
      const double dt = t_ns - soc_.now_ns();
      if (dt > 0) sc_core::wait(sc_core::sc_time(dt, sc_core::SC_NS));
      changed_.notify(sc_core::SC_ZERO_TIME);
    });
  }

  void ps_program() {
    for (double t : release_ns_)
      if (t > 0) wake_at(t);
    const int n = static_cast<int>(plan_.calls.size());
    int remaining = frames_ * n;
    while (remaining > 0) {
      bool started = false;
      for (int f = 0; f < frames_; ++f)
        for (int i = 0; i < n; ++i)
          if (!call(f, i).started && ready(f, i)) {
            start(f, i);
            started = true;
            --remaining;
          }
      if (!started || remaining > 0) sc_core::wait(changed_);
    }
  }

  void ps_in_order() {
    for (const auto& [f, i] : order_) {
      while (!ready(f, i)) sc_core::wait(changed_);
      start(f, i);
    }
  }

  void snapshot(BusySnapshot& s) {
    s.t_ns = soc_.now_ns();
    s.ddr_ns = soc_.ddr().busy_ns();
    s.ddr_bytes = soc_.ddr().bytes_read() + soc_.ddr().bytes_written();
    s.ps_ns = soc_.ps().busy_ns();
    s.port_read.clear();
    s.port_write.clear();
    for (int p = 0; p < part_.ports; ++p) {
      s.port_read.push_back(soc_.port_read(p).busy_ns());
      s.port_write.push_back(soc_.port_write(p).busy_ns());
    }
  }

  void start(int f, int i) {
    CallRun& r = call(f, i);
    r.started = true;
    r.start_ns = soc_.now_ns();
    r.ddr_start_ns = soc_.ddr().busy_ns();
    const CallPlan& c = plan_.calls[i];
    // The steady-state window runs from frame 1's first call to frame F-2's end.
    if (f == 1 && i == 0) snapshot(snap_start_);
    if (plan_.frame_pipelined && f + ahead_ < frames_ && c.unit == bottleneck_unit_ && release_ns_[f + ahead_] < 0) {
      release_ns_[f + ahead_] = r.start_ns + lead_ns_;
      wake_at(release_ns_[f + ahead_]);
    }
    sc_core::sc_spawn([this, f, i, &c, &r] {
      soc_.ps().use(c.ps_ns >= 0 ? c.ps_ns : part_.call_overhead_us * 1000.0);
      std::vector<std::unique_ptr<sim::StreamFifo>> fifos;
      for (int64_t cap : c.fifo_capacity) fifos.push_back(std::make_unique<sim::StreamFifo>(cap));
      const size_t n = c.dmas.size() + c.blocks.size();
      std::vector<int> finished(n, 0);
      sc_core::sc_event done;
      // Records in Gantt order: the blocks, then their DMAs.
      std::vector<sim::Activity*> block_rec, dma_rec;
      for (const BlockPlan& b : c.blocks) block_rec.push_back(record(b.unit, c, f));
      for (const DmaPlan& d : c.dmas) dma_rec.push_back(record(d.unit, c, f));
      size_t k = 0;
      for (const DmaPlan& d : c.dmas) {
        sim::Activity* a = dma_rec[k];
        if (d.write)
          soc_.spawn_dma_write(d.port, stream_id(f, i, k), d.bytes, d.elem_bits, fifos[d.fifo].get(), a, &done,
                               &finished[k], d.burst_bytes);
        else
          soc_.spawn_dma_read(d.port, stream_id(f, i, k), d.bytes, d.elem_bits, fifos[d.fifo].get(), a, &done,
                              &finished[k], d.burst_bytes, d.scattered);
        ++k;
      }
      for (const BlockPlan& b : c.blocks) {
        std::vector<sim::StreamFifo*> outs;
        for (int o : b.out_fifos) outs.push_back(fifos[o].get());
        soc_.spawn_kernel(b.spec, b.in_fifo >= 0 ? fifos[b.in_fifo].get() : nullptr, outs, block_rec[k - c.dmas.size()],
                          &done, &finished[k]);
        ++k;
      }
      while (std::count(finished.begin(), finished.end(), 1) < static_cast<long>(n)) sc_core::wait(done);
      r.end_ns = soc_.now_ns();
      r.ddr_end_ns = soc_.ddr().busy_ns();
      r.done = true;
      // The call as a whole, unless its one block already carries the unit's name (coexistence).
      if (std::none_of(c.blocks.begin(), c.blocks.end(), [&](const BlockPlan& b) { return b.unit == c.unit; })) {
        sim::Activity* whole = record(c.unit, c, f);
        whole->start_ns = r.start_ns;
        whole->end_ns = r.end_ns;
      }
      if (f == std::max(1, frames_ - 2) && frame_done(f)) snapshot(snap_end_);
      changed_.notify(sc_core::SC_ZERO_TIME);
    });
  }

  bool frame_done(int f) {
    for (size_t i = 0; i < plan_.calls.size(); ++i)
      if (!call(f, static_cast<int>(i)).done) return false;
    return true;
  }

  int stream_id(int f, int i, size_t k) const {
    return static_cast<int>((static_cast<size_t>(f) * plan_.calls.size() + i) * 16 + k);
  }

  sim::Activity* record(const std::string& unit, const CallPlan& c, int f) {
    activities_.push_back({unit, c.task, f, c.level, 0, 0});
    return &activities_.back();
  }

  const ArchPlan& plan_;
  const Part& part_;
  sim::Soc soc_;
  int frames_;
  std::vector<CallRun> calls_;
  std::vector<double> release_ns_;
  std::string bottleneck_unit_;
  std::vector<std::pair<int, int>> order_;
  int ahead_ = 1;
  double lead_ns_ = 0;
  sc_core::sc_event changed_;
  std::deque<sim::Activity> activities_;
  BusySnapshot snap_start_, snap_end_;
};

/// Each call alone on an idle SoC: its isolated duration (PS overhead included).
std::vector<double> isolated_call_ns(const ArchPlan& plan, const Part& part, double clock_mhz) {
  std::vector<double> d;
  for (const CallPlan& c : plan.calls) {
    ArchPlan one;
    one.calls = {c};
    one.calls[0].deps.clear();
    Run r(one, part, clock_mhz, 1);
    r.simulate();
    d.push_back(r.call(0, 0).end_ns - r.call(0, 0).start_ns);
  }
  return d;
}

/// The contention-free list schedule of one frame from isolated durations (figure 5.6a).
struct PlannedFrame {
  std::vector<double> start_ns, end_ns;
  double latency_ns = 0;
  double ii_ns = 0;             ///< the busiest accelerator's work per frame
  std::string busiest_unit;
  double busiest_first_start_ns = 0;
};

/// One frame of the contention-free list schedule: each call starts once the frame is released,
/// its accelerator is free and its dependences are done, and lasts d[i]; unit_free carries the
/// accelerators' free times from frame to frame. Returns the calls' starts.
std::vector<double> schedule_frame(const ArchPlan& plan, const std::vector<double>& d, double release_ns,
                                   std::map<std::string, double>& unit_free) {
  std::vector<double> start(plan.calls.size()), end(plan.calls.size());
  for (size_t i = 0; i < plan.calls.size(); ++i) {
    const CallPlan& c = plan.calls[i];
    double s = std::max(release_ns, unit_free[c.unit]);
    for (int dep : c.deps) s = std::max(s, end[dep]);
    start[i] = s;
    end[i] = s + d[i];
    unit_free[c.unit] = end[i];
  }
  return start;
}

PlannedFrame plan_frame(const ArchPlan& plan, const std::vector<double>& d) {
  PlannedFrame pf;
  std::map<std::string, double> unit_free, unit_work, unit_first;
  pf.start_ns = schedule_frame(plan, d, 0, unit_free);
  for (size_t i = 0; i < plan.calls.size(); ++i) {
    const CallPlan& c = plan.calls[i];
    const double s = pf.start_ns[i];
    pf.end_ns.push_back(s + d[i]);
    unit_work[c.unit] += d[i];
    if (!unit_first.count(c.unit)) unit_first[c.unit] = s;
    pf.latency_ns = std::max(pf.latency_ns, s + d[i]);
  }
  for (const auto& [unit, work] : unit_work)
    if (work > pf.ii_ns) {
      pf.ii_ns = work;
      pf.busiest_unit = unit;
      pf.busiest_first_start_ns = unit_first[unit];
    }
  if (!plan.frame_pipelined) pf.ii_ns = pf.latency_ns;
  return pf;
}

/// The contention-free pipelined schedule of `frames` frames (frame f released at f * ii, each
/// accelerator's calls in frame-major issue order), its calls sorted by start time: figure 5.6b's order.
std::vector<std::pair<int, int>> pipelined_order(const ArchPlan& plan, const std::vector<double>& d, double ii,
                                                 int frames) {
  std::map<std::string, double> unit_free;
  std::vector<std::tuple<double, int, int>> starts;
  for (int f = 0; f < frames; ++f) {
    const std::vector<double> s = schedule_frame(plan, d, f * ii, unit_free);
    for (size_t i = 0; i < s.size(); ++i) starts.emplace_back(s[i], f, static_cast<int>(i));
  }
  std::sort(starts.begin(), starts.end());
  std::vector<std::pair<int, int>> order;
  for (const auto& [s, f, i] : starts) order.emplace_back(f, i);
  return order;
}

}  // namespace

// Port time counts beats or stream-side elements (one per cycle), whichever is more.
std::pair<std::string, double> call_bound(const CallPlan& c, const Part& part, double cycle_ns) {
  std::pair<std::string, double> best{"", 0};
  for (const BlockPlan& b : c.blocks) {
    const double t = static_cast<double>(b.spec.iterations) / b.spec.iters_per_cycle * cycle_ns;
    if (t > best.second) best = {"compute: " + b.unit, t};
  }
  std::map<std::string, double> port_ns;
  for (const DmaPlan& d : c.dmas) {
    const double beats = std::ceil(d.bytes * 8.0 / part.port_bits), elems = std::ceil(d.bytes * 8.0 / d.elem_bits);
    port_ns["port " + std::to_string(d.port) + (d.write ? " write" : " read")] += std::max(beats, elems) * cycle_ns;
  }
  for (const auto& [name, t] : port_ns)
    if (t > best.second) best = {name, t};
  return best;
}

namespace {

/// The bottleneck: DRAM when it is the busiest shared resource and over 80 % busy; else, per level
/// call, the bound of call_bound (the chained architectures change bound from level to level).
std::string find_bottleneck(const ArchPlan& plan, const Part& part, double cycle_ns, double ddr_util) {
  if (ddr_util >= 0.8) return "DDR (" + std::to_string(static_cast<int>(ddr_util * 100 + 0.5)) + " % busy)";
  std::vector<std::pair<std::string, std::string>> per;  // bound, levels
  for (const CallPlan& c : plan.calls) {
    const std::string b = call_bound(c, part, cycle_ns).first;
    const std::string lv = "L" + std::to_string(c.level);
    auto it = std::find_if(per.begin(), per.end(), [&](const auto& e) { return e.first == b; });
    if (it == per.end())
      per.push_back({b, lv});
    else
      it->second += "," + lv;
  }
  std::string out;
  for (const auto& [b, lv] : per) out += (out.empty() ? "" : "; ") + b + " (" + lv + ")";
  return out;
}

}  // namespace

PlanRun run_plan_once(const ArchPlan& plan, const Part& part, double clock_mhz) {
  Run run(plan, part, clock_mhz, 1);
  run.simulate();
  PlanRun out;
  double first = 1e300, last = 0;
  for (size_t i = 0; i < plan.calls.size(); ++i) {
    const CallRun& c = run.call(0, static_cast<int>(i));
    out.start_ns.push_back(c.start_ns);
    out.end_ns.push_back(c.end_ns);
    out.ddr_busy_ns.push_back(c.ddr_end_ns - c.ddr_start_ns);
    first = std::min(first, c.start_ns);
    last = std::max(last, c.end_ns);
  }
  out.frame_ns = plan.calls.empty() ? 0 : last - first;
  out.activities.assign(run.activities().begin(), run.activities().end());
  out.ddr_busy_total_ns = run.ddr_busy_ns();
  out.ddr_bytes = run.ddr_bytes();
  out.ps_busy_ns = run.ps_busy_ns();
  return out;
}

ModelResult simulate(const ModelOptions& o) {
  Part part = part_by_name(o.part);
  for (const auto& [name, value] : o.part_parameters) part = with_parameter(part, name, value);
  const double clock = o.clock_mhz == 0 ? part.clock_mhz : o.clock_mhz;
  if (!(clock > 0 && clock <= 1000))
    throw std::invalid_argument("fpga model: --clock-mhz " + std::to_string(o.clock_mhz) + " is not in (0, 1000]");
  if (o.frames < 3 || o.frames > 1000)
    throw std::invalid_argument("fpga model: --frames " + std::to_string(o.frames) + " is not in [3, 1000]");
  const ArchPlan plan = plan_architecture(o, part);

  ModelResult res;
  res.arch = arch_name(o.arch);
  res.part = part.name;
  res.part_description = part;
  res.clock_mhz = clock;
  res.frames = o.frames;

  const std::vector<double> iso = isolated_call_ns(plan, part, clock);
  const PlannedFrame pf = plan_frame(plan, iso);
  res.theory_ii_ms = pf.ii_ns * 1e-6;
  res.theory_latency_ms = pf.latency_ns * 1e-6;

  {
    Run single(plan, part, clock, 1);
    single.simulate();
    res.single_frame_latency_ms = (single.frame_end_ns(0) - single.frame_start_ns(0)) * 1e-6;
  }

  Run run(plan, part, clock, o.frames);
  if (plan.frame_pipelined) run.set_pipelining(pf.busiest_unit, pf.ii_ns, pf.busiest_first_start_ns);
  if (plan.frame_pipelined && o.ps_program_order) run.set_issue_order(pipelined_order(plan, iso, pf.ii_ns, o.frames));
  run.simulate();

  // Steady state: frames 1 .. F-2. Frame 0 meets an empty SoC, and the last frame finishes with
  // no successor competing for DRAM: both would flatter the figures.
  const int last = std::max(1, o.frames - 2);
  res.initiation_interval_ms = (run.frame_end_ns(last) - run.frame_end_ns(0)) / last * 1e-6;
  double lat = 0;
  for (int f = 1; f <= last; ++f) lat += run.frame_end_ns(f) - run.frame_start_ns(f);
  res.iteration_latency_ms = lat / last * 1e-6;
  res.fps = 1000.0 / res.initiation_interval_ms;

  // Utilisations over the steady-state window.
  const BusySnapshot& a = run.window_start();
  const BusySnapshot& b = run.window_end();
  const double window = b.t_ns - a.t_ns;
  auto add = [&](const std::string& name, double busy) { res.utilisation.push_back({name, busy / window}); };
  for (int p = 0; p < part.ports; ++p) {
    if (b.port_read[p] > a.port_read[p]) add("port " + std::to_string(p) + " read", b.port_read[p] - a.port_read[p]);
    if (b.port_write[p] > a.port_write[p]) add("port " + std::to_string(p) + " write", b.port_write[p] - a.port_write[p]);
  }
  add("DDR", b.ddr_ns - a.ddr_ns);
  add("PS", b.ps_ns - a.ps_ns);
  res.ddr_mb_s = (b.ddr_bytes - a.ddr_bytes) / window * 1e3;
  res.bottleneck = find_bottleneck(plan, part, 1000.0 / clock, (b.ddr_ns - a.ddr_ns) / window);
  // Accelerators: their calls' time inside the window.
  std::map<std::string, double> unit_busy;
  std::vector<std::string> units;
  for (const CallPlan& c : plan.calls)
    if (std::find(units.begin(), units.end(), c.unit) == units.end()) units.push_back(c.unit);
  for (int f = 0; f < o.frames; ++f)
    for (size_t i = 0; i < plan.calls.size(); ++i) {
      const CallRun& cr = run.call(f, static_cast<int>(i));
      unit_busy[plan.calls[i].unit] += std::max(0.0, std::min(cr.end_ns, b.t_ns) - std::max(cr.start_ns, a.t_ns));
    }
  for (const std::string& u : units) add(u, unit_busy[u]);

  // Per kernel / stage: isolated times, HLS estimates, and placement in frame 1.
  std::map<std::string, KernelTiming> kt;
  std::vector<std::string> order;
  auto entry = [&](const std::string& name) -> KernelTiming& {
    if (!kt.count(name)) {
      order.push_back(name);
      kt[name].name = name;
      kt[name].start_ms = 1e30;
    }
    return kt[name];
  };
  for (size_t i = 0; i < plan.calls.size(); ++i) {
    const CallPlan& c = plan.calls[i];
    for (const BlockPlan& bp : c.blocks) {
      if (!bp.kernel) continue;
      const std::string name = plan.frame_pipelined ? c.unit : bp.unit;
      KernelTiming& k = entry(name);
      k.hls_estimate_ms += static_cast<double>(bp.spec.iterations) / bp.spec.iters_per_cycle * 1000.0 / clock * 1e-6;
      // In a chain no stage runs alone: its isolated time is its own loop's, the I/O keeping up.
      k.isolated_ms = plan.frame_pipelined ? k.isolated_ms : k.hls_estimate_ms;
    }
    if (plan.frame_pipelined) entry(c.unit).isolated_ms += iso[i] * 1e-6;
    res.calls.push_back({c.task, c.unit, c.level, iso[i] * 1e-6, call_bound(c, part, 1000.0 / clock).first});
  }
  const double f1 = run.frame_start_ns(1);
  for (const sim::Activity& act : run.activities()) {
    if (act.frame == 1 && kt.count(act.unit)) {
      KernelTiming& k = kt[act.unit];
      k.start_ms = std::min(k.start_ms, (act.start_ns - f1) * 1e-6);
      k.end_ms = std::max(k.end_ms, (act.end_ns - f1) * 1e-6);
    }
    res.activities.push_back({act.unit, act.task, act.frame, act.level, act.start_ns * 1e-6, act.end_ns * 1e-6});
  }
  for (const std::string& n : order) res.kernels.push_back(kt[n]);
  return res;
}

}  // namespace fpga
}  // namespace hf
