// Append-only audit log (JSON lines) of every approval, refusal and execution.
// Each record is one line written with a single O_APPEND write and fsync, so
// concurrent writers never interleave and a crash loses at most the last line.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

namespace gengrasp::hardware {

class AuditLog {
 public:
  explicit AuditLog(std::string path) : path_(std::move(path)) {}
  const std::string& path() const { return path_; }

  // Appends {"time": ISO-8601 UTC, "event": event, ...fields}. Throws
  // InputError naming the log file when it cannot be written.
  void append(const std::string& event, const nlohmann::json& fields) const;

 private:
  std::string path_;
};

// Current time as ISO-8601 UTC with milliseconds, e.g. 2026-12-14T02:20:03.123Z.
std::string utc_timestamp();

}  // namespace gengrasp::hardware
