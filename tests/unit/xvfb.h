// Test helper: an Xvfb server of the test's own, on a free display (found by
// -displayfd), whose screen is also a file (-fbdir, XWD format) that the test
// reads back: a grab of what the X server shows, independent of VTK. It does
// not reset when its last client leaves (-noreset), so tests can follow each other.
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "render/image/image.h"

namespace gengrasp::testing {

inline bool xvfb_installed() { return access("/usr/bin/Xvfb", X_OK) == 0; }

class Xvfb {
 public:
  // Starts Xvfb with one screen of width x height x 24 whose framebuffer is `fb_dir`/Xvfb_screen0.
  Xvfb(const std::filesystem::path& fb_dir, int width = 800, int height = 600) : fb_dir_(fb_dir) {
    std::filesystem::create_directories(fb_dir);
    int fds[2];
    if (pipe(fds) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      close(fds[0]);
      const std::string fd = std::to_string(fds[1]);
      const std::string screen = std::to_string(width) + "x" + std::to_string(height) + "x24";
      if (!freopen("/dev/null", "w", stdout) || !freopen("/dev/null", "w", stderr)) _exit(126);
      execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", screen.c_str(), "-fbdir",
             fb_dir.c_str(), "-nolisten", "tcp", "-noreset", static_cast<char*>(nullptr));
      _exit(127);
    }
    close(fds[1]);
    // The number and its newline may come in separate writes; keep the pipe open
    // (the server dies when it cannot write).
    fd_ = fds[0];
    std::string number;
    char c = 0;
    while (pid_ > 0 && read(fd_, &c, 1) == 1 && c != '\n') number += c;
    if (!number.empty() && c == '\n') display_ = ":" + number;
  }
  ~Xvfb() {
    if (fd_ >= 0) close(fd_);
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
  }
  Xvfb(const Xvfb&) = delete;
  Xvfb& operator=(const Xvfb&) = delete;

  const std::string& display() const { return display_; }  // ":N", empty when it did not start

  // The region (x, y, w, h) of the screen as the X server holds it, or an
  // empty image when the framebuffer file cannot be read.
  render::Image read_screen(int x0, int y0, int w, int h) const {
    std::ifstream in(fb_dir_ / "Xvfb_screen0", std::ios::binary);
    const std::vector<unsigned char> f((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto u32 = [&f](std::size_t i) {  // XWD headers are big-endian CARD32s
      return (std::uint32_t(f[4 * i]) << 24) | (std::uint32_t(f[4 * i + 1]) << 16) | (std::uint32_t(f[4 * i + 2]) << 8) |
             std::uint32_t(f[4 * i + 3]);
    };
    if (f.size() < 100) return {};
    const std::uint32_t header = u32(0), width = u32(4), height = u32(5), byte_order = u32(7), bpp = u32(11),
                        stride = u32(12), red = u32(14), green = u32(15), blue = u32(16), ncolors = u32(19);
    const std::size_t data = header + 12u * ncolors;  // XWDColor entries are 12 bytes
    if (bpp != 32 || x0 < 0 || y0 < 0 || x0 + w > static_cast<int>(width) || y0 + h > static_cast<int>(height) ||
        data + std::size_t(stride) * height > f.size())
      return {};
    auto channel = [](std::uint32_t v, std::uint32_t mask) {
      int shift = 0;
      while (mask && !(mask & 1u)) mask >>= 1, ++shift;
      return static_cast<std::uint8_t>((v >> shift) & 0xffu);
    };
    render::Image out(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const unsigned char* p = &f[data + std::size_t(y0 + y) * stride + std::size_t(x0 + x) * 4];
        const std::uint32_t v = byte_order == 0 ? (std::uint32_t(p[3]) << 24) | (std::uint32_t(p[2]) << 16) |
                                                      (std::uint32_t(p[1]) << 8) | p[0]
                                                : (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) |
                                                      (std::uint32_t(p[2]) << 8) | p[3];
        std::uint8_t* o = out.pixel(x, y);
        o[0] = channel(v, red);
        o[1] = channel(v, green);
        o[2] = channel(v, blue);
        o[3] = 255;
      }
    return out;
  }

 private:
  std::filesystem::path fb_dir_;
  pid_t pid_ = -1;
  int fd_ = -1;
  std::string display_;
};

}  // namespace gengrasp::testing
