// Gantt chart of a schedule (figures 5.6 and 5.13 of the thesis): a line per unit, a bar per
// activity coloured by group, a time axis with round ticks.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "io/outputs.hpp"
#include "io/raster.hpp"

namespace hf::io {
namespace {

constexpr Rgb8 kGanttWhite{255, 255, 255};
constexpr Rgb8 kGanttGrid{230, 232, 236};
constexpr Rgb8 kGanttText{30, 30, 30};
constexpr Rgb8 kGanttFrame{90, 90, 90};
constexpr Rgb8 kPalette[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},  {214, 39, 40},
                             {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127}};

/// 1, 2 or 5 x 10^k, so that about `target` ticks span `range`.
double tick_step(double range, int target) {
  const double raw = range / std::max(target, 1);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

std::string format_tick(double v, double step) {
  char buf[32];
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step)));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

Image<Rgb8> plot_gantt(const std::vector<GanttBar>& bars, const std::vector<std::string>& group_names,
                       const std::string& title, const std::string& unit, double t0, double t1, int width) {
  std::vector<std::string> rows;
  for (const GanttBar& b : bars)
    if (std::find(rows.begin(), rows.end(), b.row) == rows.end()) rows.push_back(b.row);
  int label_w = 0;
  for (const std::string& r : rows) label_w = std::max(label_w, raster::text_width(r, 2));
  const int row_h = 26, top = 56, left = label_w + 24, right = 24;
  const int legend_h = group_names.empty() ? 0 : 30;
  const int plot_h = std::max<int>(1, static_cast<int>(rows.size())) * row_h;
  const int height = top + plot_h + 40 + legend_h;
  width = std::max({width, left + right + 200, raster::text_width(title, 2) + 16});
  Image<Rgb8> img(width, height, kGanttWhite);
  if (!(t1 > t0)) t1 = t0 + 1;
  const double px_per_t = (width - left - right) / (t1 - t0);
  auto x_of = [&](double t) { return left + (t - t0) * px_per_t; };

  raster::text(img, 8, 16, title, 2, kGanttText);
  const double step = tick_step(t1 - t0, 10);
  for (double t = std::ceil(t0 / step) * step; t <= t1 + 1e-9 * step; t += step) {
    const int x = static_cast<int>(std::lround(x_of(t)));
    raster::fill_rect(img, x, top, x, top + plot_h, kGanttGrid);
    const std::string s = format_tick(t, step);
    raster::text(img, x - raster::text_width(s, 1) / 2, top + plot_h + 6, s, 1, kGanttText);
  }
  const std::string axis = "time [" + unit + "]";
  raster::text(img, width - right - raster::text_width(axis, 1), top + plot_h + 20, axis, 1, kGanttText);
  for (size_t r = 0; r < rows.size(); ++r) {
    const int y = top + static_cast<int>(r) * row_h;
    raster::text(img, 8, y + (row_h - raster::text_height(2)) / 2, rows[r], 2, kGanttText);
    raster::fill_rect(img, left, y + row_h - 1, width - right, y + row_h - 1, kGanttGrid);
  }
  for (const GanttBar& b : bars) {
    const size_t r = std::find(rows.begin(), rows.end(), b.row) - rows.begin();
    const int y = top + static_cast<int>(r) * row_h + 4;
    const int x0 = static_cast<int>(std::floor(x_of(std::max(b.start, t0))));
    const int x1 = std::max(x0, static_cast<int>(std::ceil(x_of(std::min(b.end, t1)))) - 1);
    const Rgb8 c = kPalette[((b.group % 8) + 8) % 8];
    raster::fill_rect(img, x0, y, x1, y + row_h - 9, c);
    raster::rect(img, x0, y, x1, y + row_h - 9, kGanttFrame);
    if (raster::text_width(b.label, 1) + 6 < x1 - x0) raster::text(img, x0 + 4, y + 6, b.label, 1, kGanttWhite);
  }
  raster::rect(img, left, top, width - right, top + plot_h, kGanttFrame);
  int lx = left;
  for (size_t g = 0; g < group_names.size(); ++g) {
    const int y = top + plot_h + 36;
    raster::fill_rect(img, lx, y, lx + 14, y + 10, kPalette[g % 8]);
    raster::text(img, lx + 20, y + 2, group_names[g], 1, kGanttText);
    lx += 40 + raster::text_width(group_names[g], 1);
  }
  return img;
}

}  // namespace hf::io
