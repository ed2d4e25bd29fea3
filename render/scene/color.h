// Colours of scene geometry: linear RGB in [0, 1]; opacity is a separate field
// of the geometry that carries it.
#pragma once

#include <cstdint>

namespace gengrasp::render {

struct Color {
  float r = 0.8f;
  float g = 0.8f;
  float b = 0.8f;

  friend bool operator==(const Color& a, const Color& b) {
    return a.r == b.r && a.g == b.g && a.b == b.b;
  }
  friend bool operator!=(const Color& a, const Color& b) { return !(a == b); }
};

// Named colours used across builders, so pictures read the same everywhere.
namespace colors {
inline constexpr Color kWhite{1.0f, 1.0f, 1.0f};
inline constexpr Color kBlack{0.0f, 0.0f, 0.0f};
inline constexpr Color kGrey{0.6f, 0.6f, 0.6f};
inline constexpr Color kRed{0.85f, 0.15f, 0.12f};
inline constexpr Color kGreen{0.2f, 0.7f, 0.25f};
inline constexpr Color kBlue{0.15f, 0.35f, 0.85f};
inline constexpr Color kYellow{0.95f, 0.8f, 0.15f};
inline constexpr Color kOrange{0.95f, 0.5f, 0.1f};
inline constexpr Color kBackground{0.97f, 0.97f, 0.95f};
}  // namespace colors

// A perceptually ordered colour map (dark blue -> teal -> green -> yellow) for
// scalar values; t is clamped to [0, 1].
Color colormap(double t);

// The i-th colour of a categorical palette of well separated hues (cycles after 10).
Color categorical_color(int i);

// 8-bit channel of a [0, 1] value, rounded and clamped.
std::uint8_t to_byte(float v);

}  // namespace gengrasp::render
