// Raster charts for the study report of `gengrasp experiment`: grouped bars of
// success rates, the dominance diagram of outcomes per variant and test case
// (Kopicki et al. IJRR 2019, Fig. 16) and stacked bars of stage timings.
//
// Pure software rasterising into an Image (opaque white background) with the
// 5x7 bitmap font at 2 pixels per font unit (capitals 14 px high); save with
// write_png (render/image/png_io.h). Same input -> same pixels. Labels that do
// not fit their space are truncated with "..", never drawn over each other.
// Empty input gives an image with the title and "no data"; inconsistent sizes
// or out-of-range values throw std::invalid_argument naming the problem.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "render/image/image.h"
#include "render/scene/color.h"

namespace gengrasp::render {

// One series of a grouped bar chart: its name (legend) and one value per group.
struct BarSeries {
  std::string name;
  std::vector<double> values;  // size groups.size(); each in [0, 1], or NaN: not measured (no bar, "-")
};

// Grouped bars on a 0..100 % axis (gridlines every 25 %): one group per entry
// of `groups` (labelled under its bars), one bar per series within a group,
// each labelled with its value ("78%") above it where the bar is wide enough.
// Group names too wide for their group are written upright (bottom to top, up
// to min(120, height / 4) px long, the plot shrinking to make room) where a
// group is at least 18 px wide, truncated otherwise. The 25 % tick labels thin
// out to 0/50/100 % or 0/100 % on a low plot.
// The legend sits between the title and the plot area (wrapped onto more rows
// if needed); `y_label` is written vertically left of the axis.
//   width, height  image size in pixels (at least 240 x 180)
// Throws std::invalid_argument when a series has not groups.size() values, a
// value lies outside [0, 1], or the size is too small.
Image bar_chart(const std::string& title, const std::vector<std::string>& groups,
                const std::vector<BarSeries>& series, const std::string& y_label,
                int width = 900, int height = 480);

// The colour of series i in bar_chart (the categorical palette, cycles after 10).
Color series_color(std::size_t i);

// Outcome of one variant on one test case.
enum class CellState { kSuccess, kFailure, kMissing };

// The colour outcome_grid fills a cell of `state` with: green, red, light grey.
Color cell_state_color(CellState state);

// Where outcome_grid draws: cell (r, c) covers the pixels
//   x in [cells_left + c * pitch_x, cells_left + c * pitch_x + cell_w)
//   y in [cells_top  + r * pitch_y, cells_top  + r * pitch_y + cell_h)
// (1 px white gaps between cells). The row below the last one (r == rows.size())
// is the column-sum row: successes per test case, shaded blue.
struct OutcomeGridLayout {
  int width = 0;   // image size
  int height = 0;
  int cells_left = 0;
  int cells_top = 0;
  int pitch_x = 0;  // cell_px
  int pitch_y = 0;  // max(cell_px, 18): room for a row label
  int cell_w = 0;   // pitch_x - 1
  int cell_h = 0;   // pitch_y - 1
  bool column_names = false;  // true: test-case names written vertically; false: indices 1, 5, 10, ...
};

// The layout outcome_grid uses for these labels (cells need not be given).
// Throws std::invalid_argument unless 4 <= cell_px <= 64.
OutcomeGridLayout outcome_grid_layout(const std::string& title, const std::vector<std::string>& rows,
                                      const std::vector<std::string>& columns, int cell_px = 14);

// The dominance diagram: one row per variant (`rows`, labelled at the left, with
// "successes/decided rate" at the right), one column per test case (`columns`),
// cells[r][c] coloured by cell_state_color. Column names are written vertically
// above the cells when cell_px >= 16 (they need 14 px each); otherwise columns
// are numbered from 1 with every 5th labelled. A legend sits under the title and
// a column-sum row under the cells. The image size follows from the labels and
// cell_px (see outcome_grid_layout).
//   cells    rows.size() rows of columns.size() states
//   cell_px  column pitch in pixels, 4..64
// Throws std::invalid_argument on a size mismatch or a cell_px out of range.
Image outcome_grid(const std::string& title, const std::vector<std::string>& rows,
                   const std::vector<std::string>& columns,
                   const std::vector<std::vector<CellState>>& cells, int cell_px = 14);

// One stage of a timed run: its name and wall time in seconds (>= 0).
struct TimedStage {
  std::string name;
  double seconds = 0.0;
};

// Stacked horizontal bars of stage timings, one bar per regime (labelled at the
// left, total "12.3 s" at the right end), one segment per stage in the order
// given (labelled with its seconds where it is wide enough). A stage name has
// the same colour in every regime (colours in order of first appearance; the
// legend under the title lists them). The x axis is seconds from 0 with round
// tick steps. The height is raised where needed to give each regime 20 px.
//   stages  regimes.size() lists
// Throws std::invalid_argument on a size mismatch, a negative or non-finite
// time, or a size under 240 x 140.
Image stage_times_chart(const std::string& title, const std::vector<std::string>& regimes,
                        const std::vector<std::vector<TimedStage>>& stages, int width = 900,
                        int height = 400);

}  // namespace gengrasp::render
