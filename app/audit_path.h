// Where `approve` and `execute` write the audit log unless --audit-log says:
// audit.jsonl in the approval file's folder, so an approval and everything
// done with it are logged together.
#pragma once

#include <filesystem>
#include <string>

namespace gengrasp::app {

inline std::string default_audit_log(const std::string& approval_path) {
  const std::filesystem::path dir = std::filesystem::path(approval_path).parent_path();
  return (dir.empty() ? std::filesystem::path("audit.jsonl") : dir / "audit.jsonl").string();
}

}  // namespace gengrasp::app
