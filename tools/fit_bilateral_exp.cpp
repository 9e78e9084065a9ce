// fit_bilateral_exp: fits the bilateral filter's piecewise-linear range weight (thesis section
// 4.1.2, figure 4.4) to the arguments real frames produce, and writes the hw schedule's header.
//
// The range weight is exp(-u), u = (I_n - I_c)^2 / (2 e_delta^2), evaluated for every neighbour
// of every window. Most neighbours lie on the centre's own surface (u near 0), few across a
// depth edge (u large, weight ~ 0), so an approximation only needs to be good where arguments
// actually fall. The tool
//   1. runs ref's mm2m_sample on frames (synthetic room along the ICL-NUIM lr2 trajectory with
//      the sensor noise model by default, or a TUM / ICL-NUIM / SLAMBench dataset via --dataset),
//   2. builds the histogram of u over all window pairs the filter weighs (both pixels > 0),
//   3. fits (u1, y1, u2) of pwl_exp_neg (bilateral_filter_pixel.hpp) by least squares weighted by
//      that histogram: a grid over (u1, u2) with y1 in closed form (the pwl is linear in y1),
//      then a finer grid around the best point,
//   4. prints the parameters and errors (weighted RMS, max over [0, 16], and the float filter's
//      mean relative error against ref's exact exp on the same frames),
//   5. with --out, writes the header (first comment: the exact command).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "hlsfusion/kernels.hpp"
#include "io/dataset.hpp"
#include "io/synthetic/synthetic.hpp"
#include "kernels/bilateral_filter/bilateral_filter_math.hpp"

namespace {

constexpr double kUMax = 16.0;        // exp(-16) = 1.1e-7: beyond this every weight is 0 anyway
constexpr int kBinsPerUnit = 256;
constexpr int kBins = static_cast<int>(kUMax) * kBinsPerUnit;

struct Options {
  std::string dataset;  // empty: synthetic
  std::vector<size_t> frames{0, 150, 300, 450, 600, 750};
  int ratio = 2;
  int radius = 2;
  float e_delta_m = 0.1f;
  bool noise = true;
  std::string out;
};

[[noreturn]] void usage(const char* why) {
  std::cerr << "fit_bilateral_exp: " << why << "\n"
            << "usage: fit_bilateral_exp [--dataset PATH] [--frames i,j,...] [--ratio R] [--radius 1|2|3]\n"
            << "                         [--e-delta M] [--no-noise] [--out HEADER]\n";
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(("missing value after " + a).c_str());
      return argv[++i];
    };
    if (a == "--dataset") o.dataset = value();
    else if (a == "--frames") {
      o.frames.clear();
      std::stringstream s(value());
      for (std::string t; std::getline(s, t, ',');) o.frames.push_back(std::stoul(t));
    } else if (a == "--ratio") o.ratio = std::stoi(value());
    else if (a == "--radius") o.radius = std::stoi(value());
    else if (a == "--e-delta") o.e_delta_m = std::stof(value());
    else if (a == "--no-noise") o.noise = false;
    else if (a == "--out") o.out = value();
    else usage(("unknown argument " + a).c_str());
  }
  if (o.frames.empty()) usage("no frames");
  if (o.radius < 1 || o.radius > 3) usage("radius must be 1, 2 or 3");
  return o;
}

/// Histogram of u over the window pairs the bilateral filter weighs, clamped borders as ref.
void add_histogram(std::vector<double>& hist, double& beyond, const hf::Image<float>& d, int r, float inv_2sr2) {
  for (int y = 0; y < d.height; ++y)
    for (int x = 0; x < d.width; ++x) {
      const float c = d(x, y);
      if (!(c > 0)) continue;
      for (int j = -r; j <= r; ++j)
        for (int i = -r; i <= r; ++i) {
          const float p = d(std::clamp(x + i, 0, d.width - 1), std::clamp(y + j, 0, d.height - 1));
          if (!(p > 0)) continue;
          const double diff = double(p) - c, u = diff * diff * inv_2sr2;
          if (u >= kUMax) beyond += 1;
          else hist[static_cast<size_t>(u * kBinsPerUnit)] += 1;
        }
    }
}

struct Fit {
  double u1 = 0, y1 = 0, u2 = 0;
  double weighted_mse = 1e300;
};

double bin_centre(int b) { return (b + 0.5) / kBinsPerUnit; }

/// Best y1 for fixed (u1, u2) and the weighted mean squared error it gives.
Fit fit_y1(const std::vector<double>& h, double total, double beyond, double u1, double u2) {
  double sbb = 0, sbe = 0;  // sum h b^2, sum h b (e - a)
  for (int k = 0; k < kBins; ++k) {
    if (h[k] == 0) continue;
    const double u = bin_centre(k), e = std::exp(-u);
    double a = 0, b = 0;
    if (u < u1) a = 1 - u / u1, b = u / u1;
    else if (u < u2) b = (u2 - u) / (u2 - u1);
    sbb += h[k] * b * b;
    sbe += h[k] * b * (e - a);
  }
  Fit f;
  f.u1 = u1;
  f.u2 = u2;
  f.y1 = std::clamp(sbb > 0 ? sbe / sbb : 0.0, 0.0, 1.0);
  double err = 0;
  for (int k = 0; k < kBins; ++k) {
    if (h[k] == 0) continue;
    const double u = bin_centre(k), e = std::exp(-u);
    double v = 0;
    if (u < u1) v = 1 - (1 - f.y1) * u / u1;
    else if (u < u2) v = f.y1 * (u2 - u) / (u2 - u1);
    err += h[k] * (v - e) * (v - e);
  }
  err += beyond * 0.0;  // past kUMax both are ~0
  f.weighted_mse = err / total;
  return f;
}

Fit fit_grid(const std::vector<double>& h, double total, double beyond, double u1_lo, double u1_hi, double u2_hi,
             double step) {
  Fit best;
  for (double u1 = u1_lo; u1 <= u1_hi + 1e-12; u1 += step)
    for (double u2 = u1 + step; u2 <= u2_hi + 1e-12; u2 += step) {
      const Fit f = fit_y1(h, total, beyond, u1, u2);
      if (f.weighted_mse < best.weighted_mse) best = f;
    }
  return best;
}

hf::PwlExpParams<float> to_params(const Fit& f) {
  hf::PwlExpParams<float> p;
  p.u1 = static_cast<float>(f.u1);
  p.y1 = static_cast<float>(f.y1);
  p.u2 = static_cast<float>(f.u2);
  p.slope1 = static_cast<float>((1 - f.y1) / f.u1);
  p.slope2 = static_cast<float>(f.y1 / (f.u2 - f.u1));
  return p;
}

/// The float bilateral filter with the pwl range weight (ref's loops otherwise).
struct PwlWeight {
  hf::PwlExpParams<float> p;
  float inv_2sr2;
  float operator()(float diff) const { return hf::pwl_exp_neg(diff * diff * inv_2sr2, p); }
};

template <int D, class W>
void filter(hf::Image<float>& out, const hf::Image<float>& in, float gaussian_delta, const W& w) {
  constexpr int r = D / 2;
  float gs[D];
  for (int i = 0; i < D; ++i) gs[i] = hf::bilateral_spatial_weight(i - r, gaussian_delta);
  out.resize(in.width, in.height);
  float win[D][D];
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      for (int j = 0; j < D; ++j)
        for (int i = 0; i < D; ++i)
          win[j][i] = in(std::clamp(x + i - r, 0, in.width - 1), std::clamp(y + j - r, 0, in.height - 1));
      out(x, y) = hf::bilateral_pixel<D>(win, gs, w);
    }
}

template <class W>
void filter_radius(hf::Image<float>& out, const hf::Image<float>& in, int radius, const W& w) {
  const float gd = hf::BilateralParams{}.gaussian_delta;
  if (radius == 1) filter<3>(out, in, gd, w);
  else if (radius == 2) filter<5>(out, in, gd, w);
  else filter<7>(out, in, gd, w);
}

}  // namespace

int run(int argc, char** argv) {
  const Options o = parse(argc, argv);
  std::unique_ptr<hf::io::Dataset> ds;
  std::string source;
  if (o.dataset.empty()) {
    hf::io::SyntheticOptions so;
    so.noise.enabled = o.noise;
    ds = std::make_unique<hf::io::SyntheticDataset>(so);
    source = std::string("synthetic room, ") + (o.noise ? "noisy" : "noise-free");
  } else {
    ds = hf::io::open_dataset(o.dataset);
    source = ds->info().kind + " " + o.dataset;
  }

  const float inv_2sr2 = 1.0f / (2.0f * o.e_delta_m * o.e_delta_m);
  std::vector<double> hist(kBins, 0.0);
  double beyond = 0;
  std::vector<hf::Image<float>> depths;
  std::string frame_list;
  for (size_t i : o.frames) {
    if (i >= ds->size()) continue;
    const hf::DepthFrame f = ds->frame(i);
    hf::Image<float> d;
    hf::mm2m_sample(d, f.depth, hf::Mm2mParams{o.ratio, f.units_per_metre});
    add_histogram(hist, beyond, d, o.radius, inv_2sr2);
    depths.push_back(std::move(d));
    frame_list += (frame_list.empty() ? "" : ",") + std::to_string(i);
  }
  if (depths.empty()) usage("none of the frames exists in the dataset");
  double total = beyond;
  for (double v : hist) total += v;

  Fit best = fit_grid(hist, total, beyond, 0.02, 4.0, 10.0, 0.02);
  const double fine = 0.001;
  best = fit_grid(hist, total, beyond, std::max(fine, best.u1 - 0.03), best.u1 + 0.03, best.u2 + 0.03, fine);
  // the coarse-to-fine u2 range: only near the coarse optimum
  {
    Fit b2;
    for (double u1 = std::max(fine, best.u1 - 0.005); u1 <= best.u1 + 0.005 + 1e-12; u1 += fine / 5)
      for (double u2 = std::max(u1 + fine, best.u2 - 0.05); u2 <= best.u2 + 0.05 + 1e-12; u2 += fine) {
        const Fit f = fit_y1(hist, total, beyond, u1, u2);
        if (f.weighted_mse < b2.weighted_mse) b2 = f;
      }
    if (b2.weighted_mse < best.weighted_mse) best = b2;
  }
  const hf::PwlExpParams<float> p = to_params(best);

  double max_abs = 0;
  for (int k = 0; k <= 16 * 4096; ++k) {
    const float u = k / 4096.0f;
    max_abs = std::max(max_abs, std::fabs(double(hf::pwl_exp_neg(u, p)) - std::exp(-double(u))));
  }
  // What the approximation alone does to the filter's output (float arithmetic otherwise).
  double sum_rel = 0;
  size_t n_rel = 0;
  const PwlWeight pw{p, inv_2sr2};
  const hf::ExactRangeWeight<float> exact{inv_2sr2};
  for (const auto& d : depths) {
    hf::Image<float> a, b;
    filter_radius(a, d, o.radius, exact);
    filter_radius(b, d, o.radius, pw);
    for (size_t k = 0; k < a.data.size(); ++k)
      if (a.data[k] > 0 && b.data[k] > 0) sum_rel += std::fabs(double(b.data[k]) - a.data[k]) / a.data[k], ++n_rel;
  }
  const double filter_err_pct = n_rel ? 100.0 * sum_rel / n_rel : 0.0;

  std::printf("source: %s, frames %s, ratio %d, radius %d, e_delta %.4g m\n", source.c_str(), frame_list.c_str(),
              o.ratio, o.radius, o.e_delta_m);
  std::printf("arguments: %.0f (%.2f %% below u = 0.1, %.2f %% beyond u = 16)\n", total,
              100.0 * [&] {
                double s = 0;
                for (int k = 0; k < kBinsPerUnit / 10; ++k) s += hist[k];
                return s;
              }() / total,
              100.0 * beyond / total);
  std::printf("fit: u1 = %.6f, y1 = %.6f, u2 = %.6f (slope1 %.6f, slope2 %.6f)\n", p.u1, p.y1, p.u2, p.slope1,
              p.slope2);
  std::printf("error: weighted RMS %.3e, max |pwl - exp| over [0, 16] %.4f, float filter vs exact %.5f %%\n",
              std::sqrt(best.weighted_mse), max_abs, filter_err_pct);

  if (!o.out.empty()) {
    std::string cmd = "fit_bilateral_exp";
    for (int i = 1; i < argc; ++i) cmd += std::string(" ") + argv[i];
    std::ofstream h(o.out);
    if (!h) {
      std::cerr << "fit_bilateral_exp: cannot write " << o.out << "\n";
      return 1;
    }
    char buf[2048];
    std::snprintf(buf, sizeof buf,
                  "// Generated by `%s` (tools/fit_bilateral_exp.cpp); rerun it rather than editing.\n"
                  "#pragma once\n"
                  "// The bilateral filter's piecewise-linear exp(-u) (thesis section 4.1.2, figure 4.4;\n"
                  "// pwl_exp_neg in bilateral_filter_pixel.hpp): through (0, 1), (u1, y1), (u2, 0), 0 beyond,\n"
                  "// fitted by least squares weighted by the histogram of u = d^2 / (2 e_delta^2) over real\n"
                  "// windows: %s, frames %s, ratio %d, radius %d, e_delta %.4g m, %.0f arguments.\n"
                  "// Weighted RMS error %.3e; max |pwl - exp| over [0, 16] %.4f; the float filter with it\n"
                  "// differs from the exact exp by %.5f %% mean relative error on those frames.\n"
                  "\n"
                  "namespace hf::hw {\n"
                  "\n"
                  "constexpr float kBilateralPwlU1 = %.9gf;\n"
                  "constexpr float kBilateralPwlY1 = %.9gf;\n"
                  "constexpr float kBilateralPwlU2 = %.9gf;\n"
                  "constexpr float kBilateralPwlSlope1 = %.9gf;  ///< (1 - y1) / u1\n"
                  "constexpr float kBilateralPwlSlope2 = %.9gf;  ///< y1 / (u2 - u1)\n"
                  "\n"
                  "}  // namespace hf::hw\n",
                  cmd.c_str(), source.c_str(), frame_list.c_str(), o.ratio, o.radius, o.e_delta_m, total,
                  std::sqrt(best.weighted_mse), max_abs, filter_err_pct, p.u1, p.y1, p.u2, p.slope1, p.slope2);
    h << buf;
    std::printf("wrote %s\n", o.out.c_str());
  }
  return 0;
}

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "fit_bilateral_exp: " << e.what() << "\n";
    return 1;
  }
}
