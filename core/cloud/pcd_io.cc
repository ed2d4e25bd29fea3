#include "core/cloud/pcd_io.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <set>
#include <sstream>
#include <vector>

#include "core/cloud/lzf.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace gengrasp {
namespace {

struct PcdField {
  std::string name;
  int size = 4;
  char type = 'F';
  std::uint64_t count = 1;
  std::size_t offset = 0;  // bytes from the start of a point (binary layout)
  std::size_t token = 0;   // index of its first value on an ASCII line
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::size_t point_size = 0;
  std::size_t tokens_per_point = 0;
  std::uint64_t width = 0, height = 1, points = 0;
  bool has_width = false, has_points = false;
  Pose viewpoint = Pose::Identity();
  PcdEncoding encoding = PcdEncoding::kAscii;
  std::size_t data_offset = 0;  // first byte after the DATA line
};

std::vector<std::string> split_words(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream ss(line);
  std::string w;
  while (ss >> w) words.push_back(w);
  return words;
}

std::uint64_t parse_count(const std::string& name, const std::string& key,
                          const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || *end != '\0' || errno == ERANGE)
    throw InputError(name, key + ": '" + text + "' is not a non-negative integer");
  return v;
}

double parse_real(const std::string& name, const std::string& key, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw InputError(name, key + ": '" + text + "' is not a finite number");
  return v;
}

// Per-field checks once FIELDS/SIZE/TYPE/COUNT are all known.
void finish_fields(PcdHeader& h, const std::string& name) {
  if (h.fields.empty()) throw InputError(name, "PCD header has no FIELDS line");
  std::size_t offset = 0, token = 0;
  for (PcdField& f : h.fields) {
    const bool ok_size = f.type == 'F' ? (f.size == 4 || f.size == 8)
                                       : (f.size == 1 || f.size == 2 || f.size == 4 || f.size == 8);
    if (!ok_size)
      throw InputError(name, "field '" + f.name + "' has TYPE " + std::string(1, f.type) +
                                 " with unsupported SIZE " + std::to_string(f.size));
    if (f.count == 0 || f.count > 100000)
      throw InputError(name, "field '" + f.name + "' has COUNT " + std::to_string(f.count));
    f.offset = offset;
    f.token = token;
    offset += static_cast<std::size_t>(f.size) * f.count;
    token += f.count;
  }
  h.point_size = offset;
  h.tokens_per_point = token;
}

void parse_header_line(PcdHeader& h, const std::vector<std::string>& w, const std::string& name) {
  const std::string& key = w[0];
  const std::size_t n = w.size() - 1;
  auto expect_per_field = [&]() {
    if (h.fields.empty()) throw InputError(name, key + " before FIELDS");
    if (n != h.fields.size())
      throw InputError(name, key + " has " + std::to_string(n) + " entries for " +
                                 std::to_string(h.fields.size()) + " fields");
  };
  if (key == "VERSION") return;
  if (key == "FIELDS" || key == "COLUMNS") {
    if (n == 0) throw InputError(name, "FIELDS line is empty");
    h.fields.clear();
    for (std::size_t i = 1; i < w.size(); ++i) h.fields.push_back(PcdField{w[i]});
  } else if (key == "SIZE") {
    expect_per_field();
    for (std::size_t i = 0; i < n; ++i)
      h.fields[i].size = static_cast<int>(std::min<std::uint64_t>(parse_count(name, key, w[i + 1]), 64));
  } else if (key == "TYPE") {
    expect_per_field();
    for (std::size_t i = 0; i < n; ++i) {
      if (w[i + 1].size() != 1 || std::strchr("FUI", w[i + 1][0]) == nullptr)
        throw InputError(name, "TYPE '" + w[i + 1] + "' is not F, U or I");
      h.fields[i].type = w[i + 1][0];
    }
  } else if (key == "COUNT") {
    expect_per_field();
    for (std::size_t i = 0; i < n; ++i) h.fields[i].count = parse_count(name, key, w[i + 1]);
  } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
    if (n != 1) throw InputError(name, key + " needs one value");
    const std::uint64_t v = parse_count(name, key, w[1]);
    if (key == "WIDTH") h.width = v, h.has_width = true;
    if (key == "HEIGHT") h.height = v;
    if (key == "POINTS") h.points = v, h.has_points = true;
  } else if (key == "VIEWPOINT") {
    if (n != 7) throw InputError(name, "VIEWPOINT needs 7 values (tx ty tz qw qx qy qz)");
    double v[7];
    for (int i = 0; i < 7; ++i) v[i] = parse_real(name, key, w[i + 1]);
    const double qn = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
    if (qn < 1e-9) throw InputError(name, "VIEWPOINT has a zero quaternion");
    h.viewpoint = make_pose(v[0], v[1], v[2], v[3], v[4], v[5], v[6]);
  } else {
    throw InputError(name, "unknown PCD header keyword '" + key + "'");
  }
}

PcdHeader parse_header(const std::string& bytes, const std::string& name) {
  PcdHeader h;
  std::size_t pos = 0;
  bool have_data = false;
  std::set<std::string> seen;
  while (!have_data) {
    if (pos >= bytes.size())
      throw InputError(name, bytes.empty() ? "file is empty"
                                           : "PCD header ends before its DATA line (truncated "
                                             "or not a PCD file)");
    std::size_t eol = bytes.find('\n', pos);
    const bool last = eol == std::string::npos;
    if (last) eol = bytes.size();
    std::string line = bytes.substr(pos, eol - pos);
    pos = last ? eol : eol + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> w = split_words(line);
    if (w.empty() || w[0][0] == '#') continue;
    // A keyword given twice (two HEIGHTs) would let the later one silently win.
    if (!seen.insert(w[0]).second) throw InputError(name, "PCD header gives " + w[0] + " twice");
    if (w[0] == "DATA") {
      if (w.size() != 2) throw InputError(name, "DATA needs one value");
      if (w[1] == "ascii") h.encoding = PcdEncoding::kAscii;
      else if (w[1] == "binary") h.encoding = PcdEncoding::kBinary;
      else if (w[1] == "binary_compressed") h.encoding = PcdEncoding::kBinaryCompressed;
      else throw InputError(name, "unknown DATA encoding '" + w[1] + "'");
      have_data = true;
    } else {
      parse_header_line(h, w, name);
    }
  }
  h.data_offset = pos;
  finish_fields(h, name);
  if (!h.has_width) h.width = h.points;
  if (!h.has_points) h.points = h.width * h.height;
  if (h.width > 0xffffffffULL || h.height > 0xffffffffULL || h.height == 0 ||
      h.width * h.height != h.points)
    throw InputError(name, "WIDTH " + std::to_string(h.width) + " x HEIGHT " +
                               std::to_string(h.height) + " does not match POINTS " +
                               std::to_string(h.points));
  return h;
}

const PcdField* find_field(const PcdHeader& h, const char* field, const std::string& name,
                           bool required) {
  for (const PcdField& f : h.fields)
    if (f.name == field) return &f;
  if (required) throw InputError(name, std::string("PCD file has no field '") + field + "'");
  return nullptr;
}

double read_scalar(const std::uint8_t* p, char type, int size) {
  switch (type) {
    case 'F':
      if (size == 4) { float v; std::memcpy(&v, p, 4); return v; }
      { double v; std::memcpy(&v, p, 8); return v; }
    case 'U':
      if (size == 1) return *p;
      if (size == 2) { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
      if (size == 4) { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
      { std::uint64_t v; std::memcpy(&v, p, 8); return static_cast<double>(v); }
    default:
      if (size == 1) return static_cast<std::int8_t>(*p);
      if (size == 2) { std::int16_t v; std::memcpy(&v, p, 2); return v; }
      if (size == 4) { std::int32_t v; std::memcpy(&v, p, 4); return v; }
      { std::int64_t v; std::memcpy(&v, p, 8); return static_cast<double>(v); }
  }
}

// The wanted fields: x y z, then normal_x/y/z (null when absent).
struct Wanted {
  const PcdField* f[6] = {};
  bool normals = false;
  const PcdField* rgb = nullptr;  // "rgb" (float-packed, as PCL writes it) or "rgba" (uint32): 0xAARRGGBB
};

std::array<std::uint8_t, 3> unpack_rgb(std::uint32_t v) {
  return {static_cast<std::uint8_t>((v >> 16) & 0xff), static_cast<std::uint8_t>((v >> 8) & 0xff),
          static_cast<std::uint8_t>(v & 0xff)};
}

Wanted wanted_fields(const PcdHeader& h, const std::string& name) {
  Wanted w;
  const char* names[6] = {"x", "y", "z", "normal_x", "normal_y", "normal_z"};
  for (int i = 0; i < 6; ++i) w.f[i] = find_field(h, names[i], name, i < 3);
  w.normals = w.f[3] && w.f[4] && w.f[5];
  w.rgb = find_field(h, "rgb", name, false);
  if (!w.rgb) w.rgb = find_field(h, "rgba", name, false);
  if (w.rgb && (w.rgb->size != 4 || w.rgb->count != 1)) w.rgb = nullptr;  // not a packed colour: ignored
  return w;
}

// Binary layouts: value of field f for point i is at data + start(f) + i * stride(f).
void read_binary_values(const PcdHeader& h, const Wanted& w, const std::uint8_t* data,
                        bool field_major, PointCloud& cloud) {
  const std::size_t n = static_cast<std::size_t>(h.points);
  const int nf = w.normals ? 6 : 3;
  for (int k = 0; k < nf; ++k) {
    const PcdField& f = *w.f[k];
    const std::size_t start = field_major ? f.offset * n : f.offset;
    const std::size_t stride = field_major ? f.size * f.count : h.point_size;
    auto& target = k < 3 ? cloud.points : cloud.normals;
    for (std::size_t i = 0; i < n; ++i)
      target[i][k % 3] = static_cast<float>(read_scalar(data + start + i * stride, f.type, f.size));
  }
  if (w.rgb) {
    const std::size_t start = field_major ? w.rgb->offset * n : w.rgb->offset;
    const std::size_t stride = field_major ? 4 : h.point_size;
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t v;
      std::memcpy(&v, data + start + i * stride, 4);  // the bits, whatever the TYPE (PCL's rgb is a float)
      cloud.colors[i] = unpack_rgb(v);
    }
  }
}

void read_ascii_values(const PcdHeader& h, const Wanted& w, const std::string& bytes,
                       const std::string& name, PointCloud& cloud) {
  std::size_t token_of_slot[6];
  const int nf = w.normals ? 6 : 3;
  for (int k = 0; k < nf; ++k) token_of_slot[k] = w.f[k]->token;
  std::size_t pos = h.data_offset;
  const std::size_t end = bytes.size();
  char buf[96];
  for (std::size_t i = 0; i < h.points; ++i) {
    float values[6] = {0, 0, 0, 0, 0, 0};
    for (std::size_t t = 0; t < h.tokens_per_point; ++t) {
      while (pos < end && std::isspace(static_cast<unsigned char>(bytes[pos]))) ++pos;
      if (pos >= end)
        throw InputError(name, "ASCII data ends at point " + std::to_string(i) + " of " +
                                   std::to_string(h.points) + " (truncated)");
      const std::size_t start = pos;
      while (pos < end && !std::isspace(static_cast<unsigned char>(bytes[pos]))) ++pos;
      // The token as a C string, copied once and only when a wanted field reads it.
      bool copied = false;
      const auto token = [&]() -> const char* {
        if (!copied) {
          const std::size_t len = std::min(pos - start, sizeof buf - 1);
          std::memcpy(buf, bytes.data() + start, len);
          buf[len] = '\0';
          copied = true;
        }
        return buf;
      };
      if (w.rgb && w.rgb->token == t) {
        // PCL writes a float-packed rgb as the float's decimal value, rgba as an integer.
        char* stop = nullptr;
        std::uint32_t bits = 0;
        if (w.rgb->type == 'F') {
          const float f = std::strtof(token(), &stop);
          std::memcpy(&bits, &f, 4);
        } else {
          bits = static_cast<std::uint32_t>(std::strtoull(token(), &stop, 10));
        }
        if (stop == buf || *stop != '\0')
          throw InputError(name, "point " + std::to_string(i) + ": colour '" + std::string(buf) + "' is not a number");
        cloud.colors[i] = unpack_rgb(bits);
      }
      for (int k = 0; k < nf; ++k) {
        if (token_of_slot[k] != t) continue;
        char* stop = nullptr;
        const double v = std::strtod(token(), &stop);
        if (stop == buf || *stop != '\0')
          throw InputError(name, "point " + std::to_string(i) + ": '" + std::string(buf) +
                                     "' is not a number");
        values[k] = static_cast<float>(v);
      }
    }
    cloud.points[i] = Eigen::Vector3f(values[0], values[1], values[2]);
    if (w.normals) cloud.normals[i] = Eigen::Vector3f(values[3], values[4], values[5]);
  }
}

// The two size words of binary_compressed data, checked against the file and the header before
// anything is allocated for them.
struct CompressedSizes {
  std::size_t compressed = 0, uncompressed = 0;
};
CompressedSizes compressed_sizes(const PcdHeader& h, const std::string& bytes, const std::string& name) {
  const std::size_t avail = bytes.size() - h.data_offset;
  if (avail < 8) throw InputError(name, "binary_compressed data is missing its size words");
  std::uint32_t sizes[2];
  std::memcpy(sizes, bytes.data() + h.data_offset, 8);
  const CompressedSizes c{sizes[0], sizes[1]};
  // The compressed size is the file's claim: bound it by what the file holds first (a fuzzer's
  // header of 196 million points claiming 4 GB of compressed data made the reader allocate 2.4 GB).
  if (c.compressed > avail - 8)
    throw InputError(name, "binary_compressed data holds " + std::to_string(avail - 8) + " of " +
                               std::to_string(c.compressed) + " bytes (truncated)");
  // LZF expands at most ~264/2 per input byte: a bound against absurd headers.
  const std::uint64_t expected = static_cast<std::uint64_t>(h.points) * h.point_size;
  if (expected > 140ull * c.compressed + 64)
    throw InputError(name, "binary_compressed data is too short for POINTS " +
                               std::to_string(h.points) + " (truncated or corrupt)");
  if (c.uncompressed != expected)
    throw InputError(name, "binary_compressed data unpacks to " + std::to_string(c.uncompressed) +
                               " bytes but POINTS x point size is " + std::to_string(expected));
  return c;
}

void read_compressed(const PcdHeader& h, const Wanted& w, const std::string& bytes, const CompressedSizes& sizes,
                     const std::string& name, PointCloud& cloud) {
  if (sizes.uncompressed == 0) return;
  std::vector<std::uint8_t> raw(sizes.uncompressed);
  const std::string why = lzf_decompress(
      reinterpret_cast<const std::uint8_t*>(bytes.data() + h.data_offset + 8), sizes.compressed,
      raw.data(), raw.size());
  if (!why.empty()) throw InputError(name, "corrupt binary_compressed data: " + why);
  read_binary_values(h, w, raw.data(), true, cloud);
}

}  // namespace

PointCloud parse_pcd(const std::string& bytes, const std::string& name) {
  const PcdHeader h = parse_header(bytes, name);
  const Wanted w = wanted_fields(h, name);
  for (int k = 0; k < 3; ++k)
    if (w.f[k]->count != 1)
      throw InputError(name, "field '" + w.f[k]->name + "' has COUNT " +
                                 std::to_string(w.f[k]->count) + ", expected 1");
  const std::size_t avail = bytes.size() - h.data_offset;
  // Refuse sizes the data cannot hold before allocating for them.
  if (h.points > std::numeric_limits<std::uint32_t>::max())
    throw InputError(name, "POINTS " + std::to_string(h.points) + " is too many");
  if (h.encoding == PcdEncoding::kBinary && h.points * h.point_size > avail)
    throw InputError(name, "binary data holds " + std::to_string(avail) + " of " +
                               std::to_string(h.points * h.point_size) + " bytes (truncated)");
  // Each ASCII value takes at least one character and one separator.
  if (h.encoding == PcdEncoding::kAscii && h.points * 2 * h.tokens_per_point > avail + 1)
    throw InputError(name, "ASCII data of " + std::to_string(avail) + " bytes cannot hold POINTS " +
                               std::to_string(h.points) + " (truncated)");
  const CompressedSizes sizes =
      h.encoding == PcdEncoding::kBinaryCompressed ? compressed_sizes(h, bytes, name) : CompressedSizes{};
  PointCloud cloud;
  cloud.source = name;
  cloud.X_WC = h.viewpoint;
  cloud.width = static_cast<std::uint32_t>(h.width);
  cloud.height = static_cast<std::uint32_t>(h.height);
  cloud.points.resize(static_cast<std::size_t>(h.points));
  if (w.normals) cloud.normals.resize(cloud.points.size());
  if (w.rgb) cloud.colors.resize(cloud.points.size());
  switch (h.encoding) {
    case PcdEncoding::kAscii: read_ascii_values(h, w, bytes, name, cloud); break;
    case PcdEncoding::kBinary:
      read_binary_values(h, w, reinterpret_cast<const std::uint8_t*>(bytes.data() + h.data_offset),
                         false, cloud);
      break;
    case PcdEncoding::kBinaryCompressed: read_compressed(h, w, bytes, sizes, name, cloud); break;
  }
  return cloud;
}

PointCloud read_pcd(const std::string& path) { return parse_pcd(read_file(path), path); }

std::string encode_pcd(const PointCloud& cloud, const PcdWriteOptions& options) {
  const bool normals = options.write_normals && cloud.has_normals();
  const std::size_t n = cloud.size();
  const int nf = normals ? 6 : 3;
  std::uint32_t width = cloud.width, height = cloud.height;
  if (static_cast<std::size_t>(width) * height != n) width = static_cast<std::uint32_t>(n), height = 1;
  const auto vp = pose_to_array(cloud.X_WC);
  std::string out;
  char line[512];
  out += "# .PCD v0.7 - Point Cloud Data file format (written by gengrasp)\nVERSION 0.7\n";
  out += normals ? "FIELDS x y z normal_x normal_y normal_z\nSIZE 4 4 4 4 4 4\nTYPE F F F F F F\n"
                   "COUNT 1 1 1 1 1 1\n"
                 : "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  std::snprintf(line, sizeof line,
                "WIDTH %u\nHEIGHT %u\nVIEWPOINT %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n"
                "POINTS %zu\n",
                width, height, vp[0], vp[1], vp[2], vp[3], vp[4], vp[5], vp[6], n);
  out += line;
  auto value = [&](std::size_t i, int k) {
    return k < 3 ? cloud.points[i][k] : cloud.normals[i][k - 3];
  };
  if (options.encoding == PcdEncoding::kAscii) {
    out += "DATA ascii\n";
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 0; k < nf; ++k) {
        const float v = value(i, k);
        if (std::isnan(v)) std::snprintf(line, sizeof line, "%snan", k ? " " : "");
        else std::snprintf(line, sizeof line, "%s%.9g", k ? " " : "", static_cast<double>(v));
        out += line;
      }
      out += '\n';
    }
    return out;
  }
  // Binary: point-major; binary_compressed: field-major, then LZF.
  const bool field_major = options.encoding == PcdEncoding::kBinaryCompressed;
  std::string raw(n * nf * sizeof(float), '\0');
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < nf; ++k) {
      const float v = value(i, k);
      const std::size_t at = field_major ? (k * n + i) * 4 : (i * nf + k) * 4;
      std::memcpy(&raw[at], &v, 4);
    }
  if (!field_major) return out + "DATA binary\n" + raw;
  const std::string packed =
      lzf_compress(reinterpret_cast<const std::uint8_t*>(raw.data()), raw.size());
  const std::uint32_t sizes[2] = {static_cast<std::uint32_t>(packed.size()),
                                  static_cast<std::uint32_t>(raw.size())};
  out += "DATA binary_compressed\n";
  out.append(reinterpret_cast<const char*>(sizes), 8);
  return out + packed;
}

}  // namespace gengrasp
