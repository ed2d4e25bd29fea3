#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "render/image/image_compare.h"

// Writes a binary PPM (OpenCV reads it) so the test needs no image library of its own.
static std::string write_ppm(const std::string& name, int w, int h, int shift_pixels, int delta) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream out(path, std::ios::binary);
  out << "P6\n" << w << " " << h << "\n255\n";
  for (int i = 0; i < w * h; ++i) {
    unsigned char v = static_cast<unsigned char>((i * 7) % 200);
    if (i < shift_pixels) v = static_cast<unsigned char>(v + delta);
    out.put(static_cast<char>(v)).put(static_cast<char>(v)).put(static_cast<char>(v));
  }
  return path;
}

using gengrasp::render::compare_images;

TEST(ImageCompare, IdenticalPasses) {
  const auto a = write_ppm("gg_a.ppm", 40, 30, 0, 0);
  const auto r = compare_images(a, a);
  EXPECT_TRUE(r.passed);
  EXPECT_DOUBLE_EQ(r.matching_fraction, 1.0);
}

TEST(ImageCompare, SmallNoiseWithinTolerancePasses) {
  const auto a = write_ppm("gg_a.ppm", 40, 30, 0, 0);
  const auto b = write_ppm("gg_b.ppm", 40, 30, 1200, 10);
  const auto r = compare_images(b, a);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.max_channel_difference, 10);
}

TEST(ImageCompare, LargeDifferenceFailsAndWritesDiff) {
  const auto a = write_ppm("gg_a.ppm", 40, 30, 0, 0);
  const auto b = write_ppm("gg_c.ppm", 40, 30, 100, 50);
  const std::string diff = (std::filesystem::temp_directory_path() / "gg_diff.png").string();
  std::filesystem::remove(diff);
  const auto r = compare_images(b, a, {}, diff);
  EXPECT_FALSE(r.passed);
  EXPECT_NEAR(r.matching_fraction, 1.0 - 100.0 / 1200.0, 1e-9);
  EXPECT_TRUE(std::filesystem::exists(diff));
}

TEST(ImageCompare, SizeMismatchAndMissingFileFail) {
  const auto a = write_ppm("gg_a.ppm", 40, 30, 0, 0);
  const auto b = write_ppm("gg_d.ppm", 20, 30, 0, 0);
  EXPECT_FALSE(compare_images(a, b).same_size);
  const auto r = compare_images("/nonexistent.png", a);
  EXPECT_FALSE(r.loaded);
  EXPECT_NE(r.message.find("/nonexistent.png"), std::string::npos);
}
