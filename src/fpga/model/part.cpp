// The part descriptions. Measured or data-sheet values say so; estimates say what they stand for.
#include "fpga/model/part.hpp"

#include <stdexcept>

namespace hf {
namespace fpga {

namespace {

Part zynq7020() {
  Part p;
  p.name = "zynq7020";
  p.device = "xc7z020 (ZedBoard: Zynq-7020, 512 MiB DDR3-1066 x32)";
  p.clock_mhz = 100;
  p.ports = 5;
  p.port_bits = 64;
  p.ddr_peak_mb_s = 4264;
  p.ddr = {0.97, 0.92, 0.90, 0.87, 0.75};
  p.burst_bytes = 128;
  p.dma_outstanding = 6;
  p.ddr_latency_ns = 150;
  p.call_overhead_us = 5;
  p.budget = {280, 220, 106400, 53200};
  p.ps_cpu = "dual Cortex-A9 at 667 MHz (one core runs the loop)";
  p.ps_speed_vs_a9 = 1;
  p.sources = {
      {"clock_mhz", "thesis 5.2.2: every IP core at 10 ns"},
      {"ports", "thesis 5.2.2-5.3: four AXI_HP ports and the ACP, so at most five coexisting accelerators"},
      {"port_bits", "thesis 5.2.2 / UG585: 64-bit HP ports, one beat per cycle per direction (800 MB/s at 100 MHz)"},
      {"ddr_peak_mb_s", "DDR3-1066 x 32 bit = 4,264 MB/s (the figure the thesis quotes from [24])"},
      {"ddr.read/write", "UG585 table 22-5 (DDR controller efficiency): reads 97 % sequential / 92 % random, "
                         "writes 90 % / 87 %"},
      {"ddr.mixed", "UG585 22.3.2: the controller is designed for ~75 % maximum efficiency; its 79 % random "
                    "read+write test 'is not worst case'. Used for a burst that turns the bus around"},
      {"burst_bytes", "AXI DMA default: bursts of 16 beats of 64 bits"},
      {"dma_outstanding", "PG022 (AXI DataMover, the AXI DMA's engine): its store-and-forward buffer allows up to six "
                          "outstanding requests on MM2S; taken for S2MM too"},
      {"ddr_latency_ns", "estimate: HP port to DRAM and back beyond the controller's own time (~15 cycles at 100 MHz)"},
      {"call_overhead_us", "estimate, not measured in the thesis: the PS writes a call's AXI-Lite and DMA "
                           "registers over the GP port (~16 accesses of ~0.2 us) and takes its completion interrupt"},
      {"budget", "xc7z020 data sheet: 280 BRAM18K, 220 DSP48E1, 106,400 FF, 53,200 LUT"},
      {"ps_speed_vs_a9", "1: the ZedBoard's Cortex-A9 is the CPU of thesis table 3.1"},
  };
  return p;
}

Part zu9eg() {
  Part p;
  p.name = "zu9eg";
  p.device = "xczu9eg (ZCU102: Zynq UltraScale+, PS DDR4 x64)";
  p.clock_mhz = 300;
  p.ports = 4;
  p.port_bits = 128;
  p.ddr_peak_mb_s = 17064;
  p.ddr = {0.97, 0.92, 0.90, 0.87, 0.75};
  p.burst_bytes = 256;
  p.dma_outstanding = 8;
  p.ddr_latency_ns = 120;
  p.call_overhead_us = 2;
  p.budget = {1824, 2520, 548160, 274080};
  p.ps_cpu = "quad Cortex-A53 at 1.2 GHz (one core runs the loop)";
  p.ps_speed_vs_a9 = 1.8;
  p.sources = {
      {"clock_mhz", "300 MHz: the HP ports run up to 333 MHz and pipelined HLS designs of this size close "
                    "timing near 300 MHz on -2 UltraScale+ parts; override with --clock-mhz"},
      {"ports", "four S_AXI_HP{0..3}_FPD ports (the HPC and ACP ports are left to coherent masters)"},
      {"port_bits", "128-bit HP ports (UG1085)"},
      {"ddr_peak_mb_s", "assumed: 64-bit DDR4 at 2,133 MT/s = 17,064 MB/s"},
      {"ddr", "assumed equal to the Zynq-7000 controller's (UG585 table 22-5): no per-pattern table is "
              "published for the ZynqMP DDRC"},
      {"burst_bytes", "AXI DMA bursts of 16 beats of 128 bits"},
      {"dma_outstanding", "estimate"},
      {"ddr_latency_ns", "estimate"},
      {"call_overhead_us", "estimate: the Cortex-A53's register accesses and interrupt, about 2.5x faster than the A9's"},
      {"budget", "xczu9eg data sheet (DS891): 912 BRAM36 = 1,824 BRAM18K, 2,520 DSP48E2, 548,160 FF, 274,080 LUT"},
      {"ps_speed_vs_a9", "assumed 1.8: the clock ratio 1.2 GHz / 667 MHz, taking the in-order dual-issue A53 and "
                         "the out-of-order A9 as alike per clock on this code (not measured)"},
  };
  return p;
}

}  // namespace

Part with_parameter(Part p, const std::string& name, double v) {
  auto positive = [&](double lo, double hi) {
    if (!(v >= lo && v <= hi))
      throw std::invalid_argument("part parameter " + name + " = " + std::to_string(v) + " is outside [" +
                                  std::to_string(lo) + ", " + std::to_string(hi) + "]");
  };
  auto integer = [&](double lo, double hi) {
    positive(lo, hi);
    if (v != static_cast<int>(v)) throw std::invalid_argument("part parameter " + name + " must be a whole number");
    return static_cast<int>(v);
  };
  if (name == "clock_mhz") positive(1, 1000), p.clock_mhz = v;
  else if (name == "ports") p.ports = integer(1, 16);
  else if (name == "port_bits") p.port_bits = integer(8, 1024);
  else if (name == "ddr_peak_mb_s") positive(1, 1e6), p.ddr_peak_mb_s = v;
  else if (name == "ddr.read_sequential") positive(0.01, 1), p.ddr.read_sequential = v;
  else if (name == "ddr.read_random") positive(0.01, 1), p.ddr.read_random = v;
  else if (name == "ddr.write_sequential") positive(0.01, 1), p.ddr.write_sequential = v;
  else if (name == "ddr.write_random") positive(0.01, 1), p.ddr.write_random = v;
  else if (name == "ddr.mixed") positive(0.01, 1), p.ddr.mixed = v;
  else if (name == "burst_bytes") p.burst_bytes = integer(8, 4096);
  else if (name == "dma_outstanding") p.dma_outstanding = integer(1, 64);
  else if (name == "ddr_latency_ns") positive(0, 1e5), p.ddr_latency_ns = v;
  else if (name == "call_overhead_us") positive(0, 1e5), p.call_overhead_us = v;
  else if (name == "ps_speed_vs_a9") positive(0.01, 100), p.ps_speed_vs_a9 = v;
  else
    throw std::invalid_argument("unknown part parameter '" + name +
                                "' (clock_mhz, ports, port_bits, ddr_peak_mb_s, ddr.read_sequential, ddr.read_random, "
                                "ddr.write_sequential, ddr.write_random, ddr.mixed, burst_bytes, dma_outstanding, "
                                "ddr_latency_ns, call_overhead_us, ps_speed_vs_a9)");
  p.sources.push_back({name, "set by the user to " + std::to_string(v)});
  return p;
}

const std::vector<Part>& parts() {
  static const std::vector<Part> all = {zynq7020(), zu9eg()};
  return all;
}

const Part& part_by_name(const std::string& name) {
  std::string known;
  for (const Part& p : parts()) {
    if (p.name == name) return p;
    known += (known.empty() ? "" : ", ") + p.name;
  }
  throw std::invalid_argument("unknown part '" + name + "' (known: " + known + ")");
}

}  // namespace fpga
}  // namespace hf
