#include "render/plots/plots.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>

#include "render/text/bitmap_font.h"

namespace gengrasp::render {

namespace {

// ---------------------------------------------------------------------------
// Drawing primitives (8-bit RGB into an opaque Image).

constexpr int kScale = 2;                          // pixels per font unit
constexpr int kTextH = kGlyphHeight * kScale;      // 14 px capitals
constexpr int kMargin = 12;                        // around every chart
constexpr int kSwatch = kTextH;                    // legend colour square

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kInk{33, 33, 33};
constexpr Rgb kMuted{110, 110, 110};
constexpr Rgb kAxis{80, 80, 80};
constexpr Rgb kGridLine{222, 222, 222};

Rgb rgb(const Color& c) { return {to_byte(c.r), to_byte(c.g), to_byte(c.b)}; }

// Ink that reads on a fill of colour c.
Rgb ink_on(Rgb c) { return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b < 150.0 ? kWhite : kInk; }

Image blank(int width, int height) {
  Image image(width, height);
  std::fill(image.rgba.begin(), image.rgba.end(), std::uint8_t{255});
  return image;
}

// Fills [x0, x1) x [y0, y1), clipped to the image.
void fill_rect(Image& image, int x0, int y0, int x1, int y1, Rgb c) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, image.width);
  y1 = std::min(y1, image.height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = c.r;
      p[1] = c.g;
      p[2] = c.b;
      p[3] = 255;
    }
}

void hline(Image& image, int x0, int x1, int y, Rgb c) { fill_rect(image, x0, y, x1, y + 1, c); }
void vline(Image& image, int x, int y0, int y1, Rgb c) { fill_rect(image, x, y0, x + 1, y1, c); }

int text_px(const std::string& text, int scale = kScale) { return text_width(text) * scale; }

// `text`, or its longest prefix followed by ".." that is at most max_px wide
// ("" when not even that fits).
std::string fit_text(const std::string& text, int max_px, int scale = kScale) {
  if (text_px(text, scale) <= max_px) return text;
  for (std::size_t n = text.size(); n-- > 0;) {
    const std::string cut = text.substr(0, n) + "..";
    if (text_px(cut, scale) <= max_px) return cut;
  }
  return "";
}

enum class Align { kLeft, kCenter, kRight };

// Horizontal text whose capitals span rows [y_top, y_top + 7 * scale); x is the
// left edge, centre or right edge by `align`.
void draw_text(Image& image, const std::string& text, int x, int y_top, Rgb c,
               Align align = Align::kLeft, int scale = kScale) {
  const int w = text_px(text, scale);
  if (align == Align::kCenter) x -= w / 2;
  if (align == Align::kRight) x -= w;
  for (const TextCell& cell : layout_text(text)) {
    const int px = x + cell.x * scale;
    const int py = y_top + (kGlyphHeight - 1 - cell.y) * scale;
    fill_rect(image, px, py, px + scale, py + scale, c);
  }
}

// Text turned 90 degrees anticlockwise (reads bottom to top): the tops of the
// glyphs face x_left, the first character ends at y_bottom.
void draw_text_up(Image& image, const std::string& text, int x_left, int y_bottom, Rgb c,
                  int scale = kScale) {
  for (const TextCell& cell : layout_text(text)) {
    const int px = x_left + (kGlyphHeight - 1 - cell.y) * scale;
    const int py = y_bottom - (cell.x + 1) * scale;
    fill_rect(image, px, py, px + scale, py + scale, c);
  }
}

// The title, bold, centred on the top margin; returns the first free row below it.
int draw_title(Image& image, const std::string& title) {
  const std::string t = fit_text(title, image.width - 2 * kMargin - 1);
  const int x = (image.width - text_px(t) - 1) / 2;
  draw_text(image, t, x, kMargin, kInk);
  draw_text(image, t, x + 1, kMargin, kInk);
  return kMargin + kTextH + 10;
}

void draw_no_data(Image& image, int y_top) {
  const int y = std::max(y_top, (image.height - kTextH) / 2);
  draw_text(image, "no data", image.width / 2, y, kMuted, Align::kCenter);
}

struct LegendEntry {
  std::string name;
  Rgb color;
};

// Legend entries (swatch + name) in rows centred in [x0, x1) from y_top;
// draws only when image is given. Returns the height used (0 when empty).
int legend(Image* image, const std::vector<LegendEntry>& entries, int x0, int x1, int y_top) {
  constexpr int kGap = 20, kRowGap = 6;
  const int avail = x1 - x0;
  std::vector<std::vector<std::pair<std::string, Rgb>>> rows;
  std::vector<int> row_w;
  for (const LegendEntry& e : entries) {
    const std::string name = fit_text(e.name, std::min(220, avail - kSwatch - 6));
    const int w = kSwatch + 6 + text_px(name);
    if (rows.empty() || row_w.back() + kGap + w > avail) {
      rows.emplace_back();
      row_w.push_back(-kGap);
    }
    rows.back().push_back({name, e.color});
    row_w.back() += kGap + w;
  }
  if (image)
    for (std::size_t r = 0; r < rows.size(); ++r) {
      int x = x0 + (avail - row_w[r]) / 2;
      const int y = y_top + static_cast<int>(r) * (kTextH + kRowGap);
      for (const auto& [name, color] : rows[r]) {
        fill_rect(*image, x, y, x + kSwatch, y + kSwatch, color);
        draw_text(*image, name, x + kSwatch + 6, y, kInk);
        x += kSwatch + 6 + text_px(name) + kGap;
      }
    }
  const int n = static_cast<int>(rows.size());
  return n == 0 ? 0 : n * kTextH + (n - 1) * kRowGap;
}

int legend_width(const std::vector<LegendEntry>& entries) {
  int w = 0;
  for (const LegendEntry& e : entries) w += (w ? 20 : 0) + kSwatch + 6 + text_px(fit_text(e.name, 220));
  return w;
}

std::string percent(double v) { return std::to_string(static_cast<int>(std::lround(v * 100.0))) + "%"; }

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

// ---------------------------------------------------------------------------
// Number formats and axis steps of the timing chart.

std::string format_fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string format_seconds(double s) { return format_fixed(s, s < 1.0 ? 2 : (s < 100.0 ? 1 : 0)); }

int decimals_of(double step) {
  int d = 0;
  while (d < 6 && std::fabs(step * std::pow(10.0, d) - std::round(step * std::pow(10.0, d))) > 1e-6) ++d;
  return d;
}

// The round steps (1, 2, 2.5, 5) x 10^k from the one at or above `raw` upwards.
std::vector<double> nice_steps_from(double raw) {
  std::vector<double> steps;
  const int k0 = static_cast<int>(std::floor(std::log10(raw)));
  for (int k = k0 - 1; steps.size() < 12; ++k)
    for (double m : {1.0, 2.0, 2.5, 5.0}) {
      const double s = m * std::pow(10.0, k);
      if (s >= raw * (1.0 - 1e-9)) steps.push_back(s);
    }
  return steps;
}

}  // namespace

Color series_color(std::size_t i) { return categorical_color(static_cast<int>(i % 10)); }

Color cell_state_color(CellState state) {
  switch (state) {
    case CellState::kSuccess: return {0.18f, 0.63f, 0.26f};
    case CellState::kFailure: return {0.84f, 0.19f, 0.15f};
    case CellState::kMissing: break;
  }
  return {0.80f, 0.80f, 0.80f};
}

// ---------------------------------------------------------------------------

Image bar_chart(const std::string& title, const std::vector<std::string>& groups,
                const std::vector<BarSeries>& series, const std::string& y_label, int width,
                int height) {
  require(width >= 240 && height >= 180, "bar_chart: image " + std::to_string(width) + "x" +
                                             std::to_string(height) + " is under 240x180");
  for (const BarSeries& s : series) {
    require(s.values.size() == groups.size(),
            "bar_chart: series '" + s.name + "' has " + std::to_string(s.values.size()) +
                " values for " + std::to_string(groups.size()) + " groups");
    for (std::size_t g = 0; g < s.values.size(); ++g)
      require(std::isnan(s.values[g]) || (s.values[g] >= -1e-9 && s.values[g] <= 1.0 + 1e-9),
              "bar_chart: value " + std::to_string(s.values[g]) + " of series '" + s.name +
                  "', group '" + groups[g] + "' is outside [0, 1]");
  }
  Image image = blank(width, height);
  int y = draw_title(image, title);
  if (groups.empty() || series.empty()) {
    draw_no_data(image, y);
    return image;
  }

  // Legend between the title and the plot, so that it never covers a bar.
  std::vector<LegendEntry> entries;
  for (std::size_t s = 0; s < series.size(); ++s) entries.push_back({series[s].name, rgb(series_color(s))});
  const int legend_h = legend(&image, entries, kMargin, width - kMargin, y);
  y += legend_h + (legend_h ? 8 : 0);

  const int y_label_w = y_label.empty() ? 0 : kTextH + 8;
  const int plot_left = kMargin + y_label_w + text_px("100%") + 8;
  const int plot_right = width - kMargin - 4;
  const int plot_top = y + kTextH + 6;  // room for the value label of a 100 % bar
  const int n_groups = static_cast<int>(groups.size());
  const double pitch = static_cast<double>(plot_right - plot_left) / n_groups;
  // Group names under their bars; turned upright (up to 120 px) where one is
  // wider than its group and the group is wide enough for a line of text.
  const int kMaxUpright = std::min(120, height / 4);
  bool upright = false;
  int upright_h = 0;
  for (const std::string& g : groups) {
    upright = upright || text_px(g) > static_cast<int>(pitch) - 6;
    upright_h = std::max(upright_h, std::min(text_px(g), kMaxUpright));
  }
  upright = upright && pitch >= kTextH + 4;
  const int plot_bottom = height - kMargin - 8 - (upright ? upright_h : kTextH);
  require(plot_bottom - plot_top >= 40 && plot_right - plot_left >= 40,
          "bar_chart: image " + std::to_string(width) + "x" + std::to_string(height) +
              " leaves no room for the plot");
  const auto y_of = [&](double v) {
    return plot_bottom - static_cast<int>(std::lround(v * (plot_bottom - plot_top)));
  };

  // Gridlines every 25 %; tick labels on every one that leaves room for them.
  const int plot_h = plot_bottom - plot_top;
  const int label_every = plot_h / 4 >= kTextH + 4 ? 1 : (plot_h / 2 >= kTextH + 4 ? 2 : 4);
  for (int k = 0; k <= 4; ++k) {
    const int yy = y_of(k / 4.0);
    hline(image, plot_left, plot_right, yy, kGridLine);
    if (k % label_every == 0)
      draw_text(image, percent(k / 4.0), plot_left - 8, yy - kTextH / 2, kMuted, Align::kRight);
  }
  if (!y_label.empty()) {
    const std::string label = fit_text(y_label, plot_bottom - plot_top);
    draw_text_up(image, label, kMargin, (plot_top + plot_bottom + text_px(label)) / 2, kInk);
  }

  // Bars: each group takes an equal pitch, its bars 80 % of it.
  const int n_series = static_cast<int>(series.size());
  const double slot = pitch * 0.8 / n_series;
  const int gap = slot >= 8.0 ? 2 : 0;
  const int bar_w = std::max(1, static_cast<int>(slot) - gap);
  for (int g = 0; g < n_groups; ++g) {
    const double gx0 = plot_left + pitch * g + pitch * 0.1;
    for (int s = 0; s < n_series; ++s) {
      const double v = series[s].values[g];
      const int x0 = static_cast<int>(std::lround(gx0 + slot * s)) + gap / 2;
      const int xc = x0 + bar_w / 2;
      const bool measured = !std::isnan(v);
      const double vc = measured ? std::clamp(v, 0.0, 1.0) : 0.0;
      if (measured) fill_rect(image, x0, y_of(vc), x0 + bar_w, plot_bottom, rgb(series_color(s)));
      // The value over its bar, smaller where the bar is narrow, none where even that overlaps.
      const std::string label = measured ? percent(vc) : "-";
      for (int scale : {kScale, 1})
        if (text_px(label, scale) <= static_cast<int>(slot) - 2) {
          draw_text(image, label, xc, y_of(vc) - 4 - kGlyphHeight * scale, kInk, Align::kCenter, scale);
          break;
        }
    }
    const int xc = static_cast<int>(std::lround(plot_left + pitch * (g + 0.5)));
    if (upright) {
      const std::string name = fit_text(groups[g], kMaxUpright);
      draw_text_up(image, name, xc - kTextH / 2, plot_bottom + 8 + text_px(name), kInk);
    } else {
      const std::string name = fit_text(groups[g], static_cast<int>(pitch) - 6);
      if (name != "..") draw_text(image, name, xc, plot_bottom + 8, kInk, Align::kCenter);
    }
  }
  hline(image, plot_left, plot_right, plot_bottom, kAxis);
  vline(image, plot_left, plot_top, plot_bottom + 1, kAxis);
  return image;
}

// ---------------------------------------------------------------------------

namespace {

constexpr int kMaxColumnName = 160;  // px of a vertical test-case name
constexpr int kMaxRowLabel = 220;    // px of a variant name

std::vector<LegendEntry> grid_legend() {
  return {{"success", rgb(cell_state_color(CellState::kSuccess))},
          {"failure", rgb(cell_state_color(CellState::kFailure))},
          {"missing", rgb(cell_state_color(CellState::kMissing))}};
}

std::string totals_text(int ok, int decided) {
  if (decided == 0) return "-";
  return std::to_string(ok) + "/" + std::to_string(decided) + " " +
         percent(static_cast<double>(ok) / decided);
}

// Column index labels: every `stride`-th column (1-based) and the first.
int index_stride(int n_columns, int pitch) {
  const int widest = text_px(std::to_string(n_columns));
  for (int stride : {5, 10, 20, 50, 100, 200, 500, 1000, 10000})
    if (stride * pitch >= widest + 6) return stride;
  return 100000;
}

}  // namespace

OutcomeGridLayout outcome_grid_layout(const std::string& title, const std::vector<std::string>& rows,
                                      const std::vector<std::string>& columns, int cell_px) {
  require(cell_px >= 4 && cell_px <= 64,
          "outcome_grid: cell_px " + std::to_string(cell_px) + " is outside 4..64");
  OutcomeGridLayout L;
  L.pitch_x = cell_px;
  L.pitch_y = std::max(cell_px, 18);
  L.cell_w = L.pitch_x - 1;
  L.cell_h = L.pitch_y - 1;
  const int title_w = std::min(text_px(title) + 2 * kMargin + 2, 1600);
  if (rows.empty() || columns.empty()) {
    L.width = std::max(240, title_w);
    L.height = kMargin + kTextH + 10 + kTextH + kMargin;
    return L;
  }
  L.column_names = cell_px >= 16;
  int label_w = text_px(L.column_names ? "sum" : "case");
  for (const std::string& r : rows) label_w = std::max(label_w, std::min(text_px(r), kMaxRowLabel));
  const int n = static_cast<int>(columns.size());
  const int totals_w = text_px(totals_text(n, n));
  L.cells_left = kMargin + label_w + 8;
  L.width = L.cells_left + n * L.pitch_x + 10 + totals_w + kMargin;
  L.width = std::max({L.width, title_w, legend_width(grid_legend()) + 2 * kMargin});
  int header_h = kTextH + 8;
  if (L.column_names) {
    int longest = 0;
    for (const std::string& c : columns) longest = std::max(longest, text_px(fit_text(c, kMaxColumnName)));
    header_h = longest + 6;
  }
  L.cells_top = kMargin + kTextH + 10 + kTextH + 12 + header_h;
  L.height = L.cells_top + (static_cast<int>(rows.size()) + 1) * L.pitch_y + kMargin;
  return L;
}

Image outcome_grid(const std::string& title, const std::vector<std::string>& rows,
                   const std::vector<std::string>& columns,
                   const std::vector<std::vector<CellState>>& cells, int cell_px) {
  require(cells.size() == rows.size(), "outcome_grid: " + std::to_string(cells.size()) +
                                           " rows of cells for " + std::to_string(rows.size()) + " rows");
  for (std::size_t r = 0; r < cells.size(); ++r)
    require(cells[r].size() == columns.size(),
            "outcome_grid: row '" + rows[r] + "' has " + std::to_string(cells[r].size()) +
                " cells for " + std::to_string(columns.size()) + " columns");
  const OutcomeGridLayout L = outcome_grid_layout(title, rows, columns, cell_px);
  Image image = blank(L.width, L.height);
  const int y = draw_title(image, title);
  if (rows.empty() || columns.empty()) {
    draw_no_data(image, y);
    return image;
  }
  legend(&image, grid_legend(), kMargin, L.width - kMargin, y);

  const int n_rows = static_cast<int>(rows.size());
  const int n_cols = static_cast<int>(columns.size());
  const int label_right = L.cells_left - 8;
  const int label_w = label_right - kMargin;
  const auto cell_x = [&](int c) { return L.cells_left + c * L.pitch_x; };
  const auto cell_y = [&](int r) { return L.cells_top + r * L.pitch_y; };
  const int text_dy = (L.cell_h - kTextH + 1) / 2;

  // Column header: vertical names, or indices with a tick.
  if (L.column_names) {
    for (int c = 0; c < n_cols; ++c)
      draw_text_up(image, fit_text(columns[c], kMaxColumnName), cell_x(c) + (L.cell_w - kTextH) / 2,
                   L.cells_top - 4, kInk);
  } else {
    const int stride = index_stride(n_cols, L.pitch_x);
    const int label_y = L.cells_top - 8 - kTextH;
    draw_text(image, "case", label_right, label_y, kMuted, Align::kRight);
    for (int c = 0; c < n_cols; ++c) {
      const std::string idx = std::to_string(c + 1);
      const bool first_fits =
          (stride - 1) * L.pitch_x >= text_px(idx) + text_px(std::to_string(stride)) / 2 + 4;
      if ((c + 1) % stride != 0 && !(c == 0 && first_fits)) continue;
      const int xc = cell_x(c) + L.cell_w / 2;
      draw_text(image, idx, xc, label_y, kInk, Align::kCenter);
      vline(image, xc, L.cells_top - 5, L.cells_top - 1, kAxis);
    }
  }

  // Cells, row labels and per-row totals.
  std::vector<int> column_ok(n_cols, 0);
  for (int r = 0; r < n_rows; ++r) {
    int ok = 0, decided = 0;
    for (int c = 0; c < n_cols; ++c) {
      const CellState s = cells[r][c];
      fill_rect(image, cell_x(c), cell_y(r), cell_x(c) + L.cell_w, cell_y(r) + L.cell_h,
                rgb(cell_state_color(s)));
      if (s != CellState::kMissing) ++decided;
      if (s == CellState::kSuccess) {
        ++ok;
        ++column_ok[c];
      }
    }
    draw_text(image, fit_text(rows[r], label_w), label_right, cell_y(r) + text_dy, kInk, Align::kRight);
    draw_text(image, totals_text(ok, decided), cell_x(n_cols) + 10, cell_y(r) + text_dy, kInk);
  }

  // Column sums: successes per test case, darker blue for more, the count where it fits.
  draw_text(image, "sum", label_right, cell_y(n_rows) + text_dy, kMuted, Align::kRight);
  for (int c = 0; c < n_cols; ++c) {
    const double t = static_cast<double>(column_ok[c]) / n_rows;
    const auto mix = [t](int a, int b) { return static_cast<std::uint8_t>(std::lround(a + (b - a) * t)); };
    const Rgb shade{mix(222, 8), mix(235, 81), mix(247, 156)};
    fill_rect(image, cell_x(c), cell_y(n_rows), cell_x(c) + L.cell_w, cell_y(n_rows) + L.cell_h, shade);
    const std::string count = std::to_string(column_ok[c]);
    for (int scale : {kScale, 1})
      if (text_px(count, scale) <= L.cell_w - 4 && kGlyphHeight * scale <= L.cell_h - 2) {
        draw_text(image, count, cell_x(c) + (L.cell_w + 1) / 2,
                  cell_y(n_rows) + (L.cell_h - kGlyphHeight * scale + 1) / 2, ink_on(shade), Align::kCenter,
                  scale);
        break;
      }
  }
  return image;
}

// ---------------------------------------------------------------------------

Image stage_times_chart(const std::string& title, const std::vector<std::string>& regimes,
                        const std::vector<std::vector<TimedStage>>& stages, int width, int height) {
  require(width >= 240 && height >= 140, "stage_times_chart: image " + std::to_string(width) + "x" +
                                             std::to_string(height) + " is under 240x140");
  require(stages.size() == regimes.size(), "stage_times_chart: " + std::to_string(stages.size()) +
                                               " stage lists for " + std::to_string(regimes.size()) +
                                               " regimes");
  // Stage colours by first appearance; totals per regime.
  std::map<std::string, int> color_of;
  std::vector<LegendEntry> entries;
  std::vector<double> totals;
  double max_total = 0.0;
  for (std::size_t r = 0; r < stages.size(); ++r) {
    double total = 0.0;
    for (const TimedStage& s : stages[r]) {
      require(std::isfinite(s.seconds) && s.seconds >= 0.0,
              "stage_times_chart: stage '" + s.name + "' of regime '" + regimes[r] + "' takes " +
                  std::to_string(s.seconds) + " s");
      if (color_of.emplace(s.name, static_cast<int>(entries.size())).second)
        entries.push_back({s.name, rgb(series_color(entries.size()))});
      total += s.seconds;
    }
    totals.push_back(total);
    max_total = std::max(max_total, total);
  }

  // The height grows to give each regime at least 20 px.
  const int n = static_cast<int>(regimes.size());
  const int legend_h = legend(nullptr, entries, kMargin, width - kMargin, 0);
  const int plot_top = kMargin + kTextH + 10 + legend_h + (legend_h ? 12 : 0);
  const int bottom_h = 6 + kTextH + 6 + kTextH + kMargin;  // tick labels, caption
  height = std::max(height, plot_top + 20 * n + bottom_h);
  Image image = blank(width, height);
  const int y = draw_title(image, title);
  if (regimes.empty() || entries.empty()) {
    draw_no_data(image, y);
    return image;
  }
  legend(&image, entries, kMargin, width - kMargin, y);

  int label_w = 0;
  for (const std::string& r : regimes) label_w = std::max(label_w, std::min(text_px(r), width / 4));
  int total_w = 0;
  for (double t : totals) total_w = std::max(total_w, text_px(format_seconds(t) + " s"));
  const int plot_left = kMargin + label_w + 10;
  const int plot_right = width - kMargin - total_w - 8;
  const int plot_bottom = height - bottom_h;
  require(plot_right - plot_left >= 40, "stage_times_chart: width " + std::to_string(width) +
                                            " leaves no room for the bars");

  // A round step whose tick labels do not touch.
  const int plot_w = plot_right - plot_left;
  const double span = max_total > 0.0 ? max_total : 1.0;
  double step = 0.0, axis_max = 0.0;
  for (double s : nice_steps_from(span / 6.0)) {
    step = s;
    axis_max = std::ceil(span / s - 1e-9) * s;
    const int widest = text_px(format_fixed(axis_max, decimals_of(s)));
    if (plot_w * (s / axis_max) >= widest + 12) break;
  }
  const auto x_of = [&](double t) {
    return plot_left + static_cast<int>(std::lround(t / axis_max * plot_w));
  };
  const int n_ticks = static_cast<int>(std::lround(axis_max / step));
  for (int k = 0; k <= n_ticks; ++k) {
    const int xx = x_of(k * step);
    vline(image, xx, plot_top, plot_bottom, kGridLine);
    draw_text(image, format_fixed(k * step, decimals_of(step)), xx, plot_bottom + 6, kMuted, Align::kCenter);
  }
  draw_text(image, "time [s]", (plot_left + plot_right) / 2, plot_bottom + 6 + kTextH + 6, kInk,
            Align::kCenter);

  const double pitch = static_cast<double>(plot_bottom - plot_top) / n;
  const int bar_h = std::clamp(static_cast<int>(std::lround(pitch * 0.65)), 8, 36);
  for (int r = 0; r < n; ++r) {
    const int yc = plot_top + static_cast<int>(std::lround(pitch * (r + 0.5)));
    const int y0 = yc - bar_h / 2;
    double t = 0.0;
    for (const TimedStage& s : stages[r]) {
      const int x0 = x_of(t), x1 = x_of(t + s.seconds);
      t += s.seconds;
      const Rgb c = entries[color_of.at(s.name)].color;
      fill_rect(image, x0, y0, x1, y0 + bar_h, c);
      if (x1 - x0 >= 3) vline(image, x1 - 1, y0, y0 + bar_h, kWhite);  // segment boundary
      const std::string label = format_seconds(s.seconds);
      if (text_px(label) <= x1 - x0 - 6 && bar_h >= kTextH + 2)
        draw_text(image, label, (x0 + x1) / 2, yc - kTextH / 2, ink_on(c), Align::kCenter);
    }
    draw_text(image, format_seconds(totals[r]) + " s", x_of(totals[r]) + 6, yc - kTextH / 2, kInk);
    draw_text(image, fit_text(regimes[r], label_w), plot_left - 10, yc - kTextH / 2, kInk, Align::kRight);
  }
  vline(image, plot_left, plot_top, plot_bottom + 1, kAxis);
  hline(image, plot_left, plot_right + 1, plot_bottom, kAxis);
  return image;
}

}  // namespace gengrasp::render
