// Wall-clock time of a step, for the timings commands and reports print (never for a result).
#pragma once

#include <chrono>

namespace gengrasp {

using SteadyClock = std::chrono::steady_clock;

// Seconds from `t0` to now.
inline double seconds_since(SteadyClock::time_point t0) {
  return std::chrono::duration<double>(SteadyClock::now() - t0).count();
}

// Seconds since construction (seconds()) or since the last lap (lap()).
class Stopwatch {
 public:
  double seconds() const { return seconds_since(t0_); }
  double lap() {
    const SteadyClock::time_point now = SteadyClock::now();
    const double s = std::chrono::duration<double>(now - t0_).count();
    t0_ = now;
    return s;
  }

 private:
  SteadyClock::time_point t0_ = SteadyClock::now();
};

}  // namespace gengrasp
