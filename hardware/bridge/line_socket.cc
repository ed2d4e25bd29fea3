#include "hardware/bridge/line_socket.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>

namespace gengrasp::hardware {
namespace {

using Clock = std::chrono::steady_clock;

Clock::time_point deadline_after(double seconds) {
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(std::max(0.0, seconds)));
}

int ms_left(Clock::time_point deadline) {
  // Rounded up, so that a timed-out poll is past the deadline.
  const auto us = std::chrono::duration_cast<std::chrono::microseconds>(deadline - Clock::now()).count();
  return static_cast<int>(std::clamp<long long>((us + 999) / 1000, 0, 1 << 30));
}

// poll() for `events` until the deadline: 1 ready, 0 timed out, -1 error.
int wait_for(int fd, short events, Clock::time_point deadline) {
  for (;;) {
    pollfd p{fd, events, 0};
    const int rc = ::poll(&p, 1, ms_left(deadline));
    if (rc < 0 && errno == EINTR) continue;
    if (rc <= 0) return rc;
    return 1;
  }
}

}  // namespace

LineSocket::~LineSocket() { close(); }

LineSocket::LineSocket(LineSocket&& o) noexcept : fd_(o.fd_), buffer_(std::move(o.buffer_)) { o.fd_ = -1; }

LineSocket& LineSocket::operator=(LineSocket&& o) noexcept {
  if (this != &o) {
    close();
    fd_ = o.fd_;
    buffer_ = std::move(o.buffer_);
    o.fd_ = -1;
  }
  return *this;
}

void LineSocket::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

LineSocket LineSocket::connect_to(const ResolvedAddress& a, double timeout_s, std::string* error) {
  const int fd = ::socket(a.addr.ss_family, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    *error = std::string("socket: ") + std::strerror(errno);
    return LineSocket();
  }
  LineSocket s(fd);
  const int flags = ::fcntl(fd, F_GETFL, 0);
  ::fcntl(fd, F_SETFL, flags | O_NONBLOCK);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&a.addr), a.length) != 0) {
    if (errno != EINPROGRESS) {
      *error = std::strerror(errno);
      return LineSocket();
    }
    const int ready = wait_for(fd, POLLOUT, deadline_after(timeout_s));
    if (ready == 0) {
      *error = "no connection within " + std::to_string(timeout_s) + " s";
      return LineSocket();
    }
    int so_error = 0;
    socklen_t len = sizeof so_error;
    ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &so_error, &len);
    if (ready < 0 || so_error != 0) {
      *error = std::strerror(ready < 0 ? errno : so_error);
      return LineSocket();
    }
  }
  return s;
}

bool LineSocket::send_all(const std::string& data, double timeout_s, std::string* error) {
  const auto deadline = deadline_after(timeout_s);
  size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::send(fd_, data.data() + done, data.size() - done, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0) {
      done += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      if (wait_for(fd_, POLLOUT, deadline) > 0) continue;
      *error = "could not send within " + std::to_string(timeout_s) + " s";
      return false;
    }
    *error = std::string("send: ") + std::strerror(errno);
    return false;
  }
  return true;
}

LineSocket::Read LineSocket::read_line(std::string* line, double timeout_s, std::size_t max_bytes) {
  const auto deadline = deadline_after(timeout_s);
  for (;;) {
    const size_t nl = buffer_.find('\n');
    if (nl != std::string::npos) {
      *line = buffer_.substr(0, nl);
      buffer_.erase(0, nl + 1);
      if (!line->empty() && line->back() == '\r') line->pop_back();
      return Read::kLine;
    }
    if (buffer_.size() > max_bytes) return Read::kTooLong;
    const int ready = wait_for(fd_, POLLIN, deadline);
    if (ready == 0) return Read::kTimeout;
    if (ready < 0) return Read::kError;
    char chunk[4096];
    const ssize_t n = ::recv(fd_, chunk, sizeof chunk, MSG_DONTWAIT);
    if (n == 0) return Read::kClosed;
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK) continue;
      return Read::kError;
    }
    buffer_.append(chunk, static_cast<size_t>(n));
  }
}

}  // namespace gengrasp::hardware
