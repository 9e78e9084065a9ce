#pragma once
// The timed blocks of the SoC model, in SystemC (private to src/fpga/model: nothing outside sees
// a SystemC header). Data is not moved, only counted: a stream carries element counts, a DMA moves
// bursts of bytes through its port and the DRAM controller, a kernel turns input elements into
// output elements at its design's rate. Every block blocks on a full or empty FIFO, so
// back-pressure and starvation come out of the simulation rather than out of a formula.
//
// Processes are spawned per accelerator call (sc_spawn), so an architecture is a PS program that
// starts calls, and a call is a small graph of these blocks joined by StreamFifos.
#ifndef SC_INCLUDE_DYNAMIC_PROCESSES
#define SC_INCLUDE_DYNAMIC_PROCESSES
#endif
#include <systemc>

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "fpga/model/part.hpp"

namespace hf {
namespace fpga {
namespace sim {

/// An AXI-Stream FIFO (or an HLS stream) between two blocks; counts elements, holds at most
/// `capacity`. write/read block while full/empty and may move a count larger than the capacity
/// piece by piece.
class StreamFifo {
 public:
  explicit StreamFifo(int64_t capacity, int64_t initial = 0) : capacity_(capacity), count_(initial) {}
  void write(int64_t n);
  void read(int64_t n);

 private:
  int64_t capacity_;
  int64_t count_;
  sc_core::sc_event changed_;
};

/// A resource one user holds at a time, served in request order: a port's read or write
/// channel, the PS's CPU. Accumulates the time it was held.
class Resource {
 public:
  void use(double ns);
  double busy_ns() const { return busy_ns_; }

 private:
  bool busy_ = false;
  double busy_ns_ = 0;
  uint64_t next_ticket_ = 0, serving_ = 0;  // strict request order: a releasing user cannot jump the queue
  sc_core::sc_event freed_;
};

/// The DRAM controller: serves bursts one at a time in arrival order; a burst costs
/// bytes / (peak x efficiency), the efficiency by how the burst follows the one before (same
/// stream: sequential; another stream: random; the other direction: mixed), from the part.
class Ddr {
 public:
  explicit Ddr(const Part& part);
  /// Blocks the calling process until the controller has moved the burst. `scattered`: the
  /// stream's bursts are not consecutive (raycast's brick rows), so each opens a new row.
  void burst(int stream, bool write, int bytes, bool scattered = false);
  /// Ends the server process (call before destruction, then run the kernel once more).
  void shutdown();
  double busy_ns() const { return busy_ns_; }
  double bytes_read() const { return bytes_read_; }
  double bytes_written() const { return bytes_written_; }

 private:
  struct Request {
    int stream;
    bool write;
    int bytes;
    bool scattered;
    sc_core::sc_event* done;
  };
  void serve();
  double peak_bytes_per_ns_;
  DdrEfficiency eff_;
  std::deque<Request> queue_;
  sc_core::sc_event arrived_;
  bool stop_ = false;
  int last_stream_ = -1;
  bool last_write_ = false;
  double busy_ns_ = 0, bytes_read_ = 0, bytes_written_ = 0;
};

/// A kernel (or any pipelined block: broadcast, width converter) as its loop: `iterations` at
/// `iters_per_cycle`; input elements consumed evenly over iterations [0, in_end_iter), output
/// elements produced evenly over [out_start_iter, iterations) (a stencil's line-buffer fill and
/// flush); the first output `latency_cycles` after it is computed (pipeline depth).
struct KernelSpec {
  std::string name;
  int64_t iterations = 0;
  double iters_per_cycle = 1;
  int64_t in_elems = 0;
  int64_t in_end_iter = 0;
  int64_t out_elems = 0;
  int64_t out_start_iter = 0;
  int64_t latency_cycles = 0;
  /// Iterations simulated per step: FIFOs must hold at least two steps' elements. Long calls
  /// (integrate's millions of voxels) take larger steps with larger FIFOs: the same rates, fewer
  /// events.
  int64_t step = 64;
};

/// One interval of activity of a named unit (for the Gantt chart and the utilisations).
struct Activity {
  std::string unit;
  std::string task;
  int frame = 0;
  int level = 0;
  double start_ns = 0, end_ns = 0;
};

/// The blocks of one SoC: DRAM, ports, the PS, the clock. Owns nothing of a call.
class Soc {
 public:
  Soc(const Part& part, double clock_mhz);
  ~Soc();
  Soc(const Soc&) = delete;
  Soc& operator=(const Soc&) = delete;
  /// Simulated nanoseconds since this Soc was made (SystemC time runs on across runs).
  double now_ns() const;
  /// Runs the simulation until every spawned process has finished or waits forever.
  void run();
  double cycle_ns() const { return cycle_ns_; }
  const Part& part() const { return part_; }
  Ddr& ddr() { return ddr_; }
  Resource& port_read(int p) { return port_read_.at(p); }
  Resource& port_write(int p) { return port_write_.at(p); }
  Resource& ps() { return ps_; }

  /// The spawned processes of a call's blocks. Each returns at once; `done` is notified (and
  /// *finished set) when the block has moved its last element. A read's `burst_bytes` (0: the
  /// part's) and `scattered` describe a master that fetches small non-consecutive pieces.
  void spawn_dma_read(int port, int stream, int64_t bytes, int elem_bits, StreamFifo* out, Activity* rec,
                      sc_core::sc_event* done, int* finished, int burst_bytes = 0, bool scattered = false);
  void spawn_dma_write(int port, int stream, int64_t bytes, int elem_bits, StreamFifo* in, Activity* rec,
                       sc_core::sc_event* done, int* finished, int burst_bytes = 0);
  void spawn_kernel(const KernelSpec& k, StreamFifo* in, std::vector<StreamFifo*> outs, Activity* rec,
                    sc_core::sc_event* done, int* finished);

 private:
  const Part& part_;
  double cycle_ns_;
  double t0_ns_;
  Ddr ddr_;
  std::deque<Resource> port_read_, port_write_;
  Resource ps_;
};

}  // namespace sim
}  // namespace fpga
}  // namespace hf
