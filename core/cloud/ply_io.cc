#include "core/cloud/ply_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace gengrasp {
namespace {

enum class PlyFormat { kAscii, kLittle, kBig };

struct PlyType {
  char kind = 'F';  // F float, U unsigned, I signed
  int size = 4;
};

struct PlyProperty {
  std::string name;
  PlyType type;
  bool list = false;
  PlyType count_type;  // lists only
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> props;
};

PlyType parse_type(const std::string& t, const std::string& name) {
  static const struct { const char* n; char kind; int size; } kTypes[] = {
      {"char", 'I', 1},   {"int8", 'I', 1},   {"uchar", 'U', 1},   {"uint8", 'U', 1},
      {"short", 'I', 2},  {"int16", 'I', 2},  {"ushort", 'U', 2},  {"uint16", 'U', 2},
      {"int", 'I', 4},    {"int32", 'I', 4},  {"uint", 'U', 4},    {"uint32", 'U', 4},
      {"float", 'F', 4},  {"float32", 'F', 4}, {"double", 'F', 8}, {"float64", 'F', 8}};
  for (const auto& k : kTypes)
    if (t == k.n) return PlyType{k.kind, k.size};
  throw InputError(name, "unknown PLY property type '" + t + "'");
}

// Reads values from the body, in ASCII or binary of either byte order.
class PlyReader {
 public:
  PlyReader(const std::string& bytes, std::size_t pos, PlyFormat format, const std::string& name)
      : bytes_(bytes), pos_(pos), format_(format), name_(name) {}

  std::size_t remaining() const { return bytes_.size() - pos_; }

  double read(const PlyType& t, const char* what) {
    return format_ == PlyFormat::kAscii ? read_ascii(what) : read_binary(t, what);
  }

  void skip(const PlyType& t, std::uint64_t n, const char* what) {
    if (format_ == PlyFormat::kAscii) {
      for (std::uint64_t i = 0; i < n; ++i) read_ascii(what);
      return;
    }
    const std::uint64_t bytes = n * static_cast<std::uint64_t>(t.size);
    if (bytes > remaining()) truncated(what);
    pos_ += static_cast<std::size_t>(bytes);
  }

 private:
  [[noreturn]] void truncated(const char* what) const {
    throw InputError(name_, std::string("PLY data ends inside the ") + what + " element (truncated)");
  }

  double read_ascii(const char* what) {
    while (pos_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
    if (pos_ >= bytes_.size()) truncated(what);
    const std::size_t start = pos_;
    while (pos_ < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
    char buf[96];
    const std::size_t len = std::min(pos_ - start, sizeof buf - 1);
    std::memcpy(buf, bytes_.data() + start, len);
    buf[len] = '\0';
    char* stop = nullptr;
    const double v = std::strtod(buf, &stop);
    if (stop == buf || *stop != '\0')
      throw InputError(name_, std::string("PLY ") + what + " value '" + buf + "' is not a number");
    return v;
  }

  double read_binary(const PlyType& t, const char* what) {
    if (static_cast<std::size_t>(t.size) > remaining()) truncated(what);
    std::uint8_t b[8];
    std::memcpy(b, bytes_.data() + pos_, t.size);
    pos_ += t.size;
    if (format_ == PlyFormat::kBig) std::reverse(b, b + t.size);  // host is little-endian
    switch (t.kind) {
      case 'F':
        if (t.size == 4) { float v; std::memcpy(&v, b, 4); return v; }
        { double v; std::memcpy(&v, b, 8); return v; }
      case 'U':
        if (t.size == 1) return b[0];
        if (t.size == 2) { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
        { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
      default:
        if (t.size == 1) return static_cast<std::int8_t>(b[0]);
        if (t.size == 2) { std::int16_t v; std::memcpy(&v, b, 2); return v; }
        { std::int32_t v; std::memcpy(&v, b, 4); return v; }
    }
  }

  const std::string& bytes_;
  std::size_t pos_;
  PlyFormat format_;
  const std::string& name_;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
  std::size_t body = 0;
};

PlyHeader parse_header(const std::string& bytes, const std::string& name) {
  if (bytes.compare(0, 3, "ply") != 0 || bytes.size() < 4 || (bytes[3] != '\n' && bytes[3] != '\r'))
    throw InputError(name, "not a PLY file (no 'ply' magic line)");
  PlyHeader h;
  bool have_format = false;
  std::size_t pos = 0;
  while (true) {
    const std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) throw InputError(name, "PLY header has no end_header line");
    std::istringstream line(bytes.substr(pos, eol - pos));
    pos = eol + 1;
    std::string key;
    if (!(line >> key) || key == "ply" || key == "comment" || key == "obj_info") continue;
    if (key == "end_header") break;
    if (key == "format") {
      std::string f;
      line >> f;
      if (f == "ascii") h.format = PlyFormat::kAscii;
      else if (f == "binary_little_endian") h.format = PlyFormat::kLittle;
      else if (f == "binary_big_endian") h.format = PlyFormat::kBig;
      else throw InputError(name, "unknown PLY format '" + f + "'");
      have_format = true;
    } else if (key == "element") {
      PlyElement e;
      std::string count;
      if (!(line >> e.name >> count) || count.empty() ||
          count.find_first_not_of("0123456789") != std::string::npos)
        throw InputError(name, "malformed PLY element line");
      e.count = std::strtoull(count.c_str(), nullptr, 10);
      h.elements.push_back(e);
    } else if (key == "property") {
      if (h.elements.empty()) throw InputError(name, "PLY property before any element");
      PlyProperty p;
      std::string t;
      line >> t;
      if (t == "list") {
        std::string ct, it;
        line >> ct >> it >> p.name;
        p.list = true;
        p.count_type = parse_type(ct, name);
        p.type = parse_type(it, name);
        if (p.count_type.kind == 'F') throw InputError(name, "PLY list count must be an integer");
      } else {
        p.type = parse_type(t, name);
        line >> p.name;
      }
      if (p.name.empty()) throw InputError(name, "PLY property without a name");
      h.elements.back().props.push_back(p);
    } else {
      throw InputError(name, "unknown PLY header keyword '" + key + "'");
    }
  }
  if (!have_format) throw InputError(name, "PLY header has no format line");
  h.body = pos;
  return h;
}

void skip_element(PlyReader& in, const PlyElement& e, const std::string& name) {
  for (std::uint64_t i = 0; i < e.count; ++i)
    for (const PlyProperty& p : e.props) {
      if (!p.list) {
        in.skip(p.type, 1, e.name.c_str());
        continue;
      }
      const double n = in.read(p.count_type, e.name.c_str());
      if (!(n >= 0) || n > 1e9) throw InputError(name, "bad list length in PLY element " + e.name);
      in.skip(p.type, static_cast<std::uint64_t>(n), e.name.c_str());
    }
}

// Slots of the vertex properties read: position, normal, colour (as MeshLab and PCL write it).
constexpr int kSlots = 9;
int slot_of(const std::string& prop) {
  static const char* kNames[kSlots] = {"x", "y", "z", "nx", "ny", "nz", "red", "green", "blue"};
  for (int k = 0; k < kSlots; ++k)
    if (prop == kNames[k]) return k;
  if (prop == "diffuse_red") return 6;
  if (prop == "diffuse_green") return 7;
  if (prop == "diffuse_blue") return 8;
  return -1;
}

// A colour channel as 0-255: integer types as they are (16-bit ones scaled), floats as 0-1.
std::uint8_t colour_byte(double v, const PlyType& t) {
  if (!std::isfinite(v)) return 0;
  if (t.kind == 'F') v *= 255.0;
  else if (t.size == 2) v /= 257.0;
  return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

}  // namespace

PointCloud parse_ply(const std::string& bytes, const std::string& name) {
  const PlyHeader h = parse_header(bytes, name);
  PlyReader in(bytes, h.body, h.format, name);
  for (const PlyElement& e : h.elements) {
    if (e.name != "vertex") {
      skip_element(in, e, name);
      continue;
    }
    bool found[kSlots] = {};
    PlyType colour_type[3];
    for (const PlyProperty& p : e.props) {
      const int k = slot_of(p.name);
      if (k >= 0 && !p.list) found[k] = true;
      if (k >= 6 && !p.list) colour_type[k - 6] = p.type;
    }
    if (!found[0] || !found[1] || !found[2])
      throw InputError(name, "PLY vertex element lacks scalar x, y and z properties");
    const bool normals = found[3] && found[4] && found[5];
    const bool colours = found[6] && found[7] && found[8];
    // Each vertex takes at least one byte per property: refuse counts the data cannot hold.
    if (e.count > in.remaining() / std::max<std::size_t>(1, e.props.size()) + 1)
      throw InputError(name, "PLY vertex count " + std::to_string(e.count) +
                                 " exceeds what the data can hold (truncated)");
    PointCloud cloud;
    cloud.source = name;
    cloud.points.resize(static_cast<std::size_t>(e.count));
    if (normals) cloud.normals.resize(cloud.points.size());
    if (colours) cloud.colors.resize(cloud.points.size());
    for (std::uint64_t i = 0; i < e.count; ++i) {
      double v[kSlots] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
      for (const PlyProperty& p : e.props) {
        if (p.list) {
          const double n = in.read(p.count_type, "vertex");
          if (!(n >= 0) || n > 1e9) throw InputError(name, "bad list length in a PLY vertex");
          in.skip(p.type, static_cast<std::uint64_t>(n), "vertex");
          continue;
        }
        const int k = slot_of(p.name);
        if (k >= 0) v[k] = in.read(p.type, "vertex");
        else in.skip(p.type, 1, "vertex");
      }
      cloud.points[i] = Eigen::Vector3d(v[0], v[1], v[2]).cast<float>();
      if (normals) cloud.normals[i] = Eigen::Vector3d(v[3], v[4], v[5]).cast<float>();
      if (colours)
        cloud.colors[i] = {colour_byte(v[6], colour_type[0]), colour_byte(v[7], colour_type[1]),
                           colour_byte(v[8], colour_type[2])};
    }
    make_unorganised(cloud);
    return cloud;
  }
  throw InputError(name, "PLY file has no vertex element");
}

PointCloud read_ply(const std::string& path) { return parse_ply(read_file(path), path); }

}  // namespace gengrasp
