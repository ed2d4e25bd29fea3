// render/plots: the charts of the study report (bar chart, outcome grid, stage times).
//
// Write one example of each chart as PNGs for a look:
//   GENGRASP_PLOT_EXAMPLES=/tmp build/tests/gengrasp_render_tests --gtest_filter='Plots.*'
// (writes /tmp/plot_bars.png, /tmp/plot_grid.png, /tmp/plot_grid_names.png, /tmp/plot_times.png).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "../expect_error.h"
#include "render/image/png_io.h"
#include "render/plots/plots.h"

using namespace gengrasp::render;

namespace {


bool has_color(const Image& image, int x, int y, const Color& c) {
  const std::uint8_t* p = image.pixel(x, y);
  return p[0] == to_byte(c.r) && p[1] == to_byte(c.g) && p[2] == to_byte(c.b);
}

bool is_white(const Image& image, int x, int y) {
  const std::uint8_t* p = image.pixel(x, y);
  return p[0] == 255 && p[1] == 255 && p[2] == 255;
}

// Longest vertical run of colour c in pixel column x.
int longest_run(const Image& image, int x, const Color& c) {
  int best = 0, run = 0;
  for (int y = 0; y < image.height; ++y) {
    run = has_color(image, x, y, c) ? run + 1 : 0;
    best = std::max(best, run);
  }
  return best;
}

// Longest horizontal run of colour c in pixel row y.
int longest_row_run(const Image& image, int y, const Color& c) {
  int best = 0, run = 0;
  for (int x = 0; x < image.width; ++x) {
    run = has_color(image, x, y, c) ? run + 1 : 0;
    best = std::max(best, run);
  }
  return best;
}

// Dark (text) pixels in rows [y0, y1).
int dark_pixels(const Image& image, int y0, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.pixel(x, y)[0] < 100 && image.pixel(x, y)[1] < 100) ++n;
  return n;
}

int colored_pixels(const Image& image, const Color& c) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) n += has_color(image, x, y, c);
  return n;
}

const std::vector<std::string> kVariants = {"A1", "A2", "A3", "A4", "A5", "A6"};

std::vector<BarSeries> example_series() {
  return {{"lift", {0.78, 0.64, 0.91, 0.5, 0.33, 1.0}}, {"robust", {0.61, 0.42, 0.85, 0.25, 0.0, 0.97}}};
}

std::vector<std::vector<CellState>> example_cells(int rows, int cols) {
  std::vector<std::vector<CellState>> cells(rows, std::vector<CellState>(cols));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const int h = (r * 7 + c * 13 + (c * c) % 5) % 10;
      cells[r][c] = h < 6 - r / 2 ? CellState::kSuccess : (h < 9 ? CellState::kFailure : CellState::kMissing);
    }
  return cells;
}

std::vector<std::vector<TimedStage>> example_stages() {
  return {{{"cloud", 0.42}, {"query density", 2.9}, {"optimise", 11.6}, {"simulate", 3.1}},
          {{"cloud", 0.40}, {"query density", 1.2}, {"optimise", 4.8}, {"simulate", 3.0}},
          {{"cloud", 0.41}, {"optimise", 0.9}, {"simulate", 2.9}}};
}

}  // namespace

TEST(BarChart, SameInputGivesSamePixelsAndTheRequestedSize) {
  const Image a = bar_chart("success", kVariants, example_series(), "success rate");
  const Image b = bar_chart("success", kVariants, example_series(), "success rate");
  EXPECT_EQ(a.width, 900);
  EXPECT_EQ(a.height, 480);
  EXPECT_TRUE(a == b);
  const Image small = bar_chart("success", kVariants, example_series(), "rate", 400, 300);
  EXPECT_EQ(small.width, 400);
  EXPECT_EQ(small.height, 300);
}

TEST(BarChart, FullBarIsTwiceAsTallAsHalfBar) {
  const Image image = bar_chart("t", {"full", "half"}, {{"s", {1.0, 0.5}}}, "rate", 600, 400);
  const Color c = series_color(0);
  int full = 0, half = 0;
  // The first group's bars span the first third's right end, the second's the last third's left end.
  for (int x = 0; x < image.width / 3; ++x) full = std::max(full, longest_run(image, x, c));
  for (int x = 2 * image.width / 3; x < image.width; ++x) half = std::max(half, longest_run(image, x, c));
  EXPECT_GT(full, 100);
  EXPECT_NEAR(full, 2 * half, 2);
}

TEST(BarChart, ZeroAndUnmeasuredValuesDrawNoBar) {
  const Image image = bar_chart("t", {"a", "b"}, {{"s", {0.0, std::nan("")}}}, "rate", 600, 400);
  // Only the legend swatch has the series colour.
  EXPECT_EQ(colored_pixels(image, series_color(0)), 14 * 14);
}

TEST(BarChart, EmptyInputDrawsTheTitleOnly) {
  for (const Image& image : {bar_chart("empty study", {}, {}, "rate"),
                             bar_chart("empty study", kVariants, {}, "rate")}) {
    EXPECT_EQ(image.width, 900);
    EXPECT_GT(dark_pixels(image, 0, 40), 50);  // the title
    EXPECT_EQ(colored_pixels(image, series_color(0)), 0);
  }
}

TEST(BarChart, RejectsInconsistentInput) {
  EXPECT_THROW_MESSAGE(bar_chart("t", kVariants, {{"lift", {0.5, 0.5}}}, "rate"), std::invalid_argument, "series 'lift' has 2 values for 6 groups");
  EXPECT_THROW_MESSAGE(bar_chart("t", {"a"}, {{"lift", {1.5}}}, "rate"), std::invalid_argument, "outside [0, 1]");
  EXPECT_THROW_MESSAGE(bar_chart("t", {"a"}, {{"lift", {0.5}}}, "rate", 100, 100), std::invalid_argument, "under 240x180");
}

TEST(OutcomeGrid, CellsHaveTheirStateColoursWhereTheLayoutSays) {
  const std::vector<std::string> rows = {"A1", "A2"};
  const std::vector<std::string> cols = {"mug", "box", "bowl"};
  const std::vector<std::vector<CellState>> cells = {
      {CellState::kSuccess, CellState::kFailure, CellState::kMissing},
      {CellState::kFailure, CellState::kSuccess, CellState::kSuccess}};
  for (int cell_px : {14, 20}) {
    const Image image = outcome_grid("grid", rows, cols, cells, cell_px);
    const OutcomeGridLayout L = outcome_grid_layout("grid", rows, cols, cell_px);
    EXPECT_EQ(image.width, L.width);
    EXPECT_EQ(image.height, L.height);
    EXPECT_EQ(L.column_names, cell_px >= 16);
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 3; ++c) {
        const int x0 = L.cells_left + c * L.pitch_x, y0 = L.cells_top + r * L.pitch_y;
        const Color want = cell_state_color(cells[r][c]);
        // Every pixel of the cell has its colour; the gap after it is white.
        for (int y = y0; y < y0 + L.cell_h; ++y)
          for (int x = x0; x < x0 + L.cell_w; ++x) ASSERT_TRUE(has_color(image, x, y, want)) << r << c;
        EXPECT_TRUE(is_white(image, x0 + L.cell_w, y0));
        EXPECT_TRUE(is_white(image, x0, y0 + L.cell_h));
      }
  }
}

TEST(OutcomeGrid, SameInputGivesSamePixels) {
  const auto cells = example_cells(6, 40);
  std::vector<std::string> cols(40, "case");
  EXPECT_TRUE(outcome_grid("g", kVariants, cols, cells) == outcome_grid("g", kVariants, cols, cells));
}

TEST(OutcomeGrid, EmptyInputDrawsTheTitleOnly) {
  const Image image = outcome_grid("no cases", kVariants, {}, {{}, {}, {}, {}, {}, {}});
  EXPECT_GT(image.width, 0);
  EXPECT_GT(dark_pixels(image, 0, 30), 50);
  EXPECT_EQ(colored_pixels(image, cell_state_color(CellState::kSuccess)), 0);
  const Image none = outcome_grid("nothing", {}, {}, {});
  EXPECT_GT(dark_pixels(none, 0, 30), 50);
}

TEST(OutcomeGrid, RejectsInconsistentInput) {
  EXPECT_THROW_MESSAGE(outcome_grid("g", {"A1", "A2"}, {"x"}, {{CellState::kSuccess}}), std::invalid_argument, "1 rows of cells for 2 rows");
  EXPECT_THROW_MESSAGE(outcome_grid("g", {"A1"}, {"x", "y"}, {{CellState::kSuccess}}), std::invalid_argument, "row 'A1' has 1 cells for 2 columns");
  EXPECT_THROW_MESSAGE(outcome_grid("g", {"A1"}, {"x"}, {{CellState::kSuccess}}, 2), std::invalid_argument, "outside 4..64");
}

TEST(StageTimes, SameInputGivesSamePixelsAndTheRequestedSize) {
  const std::vector<std::string> regimes = {"learned", "reduced", "no search"};
  const Image a = stage_times_chart("times", regimes, example_stages());
  EXPECT_EQ(a.width, 900);
  EXPECT_EQ(a.height, 400);
  EXPECT_TRUE(a == stage_times_chart("times", regimes, example_stages()));
  // Many regimes: the height grows to 20 px each.
  const Image tall = stage_times_chart("t", std::vector<std::string>(30, "r"),
                                       std::vector<std::vector<TimedStage>>(30, {{"s", 1.0}}));
  EXPECT_GT(tall.height, 30 * 20);
}

TEST(StageTimes, LongerStageDrawsALongerSegment) {
  const Image image = stage_times_chart("t", {"slow", "fast"}, {{{"plan", 8.0}}, {{"plan", 2.0}}}, 600, 300);
  const Color c = series_color(0);
  int slow = 0, fast = 0;
  for (int y = 0; y < image.height / 2 + 20; ++y) slow = std::max(slow, longest_row_run(image, y, c));
  for (int y = image.height / 2 + 20; y < image.height; ++y)
    fast = std::max(fast, longest_row_run(image, y, c));
  EXPECT_GT(slow, 3 * fast);
  EXPECT_GT(fast, 20);
}

TEST(StageTimes, EmptyInputDrawsTheTitleOnly) {
  const Image image = stage_times_chart("no runs", {}, {});
  EXPECT_EQ(image.width, 900);
  EXPECT_GT(dark_pixels(image, 0, 30), 50);
  const Image no_stages = stage_times_chart("no stages", {"a"}, {{}});
  EXPECT_EQ(colored_pixels(no_stages, series_color(0)), 0);
}

TEST(StageTimes, RejectsInconsistentInput) {
  EXPECT_THROW_MESSAGE(stage_times_chart("t", {"a", "b"}, {{{"s", 1.0}}}), std::invalid_argument, "1 stage lists for 2 regimes");
  EXPECT_THROW_MESSAGE(stage_times_chart("t", {"a"}, {{{"s", -1.0}}}), std::invalid_argument, "stage 's' of regime 'a'");
  EXPECT_THROW_MESSAGE(stage_times_chart("t", {"a"}, {{{"s", std::nan("")}}}), std::invalid_argument, "stage 's' of regime 'a'");
}

TEST(Plots, WriteExamplesWhenAsked) {
  const char* dir = std::getenv("GENGRASP_PLOT_EXAMPLES");
  if (!dir) GTEST_SKIP() << "set GENGRASP_PLOT_EXAMPLES=<folder> to write example charts";
  const std::string d = dir;
  write_png(bar_chart("Success per variant (24 test cases)", kVariants, example_series(), "success rate"),
            d + "/plot_bars.png");
  std::vector<std::string> cols;
  for (int c = 0; c < 48; ++c) cols.push_back("object_" + std::to_string(c));
  const std::vector<std::string> rows = {"A1 full", "A2 no-clutter", "A3 single-view", "A4 reduced",
                                         "A5 random", "A6 baseline"};
  write_png(outcome_grid("Outcomes per test case (green: lifted and robust)", rows, cols,
                         example_cells(6, 48)),
            d + "/plot_grid.png");
  write_png(outcome_grid("Outcomes, named cases", rows,
                         {"mug_upright", "mug_side", "bowl", "box_small", "box_large_flat", "kettle",
                          "bottle_lying_down_far", "can"},
                         example_cells(6, 8), 18),
            d + "/plot_grid_names.png");
  write_png(stage_times_chart("Time per stage (mean over trials)", {"learned", "reduced", "no search"},
                              example_stages()),
            d + "/plot_times.png");
}
