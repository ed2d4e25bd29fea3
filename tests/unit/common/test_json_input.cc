// Issue 19: JSON from files and peers is bounded before it is parsed, and every nlohmann error
// becomes an InputError naming its source; depth images are bounded before they allocate.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>

#include "core/cloud/depth_image.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json_input.h"
#include "core/learning/demonstration.h"

using namespace gengrasp;

namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("gengrasp_json_" + std::to_string(::getpid()) + "_" + name)).string();
}

// Expects `f` to throw InputError whose message holds every part.
template <class F>
void expect_input_error(F&& f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    for (const std::string& p : parts) EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
}

std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return ~c;
}

void put_u32(std::string& s, std::uint32_t v) {
  for (int k = 3; k >= 0; --k) s.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}

// A PNG of a signature, an IHDR claiming w x h 16-bit grey pixels, an empty IDAT and IEND: 69 bytes.
std::string png_header_only(std::uint32_t w, std::uint32_t h) {
  std::string png("\x89PNG\r\n\x1a\n", 8);
  std::string ihdr = "IHDR";
  put_u32(ihdr, w);
  put_u32(ihdr, h);
  ihdr += std::string("\x10\x00\x00\x00\x00", 5);  // 16-bit, grey, deflate, no filter, no interlace
  put_u32(png, 13);
  png += ihdr;
  put_u32(png, crc32(ihdr));
  put_u32(png, 0);  // an empty IDAT: libpng reads the header up to the first IDAT
  png += "IDAT";
  put_u32(png, crc32("IDAT"));
  put_u32(png, 0);
  png += "IEND";
  put_u32(png, crc32("IEND"));
  return png;
}

}  // namespace

TEST(JsonInput, NestingDepthSkipsStrings) {
  EXPECT_EQ(json_nesting_depth(R"({"a": [1, {"b": "[[[["}]})", 100), 3);
  EXPECT_EQ(json_nesting_depth(R"("\"[[[")", 100), 0);
  EXPECT_EQ(json_nesting_depth("[[[[[[", 3), 4);  // stops once past the limit
}

TEST(JsonInput, DeepNestingIsRefusedBeforeParsing) {
  // 100,000 levels overflowed the stack in nlohmann's recursive copy and dump.
  const std::string deep(100000, '[');
  expect_input_error([&] { parse_json_input(deep, "approval.json"); }, {"approval.json", "nested deeper than 64"});
  const std::string ok = std::string(64, '[') + std::string(64, ']');
  EXPECT_NO_THROW(parse_json_input(ok, "x"));
  JsonLimits tight;
  tight.max_depth = 3;
  expect_input_error([&] { parse_json_input("[[[[1]]]]", "x", tight); }, {"nested deeper than 3"});
}

TEST(JsonInput, OverflowUtf8AndSyntaxNameTheSource) {
  expect_input_error([] { parse_json_input(R"({"x": 1e999})", "scene.json"); }, {"scene.json", "out of range"});
  expect_input_error([] { parse_json_input("{\"x\": \"\xff\xfe\"}", "spec.json"); }, {"spec.json", "not valid JSON"});
  expect_input_error([] { parse_json_input("{\"x\": ", "controller"); }, {"controller", "not valid JSON"});
  expect_input_error([] { parse_json_input("[1,2,3]", "big.json", JsonLimits{64, 4}); }, {"big.json", "over the limit"});
}

TEST(JsonInput, WrongTypesInAReaderNameTheSource) {
  const nlohmann::json j = parse_json_input(R"({"n": "three"})", "grasp.json");
  expect_input_error([&] { return interpret_json("grasp.json", [&] { return j.value("n", 0); }); },
                     {"grasp.json", "unexpected content"});
  expect_input_error([&] { return interpret_json("grasp.json", [&] { return j.at("missing").get<int>(); }); },
                     {"grasp.json"});
}

TEST(JsonInput, ADemonstrationNestedDeeplyOrOfWrongTypesNamesItsFile) {
  const std::string path = temp_path("demo.json");
  write_file_atomic(path, R"({"format": "gengrasp-demonstration", "version": )" + std::string(70000, '[') + "\n");
  expect_input_error([&] { load_demonstration(path); }, {path, "nested deeper"});
  write_file_atomic(path, R"({"format": "gengrasp-demonstration", "version": 1, "name": 5, "hand": 7})");
  expect_input_error([&] { load_demonstration(path); }, {path});
  std::filesystem::remove(path);
}

TEST(DepthPng, AHeaderClaimingAHugeImageIsRefusedBeforeAllocating) {
  const std::string path = temp_path("huge.png");
  // 30000 x 30000 x 2 bytes = 1.8 GB claimed by 57 bytes.
  write_file_atomic(path, png_header_only(30000, 30000));
  expect_input_error([&] { read_depth_png(path); }, {path, "30000 x 30000"});
  // Within the side limit but more pixels than the file could hold compressed.
  write_file_atomic(path, png_header_only(4000, 4000));
  expect_input_error([&] { read_depth_png(path); }, {path, "more than its"});
  std::filesystem::remove(path);
}
