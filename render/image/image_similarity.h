// A loose likeness of two pictures of the same scene drawn by different
// renderers (the VTK window and the headless OSMesa image): same objects in the
// same places, same dominant colours, but not the same pixels (other
// rasterisers, anti-aliasing and fonts).
//
// Measure:
//   foreground  a pixel whose colour differs from the background (each image's
//               top-left pixel) by more than `foreground_threshold` in some channel;
//   overlap     intersection over union of the two foreground masks
//               (object placement);
//   cells       the images cut into `block` x `block` pixel cells; of the cells
//               at least `min_cell_foreground` foreground in either image, the
//               fraction whose mean colours differ by at most `block_tolerance`
//               per channel (dominant colours where the objects are);
//   alike       overlap >= min_overlap and agreeing cells >= min_block_fraction,
//               and both images show something (foreground >= min_foreground).
#pragma once

#include <string>

#include "render/image/image.h"

namespace gengrasp::render {

struct SimilarityParams {
  int foreground_threshold = 24;     // 8-bit levels
  int block = 16;                    // pixels
  int block_tolerance = 40;          // 8-bit levels, per channel of a cell's mean colour
  double min_cell_foreground = 0.25;  // a cell counts when this much of it is foreground in either image
  double min_overlap = 0.7;          // intersection over union of the foreground masks
  double min_block_fraction = 0.85;  // of cells that agree
  double min_foreground = 0.02;      // of the image that is not background, in each image
};

struct Similarity {
  bool same_size = false;
  double foreground_a = 0.0;  // fractions of the image
  double foreground_b = 0.0;
  double overlap = 0.0;
  double block_fraction = 0.0;  // of the counted cells that agree
  int cells = 0;                // counted
  bool alike = false;
  std::string summary;  // the numbers, for test messages
};

Similarity compare_loosely(const Image& a, const Image& b, const SimilarityParams& params = {});

// Fraction of pixels differing from the top-left pixel by more than `threshold`.
double foreground_fraction(const Image& image, int threshold = 24);

}  // namespace gengrasp::render
