// Dispatch: names round-trip, unknown names are rejected, and a schedule a kernel does not have
// is reported with the kernel's and the schedule's names (never silently run as another).
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

#include "hlsfusion/kernels.hpp"
#include "kernel_test_util.hpp"

namespace hf::test {
namespace {

const Kernel kAllKernels[] = {Kernel::mm2m_sample, Kernel::bilateral_filter, Kernel::half_sample,
                              Kernel::depth2vertex, Kernel::vertex2normal,    Kernel::track,
                              Kernel::reduce,       Kernel::update_pose,      Kernel::check_pose,
                              Kernel::integrate,    Kernel::raycast};
const char* const kThesisNames[] = {"mm2m_sample", "bilateral_filter", "half_sample", "depth2vertex",
                                    "vertex2normal", "track", "reduce", "update_pose",
                                    "check_pose", "integrate", "raycast"};

TEST(Dispatch, KernelNamesRoundTrip) {
  static_assert(sizeof(kAllKernels) / sizeof(kAllKernels[0]) == kKernelCount);
  for (int i = 0; i < kKernelCount; ++i) {
    EXPECT_STREQ(kernel_name(kAllKernels[i]), kThesisNames[i]);
    EXPECT_EQ(parse_kernel(kThesisNames[i]), kAllKernels[i]);
  }
}

TEST(Dispatch, ScheduleNamesRoundTrip) {
  for (Schedule s : {Schedule::ref, Schedule::fast, Schedule::hw}) EXPECT_EQ(parse_schedule(schedule_name(s)), s);
  EXPECT_STREQ(schedule_name(Schedule::ref), "ref");
  EXPECT_STREQ(schedule_name(Schedule::fast), "fast");
  EXPECT_STREQ(schedule_name(Schedule::hw), "hw");
}

TEST(Dispatch, UnknownNamesRejected) {
  for (const char* bad : {"", "bogus", "reference", "fastest"}) {
    EXPECT_THROW(parse_schedule(bad), std::invalid_argument) << "'" << bad << "'";
  }
  for (const char* bad : {"", "bilateralFilterKernel", "bilateral", "raycast2", "mm2meters"}) {
    EXPECT_THROW(parse_kernel(bad), std::invalid_argument) << "'" << bad << "'";
  }
  try {
    parse_kernel("no_such_kernel");
    FAIL() << "parse_kernel accepted an unknown name";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_kernel"), std::string::npos)
        << "the message should quote the bad name: " << e.what();
  }
}

TEST(Dispatch, ScheduleTableDefaultsToRef) {
  ScheduleTable t;
  for (Kernel k : kAllKernels) EXPECT_EQ(t[k], Schedule::ref);
  t[Kernel::integrate] = Schedule::fast;
  EXPECT_EQ(t[Kernel::integrate], Schedule::fast);
  EXPECT_EQ(t[Kernel::raycast], Schedule::ref);
  EXPECT_EQ(ScheduleTable(Schedule::hw)[Kernel::track], Schedule::hw);
}

/// Calls kernel `k` on tiny valid inputs with schedule `s`.
void call_kernel(Kernel k, Schedule s) {
  const Intrinsics K{8, 8, 3.5f, 2.5f};
  const Image<float> depth(8, 6, 1.0f);
  Image<float> f;
  Image<Vec3f> v(8, 6, Vec3f{0, 0, 1}), n(8, 6, Vec3f{0, 0, -1});
  Image<TrackData> t(8, 6);
  ReduceSums sums;
  Pose pose = Pose::Identity();
  Volume vol(8, 2.0f);
  switch (k) {
    case Kernel::mm2m_sample: mm2m_sample(f, Image<uint16_t>(16, 12, 1000), {}, s); break;
    case Kernel::bilateral_filter: bilateral_filter(f, depth, {}, s); break;
    case Kernel::half_sample: half_sample(f, depth, {}, s); break;
    case Kernel::depth2vertex: depth2vertex(v, depth, K, s); break;
    case Kernel::vertex2normal: vertex2normal(n, v, s); break;
    case Kernel::track: track(t, v, n, v, n, pose, pose, K, {}, s); break;
    case Kernel::reduce: reduce(sums, t, s); break;
    case Kernel::update_pose: update_pose(pose, sums, {}, s); break;
    case Kernel::check_pose: check_pose(pose, Pose::Identity(), sums, 8, 6, {}, s); break;
    case Kernel::integrate: integrate(vol, depth, K, to_pose(translation(1, 1, 0)), {}, s); break;
    case Kernel::raycast: raycast(v, n, 8, 6, vol, K, pose, {}, s); break;
  }
}

TEST(Dispatch, RefRunsEveryKernel) {
  for (Kernel k : kAllKernels) EXPECT_NO_THROW(call_kernel(k, Schedule::ref)) << kernel_name(k);
}

TEST(Dispatch, OtherSchedulesRunOrNameKernelAndSchedule) {
  // A schedule that exists runs (its results are compared with ref elsewhere); one that does
  // not must throw std::invalid_argument naming both, so a user knows what to change.
  for (Kernel k : kAllKernels) {
    for (Schedule s : {Schedule::fast, Schedule::hw}) {
      SCOPED_TRACE(std::string(kernel_name(k)) + " / " + schedule_name(s));
      try {
        call_kernel(k, s);
      } catch (const std::invalid_argument& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(kernel_name(k)), std::string::npos) << "message lacks the kernel name: " << msg;
        EXPECT_NE(msg.find(schedule_name(s)), std::string::npos) << "message lacks the schedule name: " << msg;
      } catch (const std::exception& e) {
        ADD_FAILURE() << "threw something other than std::invalid_argument: " << e.what();
      } catch (...) {
        ADD_FAILURE() << "threw a non-std exception";
      }
    }
  }
}

}  // namespace
}  // namespace hf::test
