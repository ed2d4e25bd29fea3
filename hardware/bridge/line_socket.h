// A TCP connection carrying lines ('\n'-terminated), on plain POSIX sockets,
// every operation bounded by a timeout (poll). No signals: writes use
// MSG_NOSIGNAL, so a peer that went away is an error, not a SIGPIPE.
#pragma once

#include <string>

#include "hardware/bridge/endpoint.h"

namespace gengrasp::hardware {

class LineSocket {
 public:
  LineSocket() = default;
  explicit LineSocket(int fd) : fd_(fd) {}  // takes ownership
  ~LineSocket();
  LineSocket(LineSocket&& other) noexcept;
  LineSocket& operator=(LineSocket&& other) noexcept;
  LineSocket(const LineSocket&) = delete;
  LineSocket& operator=(const LineSocket&) = delete;

  bool is_open() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  void close();

  // Connects within timeout_s; on failure returns a closed socket and sets *error.
  static LineSocket connect_to(const ResolvedAddress& address, double timeout_s, std::string* error);

  // Sends all of `data` within timeout_s; false (and *error) otherwise.
  bool send_all(const std::string& data, double timeout_s, std::string* error);

  enum class Read { kLine, kTimeout, kClosed, kTooLong, kError };
  // Reads the next line (without its '\n'; a trailing '\r' is dropped) within
  // timeout_s. Bytes after the line stay buffered for the next call.
  Read read_line(std::string* line, double timeout_s, std::size_t max_bytes = 1 << 20);

 private:
  int fd_ = -1;
  std::string buffer_;
};

}  // namespace gengrasp::hardware
