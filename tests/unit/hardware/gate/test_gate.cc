#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <cmath>
#include <functional>
#include <filesystem>
#include <sys/stat.h>
#include <type_traits>

#include "../../expect_error.h"
#include "../gate_test_util.h"
#include "hardware/driver/hand_driver.h"
#include "hardware/gate/approval.h"
#include "hardware/gate/approval_key.h"
#include "hardware/gate/gate.h"

using namespace gengrasp;
using namespace gengrasp::hardware;
using nlohmann::json;

// Only the gate makes tickets, and a ticket cannot be duplicated.
static_assert(!std::is_default_constructible_v<GateTicket>);
static_assert(!std::is_copy_constructible_v<GateTicket>);
static_assert(!std::is_copy_assignable_v<GateTicket>);
static_assert(!std::is_constructible_v<GateTicket, const motion::Grasp&>);
static_assert(!std::is_constructible_v<GateTicket, const json&>);

namespace {

// A folder with a view, a GRASPS.json planned on it (book grasp, rank 1;
// still grasp, rank 2) and the audit log.
struct GateFixture {
  test::TempDir dir;
  std::string view = dir / "view.pcd";
  std::string grasps = dir / "grasps.json";
  std::string approval = dir / "approval.json";
  std::string log = dir / "audit.jsonl";
  std::string key = dir / "approval.key";  // this test's own approval key
  GateFixture() {
    test::write_view(view, "A");
    const HandModel& hand = test::five_finger();
    test::write_grasps(grasps, test::five_finger_urdf(), view, {test::book_grasp(hand), test::still_grasp(hand)}, hand);
  }
  ApprovalRequest request(int rank = 1) const {
    ApprovalRequest r;
    r.grasps_path = grasps;
    r.rank = rank;
    r.view_path = view;
    r.out_path = approval;
    r.operator_name = "alice";
    r.key_path = key;
    r.overwrite = true;
    return r;
  }
  json approve(int rank = 1) const { return approve_grasp(request(rank), AuditLog(log)); }
  GateParams params() const {
    GateParams p;
    p.key_path = key;
    return p;
  }
  GateTicket check() const { return Gate(AuditLog(log), params()).check(approval, view, "sim"); }
  // Signs an edited record as approve would: what a holder of the key could do.
  void resign(json& record) const {
    record["record_hash"] = approval_record_hash(record);
    record["record_mac"] = approval_record_mac(record, load_approval_key(key, false));
  }
  // The reason the gate gives when it refuses (fails the test when it does not).
  std::string refusal() const {
    try {
      check();
    } catch (const GateRefusal& e) {
      return e.reason();
    }
    ADD_FAILURE() << "the gate let " << approval << " through";
    return "";
  }
};

// Rewrites the GRASPS.json with candidate 1 changed by `edit`.
template <class Edit>
void edit_grasps(const std::string& path, Edit edit) {
  json g = json::parse(test::read_text(path));
  edit(g["candidates"][0]);
  test::write_text(path, g.dump(2));
}

}  // namespace

TEST(Approval, RecordBindsGraspViewOperatorAndTime) {
  GateFixture f;
  const json r = f.approve();
  EXPECT_EQ(r["format"], "gengrasp-approval");
  EXPECT_EQ(r["version"], 2);
  EXPECT_EQ(r["rank"], 1);
  EXPECT_EQ(r["operator"], "alice");
  EXPECT_EQ(r["approved_at"].get<std::string>().size(), 24u);
  EXPECT_EQ(r["view"]["hash"], file_hash(f.view));
  EXPECT_EQ(r["grasps"]["hash"], file_hash(f.grasps));
  EXPECT_EQ(r["grasp_hash"], content_hash(r["grasp"].dump()));
  EXPECT_EQ(r["hand"]["name"], "five_finger");
  EXPECT_FALSE(r.contains("controller"));  // bound to no controller unless approve --controller
  EXPECT_EQ(r["record_hash"], approval_record_hash(r));
  EXPECT_EQ(r["record_mac"], approval_record_mac(r, load_approval_key(f.key, false)));
  EXPECT_EQ(r["record_mac"].get<std::string>().size(), 64u);
  EXPECT_EQ(json::parse(test::read_text(f.approval)), r);
  const auto lines = test::read_jsonl(f.log);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0]["event"], "approval");
  EXPECT_EQ(lines[0]["operator"], "alice");
  EXPECT_EQ(lines[0]["record_hash"], r["record_hash"]);
}

TEST(Approval, ApprovedGraspPassesTheGate) {
  GateFixture f;
  f.approve();
  const GateTicket t = f.check();
  EXPECT_TRUE(t.valid());
  EXPECT_TRUE(t.safety().ok);
  EXPECT_EQ(t.grasp().wrist_path.size(), 2u);
  EXPECT_EQ(t.hand().name(), "five_finger");
  EXPECT_EQ(test::count_events(f.log, "refusal"), 0);
}

TEST(Approval, ApproveRefusesWhatCannotBeApproved) {
  GateFixture f;
  // A view other than the one planned on.
  test::write_view(f.dir / "other.pcd", "B");
  ApprovalRequest r = f.request();
  r.view_path = f.dir / "other.pcd";
  EXPECT_THROW_MESSAGE(approve_grasp(r, AuditLog(f.log)), GateRefusal, "refused (stale_view)");
  EXPECT_EQ(test::count_events(f.log, "refusal", "stale_view"), 1);
  // A rank the file does not hold, no operator, a missing file.
  EXPECT_THROW_MESSAGE(approve_grasp(f.request(7), AuditLog(f.log)), InputError, "rank 7");
  r = f.request();
  r.operator_name = "";
  EXPECT_THROW_MESSAGE(approve_grasp(r, AuditLog(f.log)), GateRefusal, "no operator named");
  r = f.request();
  r.grasps_path = f.dir / "missing.json";
  EXPECT_THROW_MESSAGE(approve_grasp(r, AuditLog(f.log)), InputError, "missing.json");
  EXPECT_EQ(test::count_events(f.log, "refusal", "bad_input"), 3);
  // An unsafe motion is refused already at approval.
  r = f.request();
  r.timing.close_time = 0.1;
    r.timing.joint_speed_fraction = 10.0;  // not stretched to the limits
  EXPECT_THROW_MESSAGE(approve_grasp(r, AuditLog(f.log)), GateRefusal, "refused (velocity_limit)");
  EXPECT_EQ(test::count_events(f.log, "refusal", "velocity_limit"), 1);
  EXPECT_FALSE(std::filesystem::exists(f.approval));
  EXPECT_EQ(test::count_events(f.log, "approval"), 0);
}

TEST(Gate, UnapprovedGraspIsRefused) {
  GateFixture f;
  // No approval at all.
  EXPECT_EQ(f.refusal(), "bad_record");
  f.approve();
  // The approved candidate changed in GRASPS.json after the approval.
  edit_grasps(f.grasps, [](json& c) { c["trajectory"][1]["joints"]["index_mcp"] = 0.6; });
  EXPECT_EQ(f.refusal(), "unapproved");
  // GRASPS.json gone.
  std::filesystem::remove(f.grasps);
  EXPECT_EQ(f.refusal(), "unapproved");
  EXPECT_EQ(test::count_events(f.log, "refusal", "unapproved"), 2);
  EXPECT_EQ(test::count_events(f.log, "refusal", "bad_record"), 1);
}

TEST(Gate, EveryHandEditedFieldIsRefused) {
  GateFixture f;
  const json record = f.approve();
  const json flat = record.flatten();
  int edits = 0;
  for (const auto& [pointer, value] : flat.items()) {
    json changed = flat;
    if (value.is_number())
      changed[pointer] = value.get<double>() + 1.0;
    else if (value.is_string())
      changed[pointer] = value.get<std::string>() + "x";
    else if (value.is_boolean())
      changed[pointer] = !value.get<bool>();
    else
      changed[pointer] = 1;
    test::write_text(f.approval, changed.unflatten().dump(2));
    const std::string reason = f.refusal();
    const bool expected =
        reason == "tampered" || ((pointer == "/format" || pointer == "/version") && reason == "unknown_version");
    EXPECT_TRUE(expected) << pointer << " edited: " << reason;
    ++edits;
  }
  // A field removed or added.
  json removed = record;
  removed.erase("operator");
  test::write_text(f.approval, removed.dump());
  EXPECT_EQ(f.refusal(), "tampered");
  json added = record;
  added["note"] = "approved twice";
  test::write_text(f.approval, added.dump());
  EXPECT_EQ(f.refusal(), "tampered");
  EXPECT_GT(edits, 50);
  EXPECT_EQ(test::count_events(f.log, "refusal"), edits + 2);
}

TEST(Gate, TruncatedOrOtherVersionApprovalIsRefusedNamingTheFile) {
  GateFixture f;
  f.approve();
  const std::string text = test::read_text(f.approval);
  test::write_text(f.approval, text.substr(0, text.size() / 2));
  try {
    f.check();
    FAIL();
  } catch (const GateRefusal& e) {
    EXPECT_EQ(e.reason(), "bad_record");
    EXPECT_NE(std::string(e.what()).find(f.approval), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  json v2 = json::parse(text);
  v2["version"] = 3;
  f.resign(v2);
  test::write_text(f.approval, v2.dump(2));
  try {
    f.check();
    FAIL();
  } catch (const GateRefusal& e) {
    EXPECT_EQ(e.reason(), "unknown_version");
    EXPECT_NE(std::string(e.what()).find("version 3"), std::string::npos) << e.what();
  }
  test::write_text(f.approval, "");
  EXPECT_EQ(f.refusal(), "bad_record");
  EXPECT_EQ(test::count_events(f.log, "refusal"), 3);
}

TEST(Gate, ApprovalForAnotherViewIsStale) {
  GateFixture f;
  f.approve();
  test::write_view(f.dir / "later.pcd", "B");
  try {
    Gate(AuditLog(f.log), f.params()).check(f.approval, f.dir / "later.pcd", "sim");
    FAIL();
  } catch (const GateRefusal& e) {
    EXPECT_EQ(e.reason(), "stale_view");
    EXPECT_NE(std::string(e.what()).find("stale"), std::string::npos) << e.what();
  }
  // The approved view itself, changed in place.
  test::write_view(f.view, "A, one point moved");
  EXPECT_EQ(f.refusal(), "stale_view");
  EXPECT_EQ(test::count_events(f.log, "refusal", "stale_view"), 2);
}

TEST(Gate, JointLimitAndVelocityLimitAreRefusedAtExecution) {
  const HandModel& hand = test::five_finger();
  {
    // Approved (by a test-only request that skips the approval's own checks)
    // with a squeeze past the joint's upper limit.
    GateFixture f;
    test::TestGrasp g = test::book_grasp(hand);
    g.squeeze[hand.dof_index("middle_pip")] = hand.upper_limits()[hand.dof_index("middle_pip")] + 0.1;
    test::write_grasps(f.grasps, test::five_finger_urdf(), f.view, {g}, hand);
    ApprovalRequest r = f.request();
    EXPECT_THROW_MESSAGE(approve_grasp(r, AuditLog(f.log)), GateRefusal, "refused (joint_limit)");  // the approval refuses it too
    r.check_safety = false;
    approve_grasp(r, AuditLog(f.log));
    EXPECT_EQ(f.refusal(), "joint_limit");
    EXPECT_EQ(test::count_events(f.log, "refusal", "joint_limit"), 2);
  }
  {
    // Timed too fast: the close would need 15 rad/s.
    GateFixture f;
    ApprovalRequest r = f.request();
    r.timing.close_time = 0.1;
    r.timing.joint_speed_fraction = 10.0;  // not stretched to the limits
    r.check_safety = false;
    approve_grasp(r, AuditLog(f.log));
    try {
      f.check();
      FAIL();
    } catch (const GateRefusal& e) {
      EXPECT_EQ(e.reason(), "velocity_limit");
      EXPECT_NE(std::string(e.what()).find("index_mcp"), std::string::npos) << e.what();
    }
    EXPECT_EQ(test::count_events(f.log, "refusal", "velocity_limit"), 1);
  }
  {
    // A reach that starts below the table top.
    GateFixture f;
    test::TestGrasp g = test::book_grasp(hand);
    g.X_pre.translation().z() = -0.01;
    test::write_grasps(f.grasps, test::five_finger_urdf(), f.view, {g}, hand);
    ApprovalRequest r = f.request();
    r.check_safety = false;
    approve_grasp(r, AuditLog(f.log));
    EXPECT_EQ(f.refusal(), "table_collision");
  }
}

TEST(Gate, ChangedHandIsRefused) {
  GateFixture f;
  test::write_text(f.dir / "hand.urdf", test::read_text(test::five_finger_urdf()));
  const HandModel& hand = test::five_finger();
  test::write_grasps(f.grasps, f.dir / "hand.urdf", f.view, {test::book_grasp(hand)}, hand);
  f.approve();
  test::write_text(f.dir / "hand.urdf", test::read_text(test::five_finger_urdf()) + "\n<!-- edited -->\n");
  EXPECT_EQ(f.refusal(), "hand_changed");
}

TEST(Gate, TicketIsUsedOnce) {
  struct NullDriver : HandDriver {
    int runs = 0;
    std::string name() const override { return "null"; }
    json run(const GateTicket& t) override {
      ++runs;
      return {{"points", t.motion().points.size()}};
    }
  };
  GateFixture f;
  f.approve();
  GateTicket t = f.check();
  NullDriver d;
  const json result = d.execute(std::move(t));
  EXPECT_GT(result["points"].get<int>(), 10);
  EXPECT_FALSE(t.valid());  // NOLINT(bugprone-use-after-move): the point of the test
  EXPECT_THROW_MESSAGE(d.execute(std::move(t)), std::logic_error, "the ticket was already used");
  EXPECT_EQ(d.runs, 1);
  EXPECT_EQ(test::count_events(f.log, "execution_started"), 1);
  EXPECT_EQ(test::count_events(f.log, "execution"), 1);
}

TEST(Gate, RefusalStandsWhenTheLogCannotBeWritten) {
  GateFixture f;
  f.approve();
  test::write_view(f.view, "changed");
  try {
    Gate(AuditLog(f.dir / "no/such/folder/audit.jsonl"), f.params()).check(f.approval, f.view, "sim");
    FAIL() << "the gate let a stale approval through";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("refused (stale_view)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("could not be logged"), std::string::npos) << e.what();
  }
}

TEST(Approval, MalformedGraspsFileIsAnInputErrorNamingIt) {
  GateFixture f;
  for (const auto& edit : std::vector<std::function<void(json&)>>{
           [](json& c) { c["trajectory"][0]["label"] = 3; },
           [](json& c) { c["trajectory"][1].erase("label"); },
           [](json& c) { c["trajectory"][2]["joints"]["index_mcp"] = "half"; },
           [](json& c) { c["trajectory"][1]["joints"].erase("thumb_mcp"); },
           [](json& c) { c["trajectory"][1]["joints"]["wrist_roll"] = 0.1; },
           [](json& c) { c["trajectory"][2]["wrist"]["p"][0] = 0.5; }}) {
    GateFixture g;
    edit_grasps(g.grasps, edit);
    try {
      g.approve();
      ADD_FAILURE() << "approved a malformed grasp";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(g.grasps), std::string::npos) << e.what();
    }
    EXPECT_EQ(test::count_events(g.log, "refusal", "bad_input"), 1);
  }
  test::write_text(f.grasps, "{\"format\": \"gengrasp-grasps\", \"version\": \"1\"}");
  EXPECT_THROW_MESSAGE(f.approve(), InputError, "version");
}

// A view whose table is not the world's z = 0 (a camera-frame scan): GRASPS.json's fitted
// plane is the table the approval and the gate check, and the record keeps it.
TEST(Gate, TheViewsTableIsTheTableChecked) {
  auto with_table = [](const std::string& path, const json& table) {
    json g = json::parse(test::read_text(path));
    g["table"] = table;
    test::write_text(path, g.dump(2));
  };
  {
    // The book grasp runs at z = 0.07 with its fingers below: a table at z = 0.06 refuses it.
    GateFixture f;
    with_table(f.grasps, {{"found", true}, {"plane", {0.0, 0.0, 1.0, -0.06}}});
    try {
      f.approve();
      FAIL() << "approved a grasp through the view's table";
    } catch (const GateRefusal& e) {
      EXPECT_EQ(e.reason(), "table_collision");
      EXPECT_NE(std::string(e.what()).find("the table plane"), std::string::npos) << e.what();
    }
    // Approved without the checks (tests only), the gate still refuses it.
    ApprovalRequest r = f.request();
    r.check_safety = false;
    const json record = approve_grasp(r, AuditLog(f.log));
    ASSERT_TRUE(record.contains("table"));
    EXPECT_EQ(record["table"]["plane"][3].get<double>(), -0.06);
    EXPECT_EQ(f.refusal(), "table_collision");
  }
  {
    // A table 5 cm below the world's z = 0, tilted 10 degrees: the grasp is well above it.
    GateFixture f;
    const double t = 10.0 * M_PI / 180.0;
    with_table(f.grasps, {{"found", true}, {"plane", {std::sin(t), 0.0, std::cos(t), 0.05}}});
    EXPECT_TRUE(f.approve().contains("table"));
    EXPECT_NO_THROW(f.check());
    // The ticket carries that table to the drivers (the bridge sends it with the poses).
    const GateTicket ticket = f.check();
    ASSERT_TRUE(ticket.safety_table().has_value());
    EXPECT_NEAR((*ticket.safety_table())[3], 0.05, 1e-12);
    // A record without the table (an older program's, or edited and its hash made again) is refused.
    json rec = json::parse(test::read_text(f.approval));
    rec.erase("table");
    f.resign(rec);  // even with the key, a record must name the table GRASPS.json records
    test::write_text(f.approval, rec.dump(2));
    EXPECT_EQ(f.refusal(), "unapproved");
  }
  {
    // No table found: the world's z = 0, as before; a malformed plane is refused naming the file.
    GateFixture f;
    with_table(f.grasps, {{"found", false}});
    EXPECT_FALSE(f.approve().contains("table"));
    with_table(f.grasps, {{"found", true}, {"plane", {0.0, 0.0, 0.0, 1.0}}});
    try {
      f.approve();
      FAIL();
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find("table.plane"), std::string::npos) << e.what();
    }
  }
}

// Issue 19: the forgeries a mutation campaign got through when the record's only check was an
// FNV-1a hash anyone can recompute.
TEST(Approval, ARecordEditedAndRehashedByHandIsRefused) {
  GateFixture f;
  f.approve(1);
  const json good = json::parse(test::read_text(f.approval));
  const std::vector<std::function<void(json&)>> forgeries = {
      [](json& r) { r["rank"] = 2; },                                  // a grasp never approved
      [](json& r) { r["view"]["hash"] = "0123456789abcdef"; },         // a swapped view
      [](json& r) { r["timing"]["reach_speed"] = 0.5; },               // another timing
      [](json& r) { r.erase("plan"); },                                // a block deleted
      [](json& r) { r["operator"] = "mallory"; }};
  for (const auto& forge : forgeries) {
    json r = good;
    forge(r);
    r["record_hash"] = approval_record_hash(r);  // what an editor without the key can do
    test::write_text(f.approval, r.dump(2));
    EXPECT_EQ(f.refusal(), "tampered") << r.dump();
    // ... or with a MAC under another key.
    ApprovalKey other;
    other.bytes.fill(7);
    r["record_mac"] = approval_record_mac(r, other);
    test::write_text(f.approval, r.dump(2));
    EXPECT_EQ(f.refusal(), "tampered");
  }
  json no_mac = good;
  no_mac.erase("record_mac");
  test::write_text(f.approval, no_mac.dump(2));
  EXPECT_EQ(f.refusal(), "tampered");
  test::write_text(f.approval, good.dump(2));
  EXPECT_NO_THROW(f.check());
}

TEST(ApprovalKey, MadeOnFirstUseOwnerOnlyAndNeverByTheGate) {
  GateFixture f;
  // The gate does not make a key: a machine that approved nothing executes nothing.
  GateFixture g;
  g.approve();
  std::filesystem::remove(g.key);
  EXPECT_EQ(g.refusal(), "no_key");
  EXPECT_FALSE(std::filesystem::exists(g.key));

  const json r = f.approve();
  struct stat st {};
  ASSERT_EQ(::stat(f.key.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  EXPECT_EQ(test::read_text(f.key).size(), 65u);  // 64 hex digits and a newline
  const ApprovalKey k1 = load_approval_key(f.key, true), k2 = load_approval_key(f.key, false);
  EXPECT_EQ(k1.bytes, k2.bytes);  // made once, then reused
  EXPECT_EQ(hmac_sha256_hex(k1, "x").size(), 64u);
  EXPECT_NE(hmac_sha256_hex(k1, "x"), hmac_sha256_hex(k1, "y"));

  ::chmod(f.key.c_str(), 0644);
  EXPECT_EQ(f.refusal(), "no_key");  // others can read it: not a secret any more
  try {
    load_approval_key(f.key, false);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("chmod 600"), std::string::npos) << e.what();
  }
  ::chmod(f.key.c_str(), 0600);
  test::write_text(f.key, "not hex\n");
  ::chmod(f.key.c_str(), 0600);
  EXPECT_THROW_MESSAGE(load_approval_key(f.key, false), InputError, f.key);
}

TEST(ApprovalKey, HmacMatchesTheStandardTestVector) {
  ApprovalKey k;
  k.bytes.fill(0x0b);
  // HMAC-SHA-256(0x0b * 32, "Hi There"), computed independently (Python's hmac module).
  EXPECT_EQ(hmac_sha256_hex(k, "Hi There"), "198a607eb44bfbc69903a0f1cf2bbdc5ba0aa3f3d9ae3c1c7a3b1696a0b68cf7");
}

TEST(Approval, AnExistingApprovalIsKeptWithoutForce) {
  GateFixture f;
  f.approve(1);
  const std::string before = test::read_text(f.approval);
  ApprovalRequest r = f.request(2);
  r.overwrite = false;
  try {
    approve_grasp(r, AuditLog(f.log));
    FAIL();
  } catch (const GateRefusal& e) {
    EXPECT_EQ(e.reason(), "exists");
  }
  EXPECT_EQ(test::read_text(f.approval), before);
  r.overwrite = true;
  EXPECT_EQ(approve_grasp(r, AuditLog(f.log))["rank"], 2);
}

TEST(Approval, TheAuditLineIsWrittenBeforeTheRecordIsVisible) {
  GateFixture f;
  // A log that cannot be written: no approval may appear.
  ApprovalRequest r = f.request();
  EXPECT_THROW_MESSAGE(approve_grasp(r, AuditLog(f.dir / "no/such/folder/audit.jsonl")), InputError, "audit.jsonl");
  EXPECT_FALSE(std::filesystem::exists(f.approval));
  // An orphan of a killed save (a process that no longer runs) is cleaned at the next save.
  const std::string orphan = f.approval + ".tmp.999999999";
  test::write_text(orphan, "half");
  f.approve();
  EXPECT_FALSE(std::filesystem::exists(orphan));
  EXPECT_TRUE(std::filesystem::exists(f.approval));
}

TEST(Gate, TheWristStaysInTheWorkspace) {
  GateFixture f;
  edit_grasps(f.grasps, [](json& c) {
    for (auto& p : c["trajectory"]) p["wrist"]["p"][0] = p["wrist"]["p"][0].get<double>() + 10.0;
    c["wrist"]["p"][0] = c["wrist"]["p"][0].get<double>() + 10.0;
  });
  ApprovalRequest r = f.request();
  try {
    approve_grasp(r, AuditLog(f.log));
    FAIL();
  } catch (const GateRefusal& e) {
    EXPECT_EQ(e.reason(), "workspace");
    EXPECT_NE(std::string(e.what()).find("outside the workspace"), std::string::npos) << e.what();
  }
  r.check_safety = false;  // approved unsafe (a test only): the gate refuses it again
  approve_grasp(r, AuditLog(f.log));
  EXPECT_EQ(f.refusal(), "workspace");
}

TEST(Approval, TimingsOutOfTheirRangeAreRefused) {
  for (const auto& [key, value] : std::vector<std::pair<std::string, double>>{
           {"pregrasp_time", 1e9}, {"sample_period", 1e-8}, {"reach_speed", 1e-9}, {"close_time", -1.0}}) {
    json t = timing_to_json(TrajectoryTiming{});
    t[key] = value;
    try {
      timing_from_json(t, "--timing");
      FAIL() << key;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("timing." + key + " must be in"), std::string::npos) << e.what();
    }
  }
}

// Issue 19: the controller an approval is bound to (approve --controller) is a field of the
// record like any other: an edit to it, or its removal, does not verify.
TEST(Approval, ARecordEditedToChangeItsControllerFailsAuthentication) {
  GateFixture f;
  ApprovalRequest req = f.request();
  req.controller = "A";
  const json good = approve_grasp(req, AuditLog(f.log));
  ASSERT_EQ(good["controller"], "A");
  EXPECT_EQ(approved_controller(good), "A");
  EXPECT_NO_THROW(f.check());
  const std::vector<std::function<void(json&)>> forgeries = {
      [](json& r) { r["controller"] = "B"; },  // another controller
      [](json& r) { r.erase("controller"); },  // unbound: any controller
  };
  for (const auto& forge : forgeries) {
    json r = good;
    forge(r);
    test::write_text(f.approval, r.dump(2));
    EXPECT_EQ(f.refusal(), "tampered") << r.dump();
    r["record_hash"] = approval_record_hash(r);  // re-hashed without the key
    test::write_text(f.approval, r.dump(2));
    EXPECT_EQ(f.refusal(), "tampered") << r.dump();
  }
  // Adding a controller to an unbound record does not verify either.
  json unbound = f.approve();
  ASSERT_FALSE(unbound.contains("controller"));
  unbound["controller"] = "A";
  unbound["record_hash"] = approval_record_hash(unbound);
  test::write_text(f.approval, unbound.dump(2));
  EXPECT_EQ(f.refusal(), "tampered");
  // Signed with the key, a controller that is not a string is still a bad record.
  json bad = good;
  bad["controller"] = 42;
  f.resign(bad);
  test::write_text(f.approval, bad.dump(2));
  EXPECT_EQ(f.refusal(), "bad_record");
}

TEST(Approval, AControllerIdMustBePrintableAndBounded) {
  GateFixture f;
  for (const std::string& id : {std::string("lab\nhand"), std::string(257, 'x'), std::string("a\x1b[31m")}) {
    ApprovalRequest req = f.request();
    req.controller = id;
    try {
      approve_grasp(req, AuditLog(f.log));
      ADD_FAILURE() << "approved for controller id " << json(id).dump();
    } catch (const GateRefusal& e) {
      EXPECT_EQ(e.reason(), "bad_input");
      EXPECT_NE(std::string(e.what()).find("--controller"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(controller_id_problem("lab-hand-2 (bench)"), "");
  EXPECT_FALSE(std::filesystem::exists(f.approval));
  EXPECT_EQ(test::count_events(f.log, "refusal", "bad_input"), 3);
}
