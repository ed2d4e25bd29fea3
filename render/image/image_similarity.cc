#include "render/image/image_similarity.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace gengrasp::render {
namespace {

bool differs(const std::uint8_t* p, const std::uint8_t* q, int threshold) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(static_cast<int>(p[c]) - static_cast<int>(q[c])) > threshold) return true;
  return false;
}

std::vector<bool> foreground_mask(const Image& image, int threshold) {
  std::vector<bool> mask(static_cast<std::size_t>(image.width) * image.height, false);
  if (image.width == 0 || image.height == 0) return mask;
  const std::uint8_t* bg = image.pixel(0, 0);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      mask[static_cast<std::size_t>(y) * image.width + x] = differs(image.pixel(x, y), bg, threshold);
  return mask;
}

// Mean colour of the cell at (x0, y0) of at most block x block pixels.
void cell_mean(const Image& image, int x0, int y0, int block, double out[3]) {
  out[0] = out[1] = out[2] = 0.0;
  int n = 0;
  for (int y = y0; y < std::min(y0 + block, image.height); ++y)
    for (int x = x0; x < std::min(x0 + block, image.width); ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      for (int c = 0; c < 3; ++c) out[c] += p[c];
      ++n;
    }
  for (int c = 0; c < 3; ++c) out[c] /= std::max(n, 1);
}

// Fraction of the cell at (x0, y0) that is foreground in `mask`.
double cell_foreground(const std::vector<bool>& mask, int width, int height, int x0, int y0, int block) {
  int n = 0, fg = 0;
  for (int y = y0; y < std::min(y0 + block, height); ++y)
    for (int x = x0; x < std::min(x0 + block, width); ++x) {
      fg += mask[static_cast<std::size_t>(y) * width + x];
      ++n;
    }
  return n == 0 ? 0.0 : static_cast<double>(fg) / n;
}

}  // namespace

double foreground_fraction(const Image& image, int threshold) {
  const std::vector<bool> mask = foreground_mask(image, threshold);
  if (mask.empty()) return 0.0;
  return static_cast<double>(std::count(mask.begin(), mask.end(), true)) / static_cast<double>(mask.size());
}

Similarity compare_loosely(const Image& a, const Image& b, const SimilarityParams& params) {
  Similarity s;
  s.same_size = a.width == b.width && a.height == b.height && a.width > 0 && a.height > 0;
  if (!s.same_size) {
    s.summary = "sizes differ: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " and " +
                std::to_string(b.width) + "x" + std::to_string(b.height);
    return s;
  }
  const std::vector<bool> ma = foreground_mask(a, params.foreground_threshold);
  const std::vector<bool> mb = foreground_mask(b, params.foreground_threshold);
  std::size_t na = 0, nb = 0, both = 0, either = 0;
  for (std::size_t i = 0; i < ma.size(); ++i) {
    na += ma[i];
    nb += mb[i];
    both += ma[i] && mb[i];
    either += ma[i] || mb[i];
  }
  s.foreground_a = static_cast<double>(na) / ma.size();
  s.foreground_b = static_cast<double>(nb) / mb.size();
  s.overlap = either == 0 ? 1.0 : static_cast<double>(both) / either;
  const int block = std::max(1, params.block);
  int cells = 0, agree = 0;
  for (int y = 0; y < a.height; y += block)
    for (int x = 0; x < a.width; x += block) {
      if (cell_foreground(ma, a.width, a.height, x, y, block) < params.min_cell_foreground &&
          cell_foreground(mb, a.width, a.height, x, y, block) < params.min_cell_foreground)
        continue;  // background in both: agreeing says nothing
      double ca[3], cb[3];
      cell_mean(a, x, y, block, ca);
      cell_mean(b, x, y, block, cb);
      bool ok = true;
      for (int c = 0; c < 3; ++c) ok = ok && std::abs(ca[c] - cb[c]) <= params.block_tolerance;
      agree += ok;
      ++cells;
    }
  s.block_fraction = cells == 0 ? 1.0 : static_cast<double>(agree) / cells;
  s.cells = cells;
  s.alike = s.overlap >= params.min_overlap && s.block_fraction >= params.min_block_fraction &&
            s.foreground_a >= params.min_foreground && s.foreground_b >= params.min_foreground;
  char buf[200];
  std::snprintf(buf, sizeof buf, "foreground %.3f / %.3f, overlap (IoU) %.3f, agreeing %dx%d cells %.3f of %d",
                s.foreground_a, s.foreground_b, s.overlap, block, block, s.block_fraction, s.cells);
  s.summary = buf;
  return s;
}

}  // namespace gengrasp::render
