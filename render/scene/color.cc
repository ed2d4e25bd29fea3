#include "render/scene/color.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace gengrasp::render {

Color colormap(double t) {
  // Piecewise-linear through five control colours, close to viridis.
  static constexpr std::array<Color, 5> kStops{{{0.267f, 0.005f, 0.329f},
                                                 {0.230f, 0.322f, 0.546f},
                                                 {0.128f, 0.567f, 0.551f},
                                                 {0.369f, 0.789f, 0.383f},
                                                 {0.993f, 0.906f, 0.144f}}};
  if (!std::isfinite(t)) t = 0.0;
  t = std::clamp(t, 0.0, 1.0) * static_cast<double>(kStops.size() - 1);
  const int i = std::min(static_cast<int>(t), static_cast<int>(kStops.size()) - 2);
  const float f = static_cast<float>(t - i);
  const Color& a = kStops[i];
  const Color& b = kStops[i + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

Color categorical_color(int i) {
  static constexpr std::array<Color, 10> kPalette{{{0.122f, 0.467f, 0.706f},
                                                   {1.000f, 0.498f, 0.055f},
                                                   {0.173f, 0.627f, 0.173f},
                                                   {0.839f, 0.153f, 0.157f},
                                                   {0.580f, 0.404f, 0.741f},
                                                   {0.549f, 0.337f, 0.294f},
                                                   {0.890f, 0.467f, 0.761f},
                                                   {0.498f, 0.498f, 0.498f},
                                                   {0.737f, 0.741f, 0.133f},
                                                   {0.090f, 0.745f, 0.812f}}};
  const int n = static_cast<int>(kPalette.size());
  return kPalette[((i % n) + n) % n];
}

std::uint8_t to_byte(float v) {
  if (!(v > 0.0f)) return 0;  // also NaN
  if (v >= 1.0f) return 255;
  return static_cast<std::uint8_t>(std::lround(v * 255.0f));
}

}  // namespace gengrasp::render
