// Google Benchmark microbenchmarks: every kernel under every schedule on real synthetic frames
// (320x240 compute size, 256^3 volume after 8 integrated frames). ctest label `bench`; not part
// of the default test command. Run: build/bin/bench_kernels [--benchmark_filter=raycast]
// BM_integrate_dense / BM_raycast_dense: the same frames in a 4.8 m volume (18.75 mm voxels, the
// configuration of `hlsfusion bench --volume-size 4.8 --init-pose 0.5,0.5,0.16`), where integrate
// visits about 4x the voxels and the raycast takes more samples per ray.
// BM_integrate_saturated: the 4.8 m volume after its last frame was integrated 100 more times,
// so that its free space sits at the weight cap: the state of a long run over a room seen
// many times, where fast integrate skips saturated bricks (integrate_saturation.hpp).
// BM_exp_neg_exact/P: bilateral_filter's exact range weight on 65,536 arguments in [0, 2] (one
// thread; items_per_second = exps per second), P = 0 SSE, 1 AVX2, 2 AVX2 + FMA (an error line
// where the CPU lacks the path).
#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <vector>

#include "hlsfusion/kernels.hpp"
#include "io/synthetic/synthetic.hpp"
#include "kernels/bilateral_filter/exp_neg_exact.hpp"
#include "kernels/simd_dispatch.hpp"

namespace hf {
namespace {

/// One realistic set of inputs for every kernel, built once with the ref schedule.
struct Inputs {
  Intrinsics K;
  DepthFrame frame;
  Image<float> depth, filtered, half;
  Image<Vec3f> vertex, normal, model_vertex, model_normal;
  Volume volume;
  Pose pose;

  /// The volume's side in metres and the camera's start as fractions of it (the CLI's --init-pose).
  Inputs(float volume_size_m, const Eigen::Vector3f& start_fraction) : volume(256, volume_size_m) {
    io::SyntheticOptions o;
    o.trajectory_path = io::default_trajectory_path();
    io::SyntheticDataset data(o);
    K = data.info().camera.scaled(2);
    Pose p0 = Pose::Identity();
    p0.topRightCorner<3, 1>() = start_fraction * volume_size_m;
    const Eigen::Matrix4d gt0_inv = data.info().ground_truth[0].pose.inverse();
    for (int i = 0; i < 8; ++i) {
      frame = data.frame(i);
      pose = (p0.cast<double>() * gt0_inv * data.info().ground_truth[i].pose).cast<float>();
      mm2m_sample(depth, frame.depth, {2, frame.units_per_metre});
      integrate(volume, depth, K, pose, {});
    }
    bilateral_filter(filtered, depth, {});
    half_sample(half, filtered, {});
    depth2vertex(vertex, filtered, K);
    vertex2normal(normal, vertex);
    raycast(model_vertex, model_normal, depth.width, depth.height, volume, K, pose, {});
  }
};

}  // namespace

Inputs& inputs() {
  static Inputs in(8.0f, Eigen::Vector3f(0.5f, 0.5f, 0.15f));  // the synthetic suggested start
  return in;
}
Inputs& dense_inputs() {
  static Inputs in(4.8f, Eigen::Vector3f(0.5f, 0.5f, 0.16f));
  return in;
}
const Volume& saturated_volume() {
  static const Volume vol = [] {
    const Inputs& in = dense_inputs();
    Volume v = in.volume;
    for (int i = 0; i < 100; ++i) integrate(v, in.depth, in.K, in.pose, {}, Schedule::fast);
    return v;
  }();
  return vol;
}

namespace {

Schedule schedule_of(const benchmark::State& st) { return static_cast<Schedule>(st.range(0)); }

void BM_mm2m_sample(benchmark::State& st) {
  Image<float> out;
  for (auto _ : st) mm2m_sample(out, inputs().frame.depth, {2, inputs().frame.units_per_metre}, schedule_of(st));
}
void BM_bilateral_filter(benchmark::State& st) {
  Image<float> out;
  for (auto _ : st) bilateral_filter(out, inputs().depth, {}, schedule_of(st));
}
void BM_half_sample(benchmark::State& st) {
  Image<float> out;
  for (auto _ : st) half_sample(out, inputs().filtered, {}, schedule_of(st));
}
void BM_depth2vertex(benchmark::State& st) {
  Image<Vec3f> out;
  for (auto _ : st) depth2vertex(out, inputs().filtered, inputs().K, schedule_of(st));
}
void BM_vertex2normal(benchmark::State& st) {
  Image<Vec3f> out;
  for (auto _ : st) vertex2normal(out, inputs().vertex, schedule_of(st));
}
void BM_track_reduce(benchmark::State& st) {
  Inputs& in = inputs();
  Image<TrackData> scratch;
  ReduceSums sums;
  for (auto _ : st)
    track_reduce(sums, scratch, in.vertex, in.normal, in.model_vertex, in.model_normal, in.pose, in.pose, in.K, {},
                 schedule_of(st));
}
void time_integrate(benchmark::State& st, const Inputs& in, const Volume& start) {
  Volume vol = start;
  for (auto _ : st) integrate(vol, in.depth, in.K, in.pose, {}, schedule_of(st));
}
void time_raycast(benchmark::State& st, const Inputs& in) {
  Image<Vec3f> v, n;
  for (auto _ : st) raycast(v, n, in.depth.width, in.depth.height, in.volume, in.K, in.pose, {}, schedule_of(st));
}
void BM_integrate(benchmark::State& st) { time_integrate(st, inputs(), inputs().volume); }
void BM_raycast(benchmark::State& st) { time_raycast(st, inputs()); }
void BM_integrate_dense(benchmark::State& st) { time_integrate(st, dense_inputs(), dense_inputs().volume); }
void BM_integrate_saturated(benchmark::State& st) { time_integrate(st, dense_inputs(), saturated_volume()); }
void BM_raycast_dense(benchmark::State& st) { time_raycast(st, dense_inputs()); }

void BM_exp_neg_exact(benchmark::State& st) {
  using Path = void (*)(const float*, float*, int);
  const Path paths[] = {fast::exp_neg_exact, fast::exp_neg_exact_avx2, fast::exp_neg_exact_fma};
  const int path = static_cast<int>(st.range(0));
  if ((path == 1 && !fast::cpu_has_avx2()) || (path == 2 && !fast::cpu_has_fma())) {
    st.SkipWithError("this CPU lacks the path");
    return;
  }
  std::vector<float> u(1 << 16), out(u.size());
  std::mt19937 gen(1);
  std::uniform_real_distribution<float> uniform(0.0f, 2.0f);  // d^2 / (2 sigma^2) of typical neighbours
  for (float& x : u) x = uniform(gen);
  for (auto _ : st) {
    paths[path](u.data(), out.data(), static_cast<int>(u.size()));
    benchmark::DoNotOptimize(out.data());
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations()) * static_cast<int64_t>(u.size()));
}

#define HF_BENCH(fn) \
  BENCHMARK(fn)->Arg(static_cast<int>(Schedule::ref))->Arg(static_cast<int>(Schedule::fast))->Unit(benchmark::kMillisecond)
HF_BENCH(BM_mm2m_sample);
HF_BENCH(BM_bilateral_filter);
HF_BENCH(BM_half_sample);
HF_BENCH(BM_depth2vertex);
HF_BENCH(BM_vertex2normal);
HF_BENCH(BM_track_reduce);
HF_BENCH(BM_integrate);
HF_BENCH(BM_raycast);
HF_BENCH(BM_integrate_dense);
HF_BENCH(BM_raycast_dense);
HF_BENCH(BM_integrate_saturated);
BENCHMARK(BM_exp_neg_exact)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hf

int main(int argc, char** argv) {
  hf::inputs();  // build the inputs (renders and integrates 8 frames) before anything is timed
  hf::dense_inputs();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
