// Top-view plot of estimated and ground-truth camera positions (world x right, world z up the
// page; the SLAM world's y axis points down, so this looks along y at the floor plan).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "io/outputs.hpp"
#include "io/raster.hpp"

namespace hf::io {
namespace {

constexpr Rgb8 kWhite{255, 255, 255};
constexpr Rgb8 kGrid{224, 226, 230};
constexpr Rgb8 kFrame{90, 90, 90};
constexpr Rgb8 kText{30, 30, 30};
constexpr Rgb8 kEstimate{31, 119, 180};     // blue
constexpr Rgb8 kGroundTruth{255, 127, 14};  // orange
constexpr Rgb8 kStart{44, 160, 44};         // green
constexpr Rgb8 kOutline{20, 20, 20};

struct Xz {
  double x, z;
};

/// Top-view positions; non-finite ones become gaps (NaN) so a bad pose breaks the line there.
std::vector<Xz> top_view(const Trajectory& traj) {
  std::vector<Xz> out;
  out.reserve(traj.size());
  for (const auto& p : traj) {
    const double x = p.pose(0, 3), z = p.pose(2, 3);
    out.push_back(std::isfinite(x) && std::isfinite(z) ? Xz{x, z} : Xz{NAN, NAN});
  }
  return out;
}

/// Metres per pixel and the world point at the plot centre, equal in both axes, covering all
/// finite points with a 6 % margin; at least 1 m across, so one pose or a static camera still
/// gets a readable grid and nothing divides by zero.
struct View {
  double cx = 0, cz = 0, m_per_px = 1;
  int left = 0, top = 0, w = 1, h = 1;
  double px(double x) const { return left + 0.5 * w + (x - cx) / m_per_px; }
  double py(double z) const { return top + 0.5 * h - (z - cz) / m_per_px; }
};

View fit_view(const std::vector<Xz>& a, const std::vector<Xz>& b, int left, int top, int w, int h) {
  double lo_x = INFINITY, hi_x = -INFINITY, lo_z = INFINITY, hi_z = -INFINITY;
  for (const auto* pts : {&a, &b})
    for (const Xz& p : *pts)
      if (std::isfinite(p.x)) {
        lo_x = std::min(lo_x, p.x);
        hi_x = std::max(hi_x, p.x);
        lo_z = std::min(lo_z, p.z);
        hi_z = std::max(hi_z, p.z);
      }
  View v;
  v.left = left;
  v.top = top;
  v.w = w;
  v.h = h;
  if (!(lo_x <= hi_x)) lo_x = hi_x = lo_z = hi_z = 0;  // nothing to plot: a 1 m view at the origin
  v.cx = 0.5 * (lo_x + hi_x);
  v.cz = 0.5 * (lo_z + hi_z);
  const double span_x = std::max(hi_x - lo_x, 1e-9) * 1.12, span_z = std::max(hi_z - lo_z, 1e-9) * 1.12;
  v.m_per_px = std::max({span_x / w, span_z / h, 1.0 / std::min(w, h)});
  return v;
}

/// Grid spacing from the 1-2-5 series: 1 m unless that puts lines closer than 25 px (then coarser)
/// or fewer than about three across the plot (then finer).
double grid_step(const View& v) {
  static const double kSeries[] = {1, 2, 5};
  auto nice = [](int k) { return kSeries[((k % 3) + 3) % 3] * std::pow(10.0, std::floor(k / 3.0)); };
  int k = 0;  // nice(0) = 1 m
  while (nice(k) / v.m_per_px < 25) ++k;
  while (k > -12 && nice(k) / v.m_per_px > std::min(v.w, v.h) / 3.0) --k;
  return nice(k);
}

std::string tick_label(double value, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  if (std::abs(value) < step * 1e-6) value = 0;  // no "-0"
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

void draw_polyline(Image<Rgb8>& img, const View& v, const std::vector<Xz>& pts, Rgb8 c, double width, bool dashed) {
  double phase = 0;
  for (size_t i = 1; i < pts.size(); ++i) {
    const Xz &a = pts[i - 1], &b = pts[i];
    if (!std::isfinite(a.x) || !std::isfinite(b.x)) continue;
    if (dashed)
      raster::dashed_line(img, v.px(a.x), v.py(a.z), v.px(b.x), v.py(b.z), c, width, 9, 6, phase);
    else
      raster::line(img, v.px(a.x), v.py(a.z), v.px(b.x), v.py(b.z), c, width);
  }
}

const Xz* first_finite(const std::vector<Xz>& pts) {
  for (const Xz& p : pts)
    if (std::isfinite(p.x)) return &p;
  return nullptr;
}

}  // namespace

Image<Rgb8> plot_trajectories_top(const Trajectory& estimate, const Trajectory& gt_aligned, int width, int height) {
  if (width < 120 || height < 120 || width > 16384 || height > 16384)
    throw InputError("plot_trajectories_top: image size " + std::to_string(width) + "x" + std::to_string(height) +
                     " must be between 120x120 and 16384x16384");
  const int fs = std::min(width, height) >= 480 ? 2 : 1;  // font scale
  const int left = 44 * fs, right = 12 * fs, top = 16 * fs, bottom = 30 * fs;
  Image<Rgb8> img(width, height, kWhite);

  const std::vector<Xz> est = top_view(estimate), gt = top_view(gt_aligned);
  const View v = fit_view(est, gt, left, top, width - left - right, height - top - bottom);

  // Grid lines with their tick labels outside the plot frame.
  const double step = grid_step(v);
  const int label_gap = 4 * fs;
  const double world_lo_x = v.cx - 0.5 * v.w * v.m_per_px, world_hi_x = v.cx + 0.5 * v.w * v.m_per_px;
  const double world_lo_z = v.cz - 0.5 * v.h * v.m_per_px, world_hi_z = v.cz + 0.5 * v.h * v.m_per_px;
  const double step_px = step / v.m_per_px;
  // Positions beyond ~1e12 grid steps from the origin (garbage poses) get no grid or tick labels
  // rather than overflowing the line counter.
  const bool gridded =
      std::max({std::abs(world_lo_x), std::abs(world_hi_x), std::abs(world_lo_z), std::abs(world_hi_z)}) / step < 1e12;
  const int widest = std::max(raster::text_width(tick_label(world_lo_x, step), fs),
                              raster::text_width(tick_label(world_hi_x, step), fs));
  const int label_every = std::max(1, static_cast<int>(std::ceil((widest + 8 * fs) / step_px)));
  for (long long k = static_cast<long long>(gridded ? std::ceil(world_lo_x / step) : 0);
       gridded && k <= static_cast<long long>(std::floor(world_hi_x / step)); ++k) {
    const int x = static_cast<int>(std::lround(v.px(k * step)));
    raster::fill_rect(img, x, v.top, x, v.top + v.h - 1, kGrid);
    if (k % label_every == 0) {
      const std::string s = tick_label(k * step, step);
      raster::text(img, x - raster::text_width(s, fs) / 2, v.top + v.h + label_gap, s, fs, kText);
    }
  }
  const int label_every_z = std::max(1, static_cast<int>(std::ceil((raster::text_height(fs) + 6 * fs) / step_px)));
  for (long long k = static_cast<long long>(gridded ? std::ceil(world_lo_z / step) : 0);
       gridded && k <= static_cast<long long>(std::floor(world_hi_z / step)); ++k) {
    const int y = static_cast<int>(std::lround(v.py(k * step)));
    raster::fill_rect(img, v.left, y, v.left + v.w - 1, y, kGrid);
    if (k % label_every_z == 0) {
      const std::string s = tick_label(k * step, step);
      raster::text(img, v.left - label_gap - raster::text_width(s, fs), y - raster::text_height(fs) / 2, s, fs, kText);
    }
  }
  raster::rect(img, v.left - 1, v.top - 1, v.left + v.w, v.top + v.h, kFrame);

  // Axis names: x below the tick labels, z above the left column of tick labels.
  const std::string xl = "x [m]", zl = "z [m]";
  raster::text(img, v.left + v.w / 2 - raster::text_width(xl, fs) / 2,
               v.top + v.h + label_gap + raster::text_height(fs) + 4 * fs, xl, fs, kText);
  raster::text(img, 3 * fs, 4 * fs, zl, fs, kText);

  // Trajectories: ground truth first (dashed, under), then the estimate, then the start marker.
  draw_polyline(img, v, gt, kGroundTruth, 2.0 * fs - 1, true);
  draw_polyline(img, v, est, kEstimate, 2.0 * fs, false);
  const double marker_r = 3.5 * fs;
  if (const Xz* s = first_finite(est)) {
    raster::fill_circle(img, v.px(s->x), v.py(s->z), marker_r + 1, kOutline);
    raster::fill_circle(img, v.px(s->x), v.py(s->z), marker_r, kStart);
  } else if (est.size() == 0 && !gt.empty()) {
    if (const Xz* g = first_finite(gt)) {
      raster::fill_circle(img, v.px(g->x), v.py(g->z), marker_r + 1, kOutline);
      raster::fill_circle(img, v.px(g->x), v.py(g->z), marker_r, kStart);
    }
  }

  // Legend in whichever plot corner covers the fewest plotted points.
  struct Item {
    std::string name;
    Rgb8 colour;
    int kind;  // 0 solid line, 1 dashed line, 2 marker
  };
  std::vector<Item> items = {{"estimate", kEstimate, 0}};
  if (!gt.empty()) items.push_back({"ground truth", kGroundTruth, 1});
  items.push_back({"start", kStart, 2});
  const int swatch = 22 * fs, pad = 5 * fs, row = raster::text_height(fs) + 5 * fs;
  int text_w = 0;
  for (const Item& it : items) text_w = std::max(text_w, raster::text_width(it.name, fs));
  const int box_w = pad * 3 + swatch + text_w, box_h = pad * 2 + row * static_cast<int>(items.size()) - 5 * fs;
  const int inset = 6 * fs;
  int best_x = v.left + v.w - inset - box_w, best_y = v.top + inset;
  size_t best_count = SIZE_MAX;
  for (int corner = 0; corner < 4; ++corner) {
    const int bx = corner % 2 ? v.left + inset : v.left + v.w - inset - box_w;
    const int by = corner < 2 ? v.top + inset : v.top + v.h - inset - box_h;
    size_t count = 0;
    for (const auto* pts : {&est, &gt})
      for (const Xz& p : *pts)
        if (std::isfinite(p.x)) {
          const double x = v.px(p.x), y = v.py(p.z);
          count += x >= bx - 4 && x <= bx + box_w + 4 && y >= by - 4 && y <= by + box_h + 4;
        }
    if (count < best_count) {
      best_count = count;
      best_x = bx;
      best_y = by;
    }
  }
  raster::fill_rect(img, best_x, best_y, best_x + box_w, best_y + box_h, kWhite);
  raster::rect(img, best_x, best_y, best_x + box_w, best_y + box_h, kFrame);
  for (size_t i = 0; i < items.size(); ++i) {
    const int y = best_y + pad + static_cast<int>(i) * row;
    const double cy = y + raster::text_height(fs) / 2.0;
    const int sx = best_x + pad;
    if (items[i].kind == 0) raster::line(img, sx, cy, sx + swatch, cy, items[i].colour, 2.0 * fs);
    if (items[i].kind == 1) {
      double phase = 0;
      raster::dashed_line(img, sx, cy, sx + swatch, cy, items[i].colour, 2.0 * fs - 1, 9, 6, phase);
    }
    if (items[i].kind == 2) {
      raster::fill_circle(img, sx + swatch / 2.0, cy, marker_r + 1, kOutline);
      raster::fill_circle(img, sx + swatch / 2.0, cy, marker_r, items[i].colour);
    }
    raster::text(img, sx + swatch + pad, y, items[i].name, fs, kText);
  }
  return img;
}

}  // namespace hf::io
