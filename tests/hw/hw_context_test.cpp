// The hw schedule's state is its caller's (include/hlsfusion/hw_context.hpp): two contexts used
// on two threads at once keep their own counts and their own AXI buffers, a dispatch call with
// a context counts into it alone, and one without counts into the calling thread's context.
#include <gtest/gtest.h>

#include <thread>

#include "hlsfusion/hw_context.hpp"
#include "kernels/hw.hpp"
#include "kernels/hw_scratch.hpp"
#include "kernels/ref.hpp"

namespace hf::test {
namespace {

/// A depth ramp of w x h (metres), so results depend on the size.
Image<float> ramp(int w, int h) {
  Image<float> d(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) d(x, y) = 1.0f + 0.01f * x + 0.02f * y;
  return d;
}

struct Maps {
  Image<Vec3f> vertex;
  Image<Vec3f> normal;
};

/// `calls` rounds of depth2vertex then vertex2normal at w x h in `ctx`.
Maps run(hw::HwContext& ctx, int w, int h, int calls) {
  const Image<float> d = ramp(w, h);
  const Intrinsics K{100.0f, 100.0f, w / 2.0f, h / 2.0f};
  Maps r;
  for (int i = 0; i < calls; ++i) {
    hw::depth2vertex(ctx, r.vertex, d, K);
    hw::vertex2normal(ctx, r.normal, r.vertex);
  }
  return r;
}

uint64_t calls(const hw::HwContext& ctx, Kernel k) { return ctx.counters.calls[static_cast<int>(k)]; }

TEST(HwContext, TwoThreadsKeepTheirOwnCountsAndBuffers) {
  hw::HwContext a, b;
  Maps ra, rb;
  std::thread ta([&] { ra = run(a, 64, 48, 7); });
  std::thread tb([&] { rb = run(b, 40, 30, 11); });
  ta.join();
  tb.join();
  EXPECT_EQ(calls(a, Kernel::depth2vertex), 7u);
  EXPECT_EQ(calls(a, Kernel::vertex2normal), 7u);
  EXPECT_EQ(calls(b, Kernel::depth2vertex), 11u);
  EXPECT_EQ(calls(b, Kernel::vertex2normal), 11u);
  ASSERT_NE(a.scratch_if_any(), nullptr);
  ASSERT_NE(b.scratch_if_any(), nullptr);
  EXPECT_NE(a.scratch_if_any(), b.scratch_if_any());
  // Each context's buffers hold its own last call (64x48 and 40x30 point words).
  EXPECT_EQ(a.scratch_if_any()->words_out.size(), 64u * 48u);
  EXPECT_EQ(b.scratch_if_any()->words_out.size(), 40u * 30u);
  EXPECT_NE(a.scratch_if_any()->words_out.data(), b.scratch_if_any()->words_out.data());

  // Results are those of a run alone in a fresh context.
  hw::HwContext alone;
  const Maps sa = run(alone, 64, 48, 1), sb = run(alone, 40, 30, 1);
  ASSERT_EQ(ra.normal.data.size(), sa.normal.data.size());
  ASSERT_EQ(rb.normal.data.size(), sb.normal.data.size());
  for (size_t i = 0; i < sa.normal.data.size(); ++i) {
    ASSERT_EQ(ra.vertex.data[i].z, sa.vertex.data[i].z) << i;
    ASSERT_EQ(ra.normal.data[i].x, sa.normal.data[i].x) << i;
  }
  for (size_t i = 0; i < sb.normal.data.size(); ++i) ASSERT_EQ(rb.normal.data[i].y, sb.normal.data[i].y) << i;
}

TEST(HwContext, DispatchCountsIntoTheGivenContextOrTheThreadsOwn) {
  const Image<float> d = ramp(32, 24);
  const Intrinsics K{100.0f, 100.0f, 16.0f, 12.0f};
  Image<Vec3f> v;
  hw::HwContext mine;
  const uint64_t thread_before = calls(hw::thread_context(), Kernel::depth2vertex);
  depth2vertex(v, d, K, Schedule::hw, &mine);
  depth2vertex(v, d, K, Schedule::hw, &mine);
  EXPECT_EQ(calls(mine, Kernel::depth2vertex), 2u);
  EXPECT_EQ(calls(hw::thread_context(), Kernel::depth2vertex), thread_before) << "a given context takes the counts";
  depth2vertex(v, d, K, Schedule::hw);
  EXPECT_EQ(calls(hw::thread_context(), Kernel::depth2vertex), thread_before + 1);
  EXPECT_EQ(calls(mine, Kernel::depth2vertex), 2u);
  depth2vertex(v, d, K, Schedule::fast, &mine);  // ref and fast ignore the context
  EXPECT_EQ(calls(mine, Kernel::depth2vertex), 2u);

  // Another thread's own context is another object.
  const hw::HwContext* other = nullptr;
  std::thread t([&] { other = &hw::thread_context(); });
  t.join();
  EXPECT_NE(other, &hw::thread_context());
}

TEST(HwContext, ResetClearsOnlyItsOwnCounts) {
  hw::HwContext a, b;
  run(a, 16, 8, 2);
  run(b, 16, 8, 3);
  a.reset_counters();
  EXPECT_EQ(calls(a, Kernel::depth2vertex), 0u);
  EXPECT_EQ(calls(b, Kernel::depth2vertex), 3u);
}

}  // namespace
}  // namespace hf::test
