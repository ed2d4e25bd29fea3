#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../../expect_error.h"
#include "core/common/error.h"
#include "../gate_test_util.h"
#include "hardware/gate/audit_log.h"

using gengrasp::hardware::AuditLog;

TEST(AuditLog, AppendsOneJsonLinePerEvent) {
  const gengrasp::hardware::test::TempDir dir;
  const std::string path = dir / "audit.jsonl";
  AuditLog log(path);
  log.append("approval", {{"who", "alice"}, {"rank", 1}});
  log.append("refusal", {{"why", "stale view"}});
  std::ifstream in(path);
  std::string line;
  std::vector<nlohmann::json> records;
  while (std::getline(in, line)) records.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0]["event"], "approval");
  EXPECT_EQ(records[0]["who"], "alice");
  EXPECT_EQ(records[1]["why"], "stale view");
  EXPECT_EQ(records[1]["time"].get<std::string>().size(), 24u);
}

TEST(AuditLog, UnwritablePathIsAnInputError) {
  AuditLog log("/nonexistent/dir/audit.jsonl");
  EXPECT_THROW_MESSAGE(log.append("x", nlohmann::json::object()), gengrasp::InputError, "cannot open audit log");
}
