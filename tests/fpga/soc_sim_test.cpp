// The timed blocks on their own: a port moves one beat per cycle, a narrow stream one element per
// cycle, the DRAM controller saturates at its efficiency, a slow kernel back-pressures its DMAs.
#include <gtest/gtest.h>

#include "fpga/model/part.hpp"
#include "fpga/model/soc_sim.hpp"

namespace hf::fpga {
namespace {

struct Done {
  sc_core::sc_event event;
  int finished = 0;
};

/// A sink that consumes `elems` elements at one per cycle.
sim::KernelSpec sink(int64_t elems) {
  sim::KernelSpec k;
  k.name = "sink";
  k.iterations = elems;
  k.in_elems = elems;
  k.in_end_iter = elems;
  return k;
}

/// One DMA read of `bytes` as `elem_bits` elements into a sink; returns the transfer's ns.
double read_alone(int64_t bytes, int elem_bits) {
  const Part& part = part_by_name("zynq7020");
  sim::Soc soc(part, 100);
  sim::StreamFifo fifo(256);
  sim::Activity dma, k;
  Done d1, d2;
  soc.spawn_dma_read(0, 0, bytes, elem_bits, &fifo, &dma, &d1.event, &d1.finished);
  soc.spawn_kernel(sink(bytes * 8 / elem_bits), &fifo, {}, &k, &d2.event, &d2.finished);
  soc.run();
  EXPECT_EQ(d1.finished, 1);
  EXPECT_EQ(d2.finished, 1);
  return k.end_ns - dma.start_ns;
}

TEST(SocSim, WideElementsCrossA64BitPortInTwoBeats) {
  // depth2vertex's 128-bit points: 76800 of them take 153600 cycles (thesis 5.3.1).
  const double ns = read_alone(76800 * 16, 128);
  EXPECT_NEAR(ns, 153600 * 10.0, 0.01 * 153600 * 10.0);
}

TEST(SocSim, NarrowStreamsMoveOneElementPerCycle) {
  // 32-bit floats: the DMA's stream side, not the port's two per beat, sets the pace.
  const double ns = read_alone(76800 * 4, 32);
  EXPECT_NEAR(ns, 76800 * 10.0, 0.01 * 76800 * 10.0);
}

TEST(SocSim, DramSaturatesAtTheControllersEfficiency) {
  // Eight reading DMAs asking 8 x 800 MB/s of a 4264 MB/s DRAM: every burst follows another
  // stream's, so the controller serves reads at its random-read efficiency.
  Part part = part_by_name("zynq7020");
  part.ports = 8;
  sim::Soc soc(part, 100);
  constexpr int kStreams = 8;
  constexpr int64_t kBytes = 1 << 20;
  std::vector<std::unique_ptr<sim::StreamFifo>> fifos;
  std::vector<sim::Activity> rec(2 * kStreams);
  std::vector<Done> done(2 * kStreams);
  for (int s = 0; s < kStreams; ++s) {
    fifos.push_back(std::make_unique<sim::StreamFifo>(256));
    soc.spawn_dma_read(s, s, kBytes, 64, fifos.back().get(), &rec[s], &done[s].event, &done[s].finished);
    soc.spawn_kernel(sink(kBytes / 8), fifos.back().get(), {}, &rec[kStreams + s], &done[kStreams + s].event,
                     &done[kStreams + s].finished);
  }
  soc.run();
  double end = 0;
  for (int s = 0; s < kStreams; ++s) end = std::max(end, rec[s].end_ns);
  const double mb_s = kStreams * kBytes / end * 1e3;
  EXPECT_NEAR(mb_s, part.ddr_peak_mb_s * part.ddr.read_random, 0.03 * part.ddr_peak_mb_s);
  EXPECT_NEAR(soc.ddr().bytes_read(), kStreams * kBytes, 0.5);
}

TEST(SocSim, ASlowKernelBackPressuresBothDmas) {
  const Part& part = part_by_name("zynq7020");
  sim::Soc soc(part, 100);
  sim::StreamFifo in(256), out(256);
  sim::KernelSpec k = sink(40000);
  k.iters_per_cycle = 0.25;  // one element every four cycles
  k.out_elems = 40000;
  sim::Activity r_in, r_k, r_out;
  Done d[3];
  soc.spawn_dma_read(0, 0, 40000 * 4, 32, &in, &r_in, &d[0].event, &d[0].finished);
  soc.spawn_kernel(k, &in, {&out}, &r_k, &d[1].event, &d[1].finished);
  soc.spawn_dma_write(1, 1, 40000 * 4, 32, &out, &r_out, &d[2].event, &d[2].finished);
  soc.run();
  for (const Done& x : d) EXPECT_EQ(x.finished, 1);
  EXPECT_NEAR(r_out.end_ns, 4 * 40000 * 10.0, 0.02 * 4 * 40000 * 10.0);
  // The reader could run 4x faster; the FIFO's back-pressure holds it to the kernel's pace.
  EXPECT_GT(r_in.end_ns, 0.9 * 4 * 40000 * 10.0);
}

}  // namespace
}  // namespace hf::fpga
