#pragma once
// Part descriptions for the timed SoC model: every number the model uses about a device lives
// here, once, the same for every architecture (ARCHITECTURE.md "System model": a parameter lives
// in the part, never in an architecture). Each field says where its value comes from; docs/fpga.md
// lists them and `hlsfusion fpga --part P --json` reports them.
#include <string>
#include <vector>

namespace hf {
namespace fpga {

/// DRAM controller efficiency (data moved / peak) by access pattern, as a fraction.
struct DdrEfficiency {
  double read_sequential;   ///< one read stream, consecutive addresses
  double read_random;       ///< reads of several interleaved streams (rows change between bursts)
  double write_sequential;  ///< one write stream
  double write_random;      ///< writes of several interleaved streams
  double mixed;             ///< a burst whose direction differs from the one before (bus turnaround + row change)
};

/// Resources of the programmable logic.
struct ResourceBudget {
  int bram18k = 0;
  int dsp = 0;
  int ff = 0;
  int lut = 0;
};

struct Part {
  std::string name;         ///< as --part spells it
  std::string device;       ///< the device and board it describes
  double clock_mhz = 100;   ///< default fabric clock of the accelerators, DMAs and ports
  int ports = 0;            ///< PS-PL memory ports an accelerator's DMA can own (HP, plus ACP on Zynq-7000)
  int port_bits = 64;       ///< data width of one port, per direction (read and write channels are separate)
  double ddr_peak_mb_s = 0; ///< DRAM interface peak bandwidth
  DdrEfficiency ddr;        ///< controller efficiency per access pattern
  int burst_bytes = 128;    ///< bytes per AXI burst a DMA issues (16 beats of 64 bits)
  int dma_outstanding = 6;  ///< bursts one DMA channel keeps in flight
  double ddr_latency_ns = 150;  ///< a burst's trip PL -> DRAM -> PL beyond its controller time (pipelined)
  double call_overhead_us = 5;  ///< PS cost of one accelerator call: AXI-Lite + DMA registers, completion interrupt
  ResourceBudget budget;
  /// The PS's CPU, for kernels left on it (hlsfusion fpga --arch full / --select): its speed on
  /// this code against the ZedBoard's Cortex-A9 at 667 MHz, whose per-kernel times thesis
  /// table 3.1 gives.
  std::string ps_cpu;
  double ps_speed_vs_a9 = 1;
  /// (parameter, where its value comes from), for the docs and the JSON report.
  std::vector<std::pair<std::string, std::string>> sources;
};

/// `part` with one parameter changed, for what-if questions: clock_mhz, ports, port_bits,
/// ddr_peak_mb_s, ddr.read_sequential, ddr.read_random, ddr.write_sequential, ddr.write_random,
/// ddr.mixed, burst_bytes, dma_outstanding, ddr_latency_ns, call_overhead_us,
/// ps_speed_vs_a9. An unknown name or
/// an out-of-range value: std::invalid_argument naming it. The change is recorded in `sources`.
Part with_parameter(Part part, const std::string& name, double value);

/// The parts the model knows: "zynq7020" (ZedBoard, the thesis's board) and "zu9eg" (ZCU102).
const std::vector<Part>& parts();
/// The part called `name`; anything else: std::invalid_argument listing the known parts.
const Part& part_by_name(const std::string& name);

}  // namespace fpga
}  // namespace hf
