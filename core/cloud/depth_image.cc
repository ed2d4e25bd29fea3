#include "core/cloud/depth_image.h"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <csetjmp>
#include <cstring>
#include <nlohmann/json.hpp>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json_input.h"
#include "core/common/number_list.h"

namespace gengrasp {
namespace {

// ---- PNG (libpng, classic API; errors come back through longjmp) ----------

struct PngSource {
  const std::string* bytes = nullptr;
  std::size_t pos = 0;
};

struct PngState {
  std::string error;  // set by the error callback
  std::uint32_t width = 0, height = 0;
  int bit_depth = 0, color_type = 0;
  std::vector<std::uint16_t> pixels;
  std::vector<png_bytep> rows;
  PngSource source;
  std::string* sink = nullptr;  // writing
};

void png_error_fn(png_structp png, png_const_charp message) {
  auto* st = static_cast<PngState*>(png_get_error_ptr(png));
  st->error = message ? message : "libpng error";
  png_longjmp(png, 1);
}
void png_warning_fn(png_structp, png_const_charp) {}

void png_read_fn(png_structp png, png_bytep out, png_size_t n) {
  auto* st = static_cast<PngState*>(png_get_io_ptr(png));
  PngSource& s = st->source;
  if (n > s.bytes->size() - s.pos) png_error(png, "file ends early (truncated)");
  std::memcpy(out, s.bytes->data() + s.pos, n);
  s.pos += n;
}

void png_write_fn(png_structp png, png_bytep data, png_size_t n) {
  auto* st = static_cast<PngState*>(png_get_io_ptr(png));
  st->sink->append(reinterpret_cast<const char*>(data), n);
}
void png_flush_fn(png_structp) {}

// Decodes a 16-bit greyscale PNG into st->pixels. Only PODs and `st` (owned by
// the caller) live across setjmp, so a longjmp skips no destructor.
bool decode_png16(PngState* st) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, st, png_error_fn, png_warning_fn);
  if (!png) {
    st->error = "cannot create libpng reader";
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    if (st->error.empty()) st->error = "cannot decode PNG";
    return false;
  }
  png_set_read_fn(png, st, png_read_fn);
  png_read_info(png, info);
  png_uint_32 w = 0, h = 0;
  int interlace = 0;
  png_get_IHDR(png, info, &w, &h, &st->bit_depth, &st->color_type, &interlace, nullptr, nullptr);
  st->width = w;
  st->height = h;
  // Bounded before allocating (issue 19: a 69-byte PNG claiming 30000 x 30000 took 1.8 GB).
  // Deflate expands at most about 1032:1, so rows of 2 bytes per pixel cannot come from fewer
  // compressed bytes than this.
  const std::size_t pixels = std::size_t(w) * h;
  if (w > kMaxDepthImageSide || h > kMaxDepthImageSide || pixels > kMaxDepthImagePixels) {
    st->error = "the image claims " + std::to_string(w) + " x " + std::to_string(h) + " pixels (at most " +
                std::to_string(kMaxDepthImageSide) + " a side and " + std::to_string(kMaxDepthImagePixels) + " in all)";
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  if (st->bit_depth == 16 && (2 * pixels + h) / 1032 > st->source.bytes->size()) {
    st->error = "the image claims " + std::to_string(w) + " x " + std::to_string(h) + " pixels, more than its " +
                std::to_string(st->source.bytes->size()) + " bytes can hold (truncated?)";
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  if (st->bit_depth != 16 || st->color_type != PNG_COLOR_TYPE_GRAY) {
    png_destroy_read_struct(&png, &info, nullptr);
    return true;  // the caller reports the wrong kind of PNG
  }
  png_set_swap(png);  // PNG stores 16-bit big-endian; the host is little-endian
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  st->pixels.assign(std::size_t(w) * h, 0);
  st->rows.resize(h);
  for (png_uint_32 v = 0; v < h; ++v)
    st->rows[v] = reinterpret_cast<png_bytep>(st->pixels.data() + std::size_t(v) * w);
  png_read_image(png, st->rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

bool encode_png16(PngState* st) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, st, png_error_fn, png_warning_fn);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, info ? &info : nullptr);
    return false;
  }
  png_set_write_fn(png, st, png_write_fn, png_flush_fn);
  png_set_IHDR(png, info, st->width, st->height, 16, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_set_swap(png);
  png_write_image(png, st->rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

void check_scale(const std::string& path, double metres_per_unit) {
  if (!(metres_per_unit > 0) || !std::isfinite(metres_per_unit))
    throw InputError(path, "depth scale (metres per unit) must be positive");
}

// ---- NumPy .npy -----------------------------------------------------------

// The value after "'key':" in a NumPy header dict, up to the next ',' at depth 0.
std::string npy_value(const std::string& header, const std::string& key, const std::string& path) {
  std::size_t at = header.find("'" + key + "'");
  if (at == std::string::npos) at = header.find("\"" + key + "\"");
  if (at == std::string::npos) throw InputError(path, "NumPy header lacks '" + key + "'");
  at = header.find(':', at);
  if (at == std::string::npos) throw InputError(path, "malformed NumPy header");
  ++at;
  int depth = 0;
  std::size_t end = at;
  for (; end < header.size(); ++end) {
    const char c = header[end];
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if ((c == ',' && depth == 0) || c == '}' || depth < 0) break;
  }
  if (depth > 0 || end >= header.size()) throw InputError(path, "malformed NumPy header");
  std::string v = header.substr(at, end - at + (header[end] == ')' ? 1 : 0));
  v.erase(std::remove_if(v.begin(), v.end(), [](char c) { return std::isspace((unsigned char)c); }),
          v.end());
  return v;
}

}  // namespace

bool CameraIntrinsics::valid() const {
  return std::isfinite(fx) && std::isfinite(fy) && std::isfinite(cx) && std::isfinite(cy) &&
         fx > 0 && fy > 0;
}

DepthImage read_depth_png(const std::string& path, double metres_per_unit) {
  check_scale(path, metres_per_unit);
  const std::string bytes = read_file(path);
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
    throw InputError(path, "not a PNG file");
  PngState st;
  st.source.bytes = &bytes;
  if (!decode_png16(&st)) throw InputError(path, "cannot read PNG: " + st.error);
  if (st.bit_depth != 16 || st.color_type != PNG_COLOR_TYPE_GRAY)
    throw InputError(path, "a depth PNG must be 16-bit greyscale (millimetres), this one has " +
                               std::to_string(st.bit_depth) + "-bit samples and colour type " +
                               std::to_string(st.color_type));
  DepthImage img;
  img.width = st.width;
  img.height = st.height;
  img.depth.resize(st.pixels.size());
  for (std::size_t i = 0; i < st.pixels.size(); ++i)
    img.depth[i] = st.pixels[i] == 0 ? 0.0f : static_cast<float>(st.pixels[i] * metres_per_unit);
  return img;
}

void save_depth_png(const std::string& path, const DepthImage& image, double metres_per_unit) {
  check_scale(path, metres_per_unit);
  if (image.width == 0 || image.height == 0 ||
      image.depth.size() != std::size_t(image.width) * image.height)
    throw InputError(path, "depth image has no pixels or a wrong pixel count");
  PngState st;
  st.width = image.width;
  st.height = image.height;
  st.pixels.resize(image.depth.size());
  for (std::size_t i = 0; i < image.depth.size(); ++i) {
    const double units = std::round(image.depth[i] / metres_per_unit);
    st.pixels[i] = (std::isfinite(units) && units > 0 && units <= 65535)
                       ? static_cast<std::uint16_t>(units) : 0;
  }
  st.rows.resize(image.height);
  for (std::uint32_t v = 0; v < image.height; ++v)
    st.rows[v] = reinterpret_cast<png_bytep>(st.pixels.data() + std::size_t(v) * image.width);
  std::string out;
  st.sink = &out;
  if (!encode_png16(&st)) throw InputError(path, "cannot encode PNG: " + st.error);
  write_file_atomic(path, out);
}

DepthImage read_depth_pfm(const std::string& path) {
  const std::string bytes = read_file(path);
  // Header: "Pf" <ws> width <ws> height <ws> scale <one whitespace char> data.
  std::size_t pos = 0;
  auto token = [&]() {
    while (pos < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[pos]))) ++pos;
    const std::size_t start = pos;
    while (pos < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[pos])) &&
           pos - start < 64)
      ++pos;
    return bytes.substr(start, pos - start);
  };
  const std::string magic = token();
  if (magic == "PF") throw InputError(path, "colour PFM (PF); a depth PFM must be greyscale (Pf)");
  if (magic != "Pf") throw InputError(path, "not a PFM file (expected 'Pf')");
  const std::string ws = token(), hs = token(), ss = token();
  char* end = nullptr;
  const long w = std::strtol(ws.c_str(), &end, 10);
  const bool w_ok = !ws.empty() && *end == '\0';
  const long h = std::strtol(hs.c_str(), &end, 10);
  const bool h_ok = !hs.empty() && *end == '\0';
  const double scale = std::strtod(ss.c_str(), &end);
  if (!w_ok || !h_ok || w <= 0 || h <= 0 || w > 100000 || h > 100000 || ss.empty() ||
      *end != '\0' || scale == 0 || !std::isfinite(scale))
    throw InputError(path, "malformed PFM header");
  ++pos;  // the single whitespace character ending the header
  const std::size_t n = std::size_t(w) * std::size_t(h);
  if (pos > bytes.size() || bytes.size() - pos < n * 4)
    throw InputError(path, "PFM data holds " + std::to_string(bytes.size() > pos ? bytes.size() - pos : 0) +
                               " of " + std::to_string(n * 4) + " bytes (truncated)");
  DepthImage img;
  img.width = static_cast<std::uint32_t>(w);
  img.height = static_cast<std::uint32_t>(h);
  img.depth.resize(n);
  const bool big = scale > 0;
  for (std::size_t row = 0; row < img.height; ++row) {
    const std::size_t dst_row = img.height - 1 - row;  // PFM rows run bottom to top
    for (std::size_t u = 0; u < img.width; ++u) {
      std::uint8_t b[4];
      std::memcpy(b, bytes.data() + pos + (row * img.width + u) * 4, 4);
      if (big) std::reverse(b, b + 4);
      float v;
      std::memcpy(&v, b, 4);
      img.depth[dst_row * img.width + u] = v;
    }
  }
  return img;
}

DepthImage read_depth_npy(const std::string& path, double metres_per_unit) {
  check_scale(path, metres_per_unit);
  const std::string bytes = read_file(path);
  if (bytes.size() < 10 || bytes.compare(0, 6, "\x93NUMPY") != 0)
    throw InputError(path, "not a NumPy .npy file");
  const int major = static_cast<unsigned char>(bytes[6]);
  std::size_t header_len = 0, start = 0;
  if (major == 1) {
    header_len = std::uint8_t(bytes[8]) | (std::size_t(std::uint8_t(bytes[9])) << 8);
    start = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) throw InputError(path, "NumPy header cut short");
    for (int i = 0; i < 4; ++i) header_len |= std::size_t(std::uint8_t(bytes[8 + i])) << (8 * i);
    start = 12;
  } else {
    throw InputError(path, "unsupported NumPy format version " + std::to_string(major));
  }
  if (header_len > bytes.size() - start) throw InputError(path, "NumPy header cut short");
  const std::string header = bytes.substr(start, header_len);
  const std::size_t data = start + header_len;
  std::string descr = npy_value(header, "descr", path);
  descr.erase(std::remove_if(descr.begin(), descr.end(), [](char c) { return c == '\'' || c == '"'; }),
              descr.end());
  if (npy_value(header, "fortran_order", path) != "False")
    throw InputError(path, "Fortran-ordered arrays are not supported; save with C order");
  const std::string shape = npy_value(header, "shape", path);
  std::vector<long> dims;
  for (std::size_t i = 0; i < shape.size();) {
    if (std::isdigit(static_cast<unsigned char>(shape[i]))) {
      char* end = nullptr;
      dims.push_back(std::strtol(shape.c_str() + i, &end, 10));
      i = static_cast<std::size_t>(end - shape.c_str());
    } else {
      ++i;
    }
  }
  if (!(dims.size() == 2 || (dims.size() == 3 && dims[2] == 1)) || dims[0] <= 0 || dims[1] <= 0 ||
      dims[0] > 100000 || dims[1] > 100000)
    throw InputError(path, "a depth array must have shape (H, W) or (H, W, 1), got " + shape);
  const bool little = descr[0] == '<' || descr[0] == '|' || descr[0] == '=';
  const std::string code = descr.size() > 1 ? descr.substr(1) : descr;
  const int size = code == "f4" ? 4 : code == "f8" ? 8 : code == "u2" ? 2 : 0;
  if (size == 0 || (descr[0] != '<' && descr[0] != '>' && descr[0] != '|' && descr[0] != '='))
    throw InputError(path, "unsupported NumPy dtype '" + descr + "' (use float32, float64 or uint16)");
  DepthImage img;
  img.height = static_cast<std::uint32_t>(dims[0]);
  img.width = static_cast<std::uint32_t>(dims[1]);
  const std::size_t n = std::size_t(img.width) * img.height;
  if (bytes.size() - data < n * size)
    throw InputError(path, "NumPy data holds " + std::to_string(bytes.size() - data) + " of " +
                               std::to_string(n * size) + " bytes (truncated)");
  img.depth.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint8_t b[8];
    std::memcpy(b, bytes.data() + data + i * size, size);
    if (!little) std::reverse(b, b + size);
    if (size == 4) { float v; std::memcpy(&v, b, 4); img.depth[i] = v; }
    else if (size == 8) { double v; std::memcpy(&v, b, 8); img.depth[i] = static_cast<float>(v); }
    else { std::uint16_t v; std::memcpy(&v, b, 2); img.depth[i] = static_cast<float>(v * metres_per_unit); }
  }
  return img;
}

PointCloud depth_to_cloud(const DepthImage& image, const CameraIntrinsics& K, const Pose& X_WC,
                          const std::string& name, const DepthRange& range) {
  if (!K.valid())
    throw InputError(name, "camera intrinsics must have finite values and positive fx, fy");
  if (image.depth.size() != std::size_t(image.width) * image.height)
    throw InputError(name, "depth image pixel count does not match its size");
  PointCloud cloud;
  cloud.source = name;
  cloud.width = image.width;
  cloud.height = image.height;
  cloud.X_WC = X_WC;
  cloud.points.resize(image.depth.size());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Eigen::Matrix3d R = X_WC.linear();
  const Eigen::Vector3d t = X_WC.translation();
  for (std::uint32_t v = 0; v < image.height; ++v)
    for (std::uint32_t u = 0; u < image.width; ++u) {
      const double z = image.at(u, v);
      Eigen::Vector3f& out = cloud.points[std::size_t(v) * image.width + u];
      if (!std::isfinite(z) || z <= 0 || z < range.min_depth || z > range.max_depth) {
        out = Eigen::Vector3f(nan, nan, nan);
        continue;
      }
      const Eigen::Vector3d p_C(z * (u - K.cx) / K.fx, z * (v - K.cy) / K.fy, z);
      out = (R * p_C + t).cast<float>();
    }
  return cloud;
}

CameraIntrinsics parse_intrinsics(const std::string& text, const std::string& what) {
  const std::vector<double> v = parse_number_list(text, what);
  if (v.size() != 4) throw InputError(what, "expected fx,fy,cx,cy");
  CameraIntrinsics K{v[0], v[1], v[2], v[3]};
  if (!K.valid()) throw InputError(what, "intrinsics need finite values and positive fx, fy");
  return K;
}

CameraIntrinsics read_intrinsics_json(const std::string& path) {
  const nlohmann::json j = read_json_file(path);
  CameraIntrinsics K;
  double* slots[4] = {&K.fx, &K.fy, &K.cx, &K.cy};
  const char* keys[4] = {"fx", "fy", "cx", "cy"};
  for (int i = 0; i < 4; ++i) {
    if (!j.is_object() || !j.contains(keys[i]) || !j[keys[i]].is_number())
      throw InputError(path, std::string("camera intrinsics need a number '") + keys[i] + "'");
    *slots[i] = j[keys[i]].get<double>();
  }
  if (!K.valid()) throw InputError(path, "intrinsics need finite values and positive fx, fy");
  return K;
}

}  // namespace gengrasp
