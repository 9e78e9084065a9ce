// The timed blocks (soc_sim.hpp): FIFOs, shared resources, the DRAM controller, and the
// processes of a call's DMAs and kernels.
#include "fpga/model/soc_sim.hpp"

#include <algorithm>
#include <memory>

// libsystemc defines main() calling sc_main(); programs linking the model have their own main(),
// which is the one linked, and this definition only resolves the library's reference.
extern "C" int sc_main(int, char**) { return 0; }

namespace hf {
namespace fpga {
namespace sim {

namespace {

double stamp_ns() { return sc_core::sc_time_stamp().to_seconds() * 1e9; }
void wait_ns(double ns) {
  if (ns > 0) sc_core::wait(sc_core::sc_time(ns, sc_core::SC_NS));
}
int64_t ceil_div(int64_t a, int64_t b) { return (a + b - 1) / b; }

/// Reports once and silences SystemC's deprecation chatter (sc_spawn options, time resolution).
void quiet_systemc() {
  static bool done = false;
  if (done) return;
  sc_core::sc_report_handler::set_actions("/IEEE_Std_1666/deprecated", sc_core::SC_DO_NOTHING);
  done = true;
}

}  // namespace

void StreamFifo::write(int64_t n) {
  while (n > 0) {
    while (count_ >= capacity_) sc_core::wait(changed_);
    const int64_t put = std::min(n, capacity_ - count_);
    count_ += put;
    n -= put;
    changed_.notify(sc_core::SC_ZERO_TIME);
  }
}

void StreamFifo::read(int64_t n) {
  while (n > 0) {
    while (count_ == 0) sc_core::wait(changed_);
    const int64_t take = std::min(n, count_);
    count_ -= take;
    n -= take;
    changed_.notify(sc_core::SC_ZERO_TIME);
  }
}

void Resource::use(double ns) {
  const uint64_t ticket = next_ticket_++;
  while (busy_ || ticket != serving_) sc_core::wait(freed_);
  busy_ = true;
  wait_ns(ns);
  busy_ns_ += ns;
  busy_ = false;
  ++serving_;
  freed_.notify(sc_core::SC_ZERO_TIME);
}

Ddr::Ddr(const Part& part) : peak_bytes_per_ns_(part.ddr_peak_mb_s * 1e6 / 1e9), eff_(part.ddr) {
  sc_core::sc_spawn([this] { serve(); });
}

void Ddr::burst(int stream, bool write, int bytes, bool scattered) {
  sc_core::sc_event done;
  queue_.push_back({stream, write, bytes, scattered, &done});
  arrived_.notify(sc_core::SC_ZERO_TIME);
  sc_core::wait(done);
}

void Ddr::shutdown() {
  stop_ = true;
  arrived_.notify(sc_core::SC_ZERO_TIME);
}

void Ddr::serve() {
  for (;;) {
    while (queue_.empty() && !stop_) sc_core::wait(arrived_);
    if (stop_) return;
    const Request r = queue_.front();
    queue_.pop_front();
    double eff;
    if (last_stream_ >= 0 && r.write != last_write_)
      eff = eff_.mixed;
    else if (r.stream == last_stream_ && !r.scattered)
      eff = r.write ? eff_.write_sequential : eff_.read_sequential;
    else
      eff = r.write ? eff_.write_random : eff_.read_random;
    const double ns = r.bytes / (peak_bytes_per_ns_ * eff);
    wait_ns(ns);
    busy_ns_ += ns;
    (r.write ? bytes_written_ : bytes_read_) += r.bytes;
    last_stream_ = r.stream;
    last_write_ = r.write;
    r.done->notify(sc_core::SC_ZERO_TIME);
  }
}

Soc::Soc(const Part& part, double clock_mhz)
    : part_(part), cycle_ns_(1000.0 / clock_mhz), t0_ns_((quiet_systemc(), stamp_ns())), ddr_(part) {
  for (int p = 0; p < part.ports; ++p) {
    port_read_.emplace_back();
    port_write_.emplace_back();
  }
}

Soc::~Soc() {
  ddr_.shutdown();
  sc_core::sc_start();
}

double Soc::now_ns() const { return stamp_ns() - t0_ns_; }

void Soc::run() { sc_core::sc_start(); }

namespace {

/// The DRAM side of one DMA transfer is dma_outstanding worker processes, each taking the next
/// burst, moving it through the controller and waiting the DRAM's latency: at most that many
/// bursts are in flight. This is the index of the next burst to take.
struct BurstWorkers {
  int64_t next = 0;
};

}  // namespace

void Soc::spawn_dma_read(int port, int stream, int64_t bytes, int elem_bits, StreamFifo* out, Activity* rec,
                         sc_core::sc_event* done, int* finished, int burst_bytes, bool scattered) {
  // A burst holds one of dma_outstanding slots from its request until its data has crossed the
  // port into the stream: the DMA's buffer.
  const int burst = burst_bytes > 0 ? burst_bytes : part_.burst_bytes;
  const int64_t bursts = ceil_div(bytes, burst);
  const int64_t elems = ceil_div(bytes * 8, elem_bits);
  // Room for dma_outstanding more tokens than slots: the end-of-transfer tokens never block.
  auto slots = std::make_shared<StreamFifo>(2 * part_.dma_outstanding, part_.dma_outstanding);
  auto back = std::make_shared<std::vector<char>>(bursts, 0);  // burst b's data has arrived
  auto arrived = std::make_shared<sc_core::sc_event>();
  auto work = std::make_shared<BurstWorkers>();
  for (int w = 0; w < part_.dma_outstanding; ++w)
    sc_core::sc_spawn([this, slots, back, arrived, work, stream, bytes, burst, bursts, scattered] {
      for (;;) {
        slots->read(1);  // slots are granted in request order, so bursts are taken in order
        const int64_t b = work->next++;
        if (b >= bursts) return;
        ddr_.burst(stream, false, static_cast<int>(std::min<int64_t>(burst, bytes - b * burst)), scattered);
        wait_ns(part_.ddr_latency_ns);
        (*back)[b] = 1;
        arrived->notify(sc_core::SC_ZERO_TIME);
      }
    });
  sc_core::sc_spawn([this, slots, back, arrived, port, bytes, burst, bursts, elems, out, rec, done, finished] {
    rec->start_ns = now_ns();
    int64_t sent = 0;
    for (int64_t b = 0; b < bursts; ++b) {
      while (!(*back)[b]) sc_core::wait(*arrived);
      const int64_t b_bytes = std::min<int64_t>(burst, bytes - b * burst);
      const int64_t due = b == bursts - 1 ? elems : elems * (b + 1) * burst / bytes;
      const int64_t beats = ceil_div(b_bytes * 8, part_.port_bits);
      port_read(port).use(static_cast<double>(std::max(beats, due - sent)) * cycle_ns_);
      slots->write(1);
      out->write(due - sent);
      sent = due;
    }
    slots->write(part_.dma_outstanding);  // one token per worker: each takes one, finds no burst left, ends
    rec->end_ns = now_ns();
    *finished = 1;
    done->notify(sc_core::SC_ZERO_TIME);
  });
}

void Soc::spawn_dma_write(int port, int stream, int64_t bytes, int elem_bits, StreamFifo* in, Activity* rec,
                          sc_core::sc_event* done, int* finished, int burst_bytes) {
  // A burst holds one of dma_outstanding slots from entering the port until its write response.
  const int burst = burst_bytes > 0 ? burst_bytes : part_.burst_bytes;
  const int64_t bursts = ceil_div(bytes, burst);
  const int64_t elems = ceil_div(bytes * 8, elem_bits);
  auto slots = std::make_shared<StreamFifo>(part_.dma_outstanding, part_.dma_outstanding);
  auto crossed = std::make_shared<StreamFifo>(bursts + 1);  // bursts through the port, not yet stored
  auto stored = std::make_shared<int64_t>(0);
  auto responded = std::make_shared<sc_core::sc_event>();
  auto work = std::make_shared<BurstWorkers>();
  sc_core::sc_spawn([this, slots, crossed, port, bytes, burst, bursts, elems, in, rec] {
    rec->start_ns = -1;
    int64_t taken = 0;
    for (int64_t b = 0; b < bursts; ++b) {
      const int64_t b_bytes = std::min<int64_t>(burst, bytes - b * burst);
      const int64_t due = b == bursts - 1 ? elems : elems * (b + 1) * burst / bytes;
      slots->read(1);
      in->read(due - taken);
      if (rec->start_ns < 0) rec->start_ns = now_ns();
      const int64_t beats = ceil_div(b_bytes * 8, part_.port_bits);
      port_write(port).use(static_cast<double>(std::max(beats, due - taken)) * cycle_ns_);
      taken = due;
      crossed->write(1);
    }
  });
  for (int w = 0; w < part_.dma_outstanding; ++w)
    sc_core::sc_spawn([this, slots, crossed, stored, responded, work, stream, bytes, burst, bursts] {
      for (;;) {
        if (work->next >= bursts) return;
        const int64_t b = work->next++;
        crossed->read(1);
        ddr_.burst(stream, true, static_cast<int>(std::min<int64_t>(burst, bytes - b * burst)));
        wait_ns(part_.ddr_latency_ns);
        ++*stored;
        slots->write(1);
        responded->notify(sc_core::SC_ZERO_TIME);
      }
    });
  sc_core::sc_spawn([this, stored, responded, bursts, rec, done, finished] {
    while (*stored < bursts) sc_core::wait(*responded);
    rec->end_ns = now_ns();
    *finished = 1;
    done->notify(sc_core::SC_ZERO_TIME);
  });
}

void Soc::spawn_kernel(const KernelSpec& k, StreamFifo* in, std::vector<StreamFifo*> outs, Activity* rec,
                       sc_core::sc_event* done, int* finished) {
  sc_core::sc_spawn([this, k, in, outs, rec, done, finished] {
    const int64_t kStep = k.step > 0 ? k.step : 64;
    rec->start_ns = now_ns();
    int64_t in_done = 0, out_done = 0;
    bool first_out = true;
    for (int64_t it = 0; it < k.iterations; it += kStep) {
      const int64_t end = std::min(it + kStep, k.iterations);
      const int64_t in_due =
          k.in_end_iter <= 0 ? k.in_elems : ceil_div(k.in_elems * std::min(end, k.in_end_iter), k.in_end_iter);
      if (in && in_due > in_done) {
        in->read(in_due - in_done);
        in_done = in_due;
      }
      wait_ns(static_cast<double>(end - it) / k.iters_per_cycle * cycle_ns_);
      const int64_t span = k.iterations - k.out_start_iter;
      const int64_t out_due =
          end <= k.out_start_iter ? 0 : (end == k.iterations ? k.out_elems : k.out_elems * (end - k.out_start_iter) / span);
      if (out_due > out_done) {
        if (first_out) {
          wait_ns(static_cast<double>(k.latency_cycles) * cycle_ns_);
          first_out = false;
        }
        for (StreamFifo* o : outs) o->write(out_due - out_done);
        out_done = out_due;
      }
    }
    rec->end_ns = now_ns();
    *finished = 1;
    done->notify(sc_core::SC_ZERO_TIME);
  });
}

}  // namespace sim
}  // namespace fpga
}  // namespace hf
