#include "algorithms/formation_algorithm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "algorithm_fixture.h"
#include "algorithms/formation_slots.h"
#include "kb/record.h"
#include "recording_platform.h"

namespace flotilla::algorithms {
namespace {

using testing::BadArgsCase;
using testing::make;
using testing::put_location;
using testing::RecordingPlatform;

const Eigen::Vector2d kVip(0.0, 0.0);
const Eigen::Vector2d kPhotographer(20.0, 0.0);

AlgorithmArgs formation_args(const std::string& protectors = "p0,p1,p2") {
  return {{"vip", "vip"}, {"photographer", "cam"}, {"protectors", protectors}};
}

// One protector: its algorithm, platform and KB-facing id.
struct Protector {
  std::string id;
  RecordingPlatform platform;
  std::unique_ptr<Algorithm> algorithm;
};

// Runs one tick of @p p against @p kb at @p now_s and returns its target (x, y).
Eigen::Vector2d tick(kb::KnowledgeBase& kb, Protector& p, double now_s = 0.0) {
  put_location(kb, p.id, p.platform.pose().position.head<2>());
  AlgorithmContext ctx{kb, p.platform, p.id, now_s};
  p.algorithm->execute(ctx);
  EXPECT_TRUE(p.platform.target().has_value());
  return p.platform.target().value_or(Eigen::Vector3d::Zero()).head<2>();
}

// Publishes agent.ID.heading and .speed as its daemon would (velocity over ground @p v, m/s).
void put_velocity(kb::KnowledgeBase& kb, const std::string& id, const Eigen::Vector2d& v) {
  ASSERT_TRUE(kb.set("agent." + id + ".heading", kb::Value(std::atan2(v.y(), v.x()))).ok());
  ASSERT_TRUE(kb.set("agent." + id + ".speed", kb::Value(v.norm())).ok());
}

int64_t slot_of(const kb::KnowledgeBase& kb, const std::string& id) {
  return kb.get_int("agent." + id + ".slot").value_or(-99);
}

class FormationBadArgs : public ::testing::TestWithParam<BadArgsCase> {};

// Tests that the formation factory entries refuse a bad argument and name it.
TEST_P(FormationBadArgs, RefusesNamingTheArgument) {
  testing::expect_refused_naming_the_argument(GetParam());
}

AlgorithmArgs with(AlgorithmArgs args, const std::string& key, const std::string& value) {
  args[key] = value;
  return args;
}

AlgorithmArgs without(AlgorithmArgs args, const std::string& key) {
  args.erase(key);
  return args;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, FormationBadArgs,
    ::testing::Values(BadArgsCase{"line", with(formation_args(), "colour", "red"), "colour"},
                      BadArgsCase{"line", without(formation_args(), "vip"), "vip"},
                      BadArgsCase{"arc", without(formation_args(), "photographer"), "photographer"},
                      BadArgsCase{"onion", without(formation_args(), "protectors"), "protectors"},
                      BadArgsCase{"line", with(formation_args(), "buffer", "-2"), "buffer"},
                      BadArgsCase{"line", with(formation_args(), "distance", "1"), "distance"},
                      BadArgsCase{"line", with(formation_args(), "assign", "greedy"), "assign"},
                      BadArgsCase{"line", with(formation_args(), "predict_s", "-1"), "predict_s"},
                      BadArgsCase{"line", with(formation_args(), "detect_range", "0"), "detect_range"},
                      BadArgsCase{"line", with(formation_args(), "tolerance", "x"), "tolerance"},
                      BadArgsCase{"line", with(formation_args(), "detect_from", "any"), "detect_from"},
                      BadArgsCase{"line", with(formation_args(), "idle", "wander"), "idle"},
                      BadArgsCase{"line", with(formation_args(), "turn_radius", "-1"), "turn_radius"},
                      BadArgsCase{"line", with(formation_args(), "keep_speed", "yes"), "keep_speed"},
                      BadArgsCase{"line", with(formation_args(), "follow", "yes"), "follow"},
                      BadArgsCase{"line", with(formation_args(), "follow_lead_s", "-1"), "follow_lead_s"},
                      BadArgsCase{"line", with(formation_args(), "turn_stop", "2"), "turn_stop"},
                      BadArgsCase{"line", with(formation_args(), "settle_vip", "maybe"), "settle_vip"},
                      BadArgsCase{"line", with(formation_args(), "settle_mates", "1.2"), "settle_mates"},
                      BadArgsCase{"line", with(formation_args(), "settle_mates", "0"), "settle_mates"},
                      BadArgsCase{"line", with(formation_args(), "vip_clearance", "-1"), "vip_clearance"},
                      BadArgsCase{"line", with(formation_args(), "ring_radius", "0"), "ring_radius"},
                      BadArgsCase{"line", with(formation_args(), "hold_standoff", "-1"), "hold_standoff"},
                      BadArgsCase{"line", with(formation_args(), "hold_drift", "-1"), "hold_drift"},
                      BadArgsCase{"line", with(formation_args(), "avoid_horizon_s", "0"), "avoid_horizon_s"},
                      BadArgsCase{"line", with(formation_args(), "vip_horizon_s", "61"), "vip_horizon_s"},
                      BadArgsCase{"line", with(formation_args(), "hysteresis", "-1"), "hysteresis"},
                      BadArgsCase{"line", formation_args("p0,p1,p0"), "protectors"},
                      BadArgsCase{"line", formation_args("p0,vip"), "protectors"},
                      BadArgsCase{"line", with(formation_args(), "photographer", "vip"), "photographer"}));

// Tests the message of a word argument (read_choice): the value and every allowed word, in order.
TEST(FormationAlgorithm, WordArgumentsNameTheirChoices) {
  std::unique_ptr<Algorithm> a;
  Status s = FormationAlgorithm::make_line(with(formation_args(), "assign", "greedy"), a);
  EXPECT_EQ(s.message(), "assign: \"greedy\" must be static or dynamic");
  s = FormationAlgorithm::make_line(with(formation_args(), "follow", "yes"), a);
  EXPECT_EQ(s.message(), "follow: \"yes\" must be none, photographer or all");
  ASSERT_TRUE(FormationAlgorithm::make_line(with(formation_args(), "idle", "hold"), a).ok());
}

// Tests that check_member() names the protectors argument for an agent not in the list.
TEST(FormationAlgorithm, CheckMemberRefusesOutsider) {
  std::unique_ptr<Algorithm> a;
  ASSERT_TRUE(FormationAlgorithm::make_line(formation_args(), a).ok());
  auto& formation = static_cast<FormationAlgorithm&>(*a);
  EXPECT_TRUE(formation.check_member("p1").ok());
  Status s = formation.check_member("p9");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("protectors"), std::string::npos);
}

// Tests that an agent not in the protectors list holds where it is and reports why.
TEST(FormationAlgorithm, OutsiderHoldsAndReports) {
  kb::KnowledgeBase kb(kb::writer_id_for("p9"));
  put_location(kb, "vip", kVip);
  put_location(kb, "cam", kPhotographer);
  Protector p{"p9", RecordingPlatform({3.0, 4.0, 0.0}), make("line", formation_args())};
  const Eigen::Vector2d target = tick(kb, p);
  EXPECT_EQ(target, Eigen::Vector2d(3.0, 4.0));
  EXPECT_EQ(slot_of(kb, "p9"), -1);
  auto error = kb.get("agent.p9.algorithm.error");
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(std::get<std::string>(*error).find("protectors"), std::string::npos);
}

// Tests that a static line sends each protector to the slot compute_slots() gives for its list index.
TEST(FormationAlgorithm, StaticLineSendsEachProtectorToItsSlot) {
  kb::KnowledgeBase kb(kb::writer_id_for("p0"));
  put_location(kb, "vip", kVip);
  put_location(kb, "cam", kPhotographer);
  const std::vector<std::string> ids = {"p0", "p1", "p2"};
  auto slots = compute_slots(FormationKind::kLine, {}, kVip, kPhotographer, ids.size());
  ASSERT_TRUE(slots.ok());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    Protector p{ids[i], RecordingPlatform({-5.0, 3.0 * static_cast<double>(i), 0.0}),
                make("line", with(formation_args(), "clearance", "0"))};
    const Eigen::Vector2d target = tick(kb, p);
    EXPECT_LT((target - slots.value()[i]).norm(), 1e-9) << ids[i];
    EXPECT_EQ(slot_of(kb, ids[i]), static_cast<int64_t>(i));
    EXPECT_EQ(kb.get_int("agent." + ids[i] + ".protecting"), 1);
  }
}

// Tests that dynamic assignment swaps two protectors relative to static when that saves travel.
TEST(FormationAlgorithm, DynamicAssignmentSwapsWhenShorter) {
  auto slots = compute_slots(FormationKind::kLine, {}, kVip, kPhotographer, 2);
  ASSERT_TRUE(slots.ok());
  // p0 waits beside slot 1, p1 beside slot 0.
  const Eigen::Vector2d near1 = slots.value()[1] + Eigen::Vector2d(0.5, 0.0);
  const Eigen::Vector2d near0 = slots.value()[0] + Eigen::Vector2d(0.5, 0.0);
  for (const char* mode : {"static", "dynamic"}) {
    kb::KnowledgeBase kb(kb::writer_id_for("p0"));
    put_location(kb, "vip", kVip);
    put_location(kb, "cam", kPhotographer);
    put_location(kb, "p0", near1);
    put_location(kb, "p1", near0);
    const AlgorithmArgs args = with(formation_args("p0,p1"), "assign", mode);
    Protector p0{"p0", RecordingPlatform({near1.x(), near1.y(), 0.0}), make("line", args)};
    Protector p1{"p1", RecordingPlatform({near0.x(), near0.y(), 0.0}), make("line", args)};
    (void)tick(kb, p0);
    (void)tick(kb, p1);
    const bool dynamic = std::string(mode) == "dynamic";
    EXPECT_EQ(slot_of(kb, "p0"), dynamic ? 1 : 0) << mode;
    EXPECT_EQ(slot_of(kb, "p1"), dynamic ? 0 : 1) << mode;
  }
}

// Tests that two dynamic protectors whose (stale) views disagree on the optimal assignment do not both
// chase the same slot for more than a few ticks when their claims reach each other one tick late.
TEST(FormationAlgorithm, StaleViewsDoNotChaseOneSlot) {
  auto slots = compute_slots(FormationKind::kLine, {}, kVip, kPhotographer, 2);
  ASSERT_TRUE(slots.ok());
  const Eigen::Vector2d mid = 0.5 * (slots.value()[0] + slots.value()[1]);
  const Eigen::Vector2d along = (slots.value()[1] - slots.value()[0]).normalized();
  // True positions straddle the midpoint between the slots; each KB holds a stale position of the OTHER
  // protector, farther toward slot 1 than itself, so each view's optimum sends its owner to slot 0.
  const Eigen::Vector2d a_true = mid - 0.3 * along;
  const Eigen::Vector2d b_true = mid + 0.3 * along;
  const Eigen::Vector2d a_stale = mid + 0.6 * along;  // b's view of a
  const Eigen::Vector2d b_stale = mid + 0.6 * along;  // a's view of b
  kb::KnowledgeBase kb_a(kb::writer_id_for("a")), kb_b(kb::writer_id_for("b"));
  for (kb::KnowledgeBase* kb : {&kb_a, &kb_b}) {
    put_location(*kb, "vip", kVip);
    put_location(*kb, "cam", kPhotographer);
  }
  put_location(kb_a, "b", b_stale);
  put_location(kb_b, "a", a_stale);
  const AlgorithmArgs args = with(formation_args("a,b"), "assign", "dynamic");
  Protector a{"a", RecordingPlatform({a_true.x(), a_true.y(), 0.0}), make("line", args)};
  Protector b{"b", RecordingPlatform({b_true.x(), b_true.y(), 0.0}), make("line", args)};
  int same_slot_ticks = 0;
  for (int k = 0; k < 20; ++k) {
    // Gossip of the claims, one tick late: copy each one's published slot into the other's KB.
    std::optional<kb::Record> a_claim = kb_a.get_record("agent.a.slot");
    std::optional<kb::Record> b_claim = kb_b.get_record("agent.b.slot");
    if (a_claim) (void)kb_b.apply_remote(*a_claim);
    if (b_claim) (void)kb_a.apply_remote(*b_claim);
    (void)tick(kb_a, a, 0.1 * k);
    (void)tick(kb_b, b, 0.1 * k);
    // tick() republished each one's own true position; restore the stale view of the other.
    put_location(kb_a, "b", b_stale);
    put_location(kb_b, "a", a_stale);
    if (slot_of(kb_a, "a") == slot_of(kb_b, "b")) ++same_slot_ticks;
  }
  EXPECT_GE(same_slot_ticks, 1);  // the views really do disagree at the start...
  EXPECT_LE(same_slot_ticks, 3);  // ...and the claims settle it within a few ticks
  EXPECT_NE(slot_of(kb_a, "a"), slot_of(kb_b, "b"));
}

// Tests that a protector whose slot lies straight across the VIP is steered around the VIP, not through
// it, and that with clearance=0 it would have gone straight through.
TEST(FormationAlgorithm, SteersAroundTheVipToASlotAcrossIt) {
  kb::KnowledgeBase kb(kb::writer_id_for("p0"));
  put_location(kb, "vip", kVip);
  put_location(kb, "cam", kPhotographer);
  const Eigen::Vector2d start(-3.0, 0.2);  // slot 0 is at (10, 0): the VIP is in the way, 3 m ahead
  Protector avoiding{"p0", RecordingPlatform({start.x(), start.y(), 0.0}),
                     make("line", formation_args("p0"))};
  Protector straight{"p0", RecordingPlatform({start.x(), start.y(), 0.0}),
                     make("line", with(formation_args("p0"), "clearance", "0"))};
  const Eigen::Vector2d direct = tick(kb, straight);
  EXPECT_LT((direct - Eigen::Vector2d(10.0, 0.0)).norm(), 1e-9);
  const Eigen::Vector2d detour = tick(kb, avoiding);
  // The detour heading passes the VIP at 1.5 m or more (closest approach of the ray from start).
  const Eigen::Vector2d dir = (detour - start).normalized();
  const Eigen::Vector2d to_vip = kVip - start;
  EXPECT_GE(std::abs(dir.x() * to_vip.y() - dir.y() * to_vip.x()), 1.5);
  EXPECT_GT(dir.x(), 0.0);  // still making way towards the slot
}

// Tests keep_speed=1: the detour round the VIP takes the same heading, with its target as far ahead as the
// slot instead of 3 m, so that guidance slowing down near its target does not crawl round the VIP.
TEST(FormationAlgorithm, KeepSpeedPutsTheDetourTargetAsFarAsTheSlot) {
  kb::KnowledgeBase kb(kb::writer_id_for("p0"));
  put_location(kb, "vip", kVip);
  put_location(kb, "cam", kPhotographer);
  const Eigen::Vector2d start(-3.0, 0.2);  // slot 0 is at (10, 0), the VIP in the way
  Protector plain{"p0", RecordingPlatform({start.x(), start.y(), 0.0}), make("line", formation_args("p0"))};
  Protector keeping{"p0", RecordingPlatform({start.x(), start.y(), 0.0}),
                    make("line", with(formation_args("p0"), "keep_speed", "1"))};
  const Eigen::Vector2d near_target = tick(kb, plain);
  const Eigen::Vector2d far_target = tick(kb, keeping);
  EXPECT_NEAR((near_target - start).norm(), 3.0, 1e-9);
  EXPECT_NEAR((far_target - start).norm(), (Eigen::Vector2d(10.0, 0.0) - start).norm(), 1e-9);
  EXPECT_LT(((far_target - start).normalized() - (near_target - start).normalized()).norm(), 1e-9);
}

// Tests that predictive aiming moves slot 0 toward where the photographer will be.
TEST(FormationAlgorithm, PredictionLeadsThePhotographer) {
  kb::KnowledgeBase kb(kb::writer_id_for("p0"));
  put_location(kb, "vip", kVip);
  const AlgorithmArgs args = with(formation_args("p0"), "clearance", "0");  // starts on the VIP
  Protector plain{"p0", RecordingPlatform({0.0, 0.0, 0.0}), make("line", args)};
  Protector lead{"p0", RecordingPlatform({0.0, 0.0, 0.0}), make("line", with(args, "predict_s", "4"))};
  Eigen::Vector2d plain_target, lead_target;
  for (int k = 0; k <= 20; ++k) {  // the photographer drives north at 1 m/s along x = 20
    const double t = 0.1 * k;
    put_location(kb, "cam", {20.0, t});
    ASSERT_TRUE(kb.set("agent.cam.time", kb::Value(t)).ok());
    plain_target = tick(kb, plain, t);
    lead_target = tick(kb, lead, t);
  }
  // Slot 0 is the midpoint: aiming 4 s ahead (4 m north) moves it 2 m north.
  EXPECT_NEAR(plain_target.y(), 1.0, 1e-6);
  EXPECT_NEAR(lead_target.y(), 3.0, 1e-6);
  EXPECT_NEAR(lead_target.x(), 10.0, 1e-6);
}

// Tests that protection starts only once the photographer comes within detect_range of a protector.
TEST(FormationAlgorithm, DetectRangeGatesProtection) {
  kb::KnowledgeBase kb(kb::writer_id_for("p0"));
  put_location(kb, "vip", kVip);
  put_location(kb, "cam", {40.0, 0.0});
  Protector p{"p0", RecordingPlatform({0.0, 5.0, 0.0}),
              make("line", with(formation_args("p0"), "detect_range", "10"))};
  const Eigen::Vector2d guarding = tick(kb, p);
  EXPECT_EQ(kb.get_int("agent.p0.protecting"), 0);
  EXPECT_LT((guarding - Eigen::Vector2d(2.0, 0.0)).norm(), 1e-9);  // guard ring: buffer east of the VIP
  put_location(kb, "cam", {8.0, 10.0});                            // 12.8 m from the VIP, 9.4 m from p0
  const Eigen::Vector2d protecting = tick(kb, p);
  EXPECT_EQ(kb.get_int("agent.p0.protecting"), 1);
  EXPECT_LT((protecting - Eigen::Vector2d(4.0, 5.0)).norm(), 1e-9);  // the middle point
}

// Tests detect_from=vip: a photographer near a protector but beyond detect_range of the VIP is not detected
// (with the default detect_from=team it is, as DetectRangeGatesProtection shows).
TEST(FormationAlgorithm, DetectFromVipIgnoresProtectorsProximity) {
  kb::KnowledgeBase kb(kb::writer_id_for("p0"));
  put_location(kb, "vip", kVip);
  put_location(kb, "cam", {8.0, 10.0});  // 12.8 m from the VIP, 9.4 m from p0
  Protector p{"p0", RecordingPlatform({0.0, 5.0, 0.0}),
              make("line", with(with(formation_args("p0"), "detect_range", "10"), "detect_from", "vip"))};
  tick(kb, p);
  EXPECT_EQ(kb.get_int("agent.p0.protecting"), 0);
  put_location(kb, "cam", {6.0, 6.0});  // 8.5 m from the VIP
  tick(kb, p);
  EXPECT_EQ(kb.get_int("agent.p0.protecting"), 1);
}

// Tests idle=hold (GAMS): until detection a protector stays where it started, not on the guard ring.
TEST(FormationAlgorithm, IdleHoldKeepsTheStartUntilDetection) {
  kb::KnowledgeBase kb(kb::writer_id_for("p0"));
  put_location(kb, "vip", kVip);
  put_location(kb, "cam", {40.0, 0.0});
  Protector p{"p0", RecordingPlatform({-3.0, 4.0, 0.0}),
              make("line", with(with(formation_args("p0"), "detect_range", "10"), "idle", "hold"))};
  EXPECT_LT((tick(kb, p) - Eigen::Vector2d(-3.0, 4.0)).norm(), 1e-9);
  EXPECT_EQ(slot_of(kb, "p0"), -1);
  p.platform.place({-2.0, 4.0, 0.0});  // drifted: it goes back to where it started
  EXPECT_LT((tick(kb, p) - Eigen::Vector2d(-3.0, 4.0)).norm(), 1e-9);
  put_location(kb, "cam", {6.0, 0.0});
  EXPECT_LT((tick(kb, p) - Eigen::Vector2d(3.0, 0.0)).norm(), 1e-9);  // detected: the middle point
  EXPECT_EQ(slot_of(kb, "p0"), 0);
}

// Tests hold_drift: a protector holding its start stays stopped where it is while it is less than
// hold_drift from it (a boat would come about for it), and goes back once it is farther.
TEST(FormationAlgorithm, HoldDriftKeepsAHoldingBoatStoppedNearItsStart) {
  kb::KnowledgeBase kb(kb::writer_id_for("p0"));
  put_location(kb, "vip", kVip);
  put_location(kb, "cam", {40.0, 0.0});
  const AlgorithmArgs hold = with(with(formation_args("p0"), "detect_range", "10"), "idle", "hold");
  Protector plain{"p0", RecordingPlatform({-3.0, 4.0, 0.0}), make("line", hold)};
  Protector keeping{"p0", RecordingPlatform({-3.0, 4.0, 0.0}), make("line", with(hold, "hold_drift", "2"))};
  (void)tick(kb, plain, 0.0);
  (void)tick(kb, keeping, 0.0);
  plain.platform.place({-3.0, 5.5, 0.0});  // 1.5 m off: outside the 1 m tolerance, inside 2 m
  keeping.platform.place({-3.0, 5.5, 0.0});
  double t = 0.0;
  for (int k = 0; k < 100; ++k) {
    t += 0.1;
    EXPECT_LT((tick(kb, plain, t) - Eigen::Vector2d(-3.0, 4.0)).norm(), 1e-9);
    EXPECT_LT((tick(kb, keeping, t) - Eigen::Vector2d(-3.0, 5.5)).norm(), 1e-9);  // stays stopped
  }
  keeping.platform.place({-3.0, 7.0, 0.0});  // 3 m off: back to the start once the average is past 2 m
  bool back = false;
  for (int k = 0; k < 100 && !back; ++k) {
    t += 0.1;
    back = (tick(kb, keeping, t) - Eigen::Vector2d(-3.0, 4.0)).norm() < 1e-9;
  }
  EXPECT_TRUE(back);
}

// Tests the GAMS side order (ZoneCoverage::line_formation, whose x is latitude): slot 1 is on P0's left and
// slot 2 on its right for an observer at P0 looking at the VIP.
TEST(FormationAlgorithm, LineSideOrderIsGams) {
  kb::KnowledgeBase kb(kb::writer_id_for("p0"));
  put_location(kb, "vip", kVip);
  put_location(kb, "cam", {0.0, 20.0});  // due north: P0 at (0, 10) looks south at the VIP
  Protector p0{"p0", RecordingPlatform({0.0, 10.0, 0.0}), make("line", formation_args())};
  Protector p1{"p1", RecordingPlatform({0.0, 10.0, 0.0}), make("line", formation_args())};
  Protector p2{"p2", RecordingPlatform({0.0, 10.0, 0.0}), make("line", formation_args())};
  const Eigen::Vector2d s0 = tick(kb, p0), s1 = tick(kb, p1), s2 = tick(kb, p2);
  EXPECT_LT((s0 - Eigen::Vector2d(0.0, 10.0)).norm(), 1e-9);
  // Looking south, left is east.
  EXPECT_GT(s1.x(), s0.x() + 1.0);
  EXPECT_LT(s2.x(), s0.x() - 1.0);
}

// Tests vip_clearance: a slot inside the VIP's larger disk is taken on its rim.
TEST(FormationAlgorithm, VipClearanceWidensOnlyTheVipsDisk) {
  kb::KnowledgeBase kb(kb::writer_id_for("p0"));
  put_location(kb, "vip", kVip);
  put_location(kb, "cam", {8.0, 0.0});  // slot 0 at (4, 0); the protector settles into it from 1 m away
  Protector plain{"p0", RecordingPlatform({4.5, 1.0, 0.0}), make("line", formation_args("p0"))};
  Protector wide{"p0", RecordingPlatform({4.5, 1.0, 0.0}),
                 make("line", with(formation_args("p0"), "vip_clearance", "4.5"))};
  EXPECT_LT((tick(kb, plain) - Eigen::Vector2d(4.0, 0.0)).norm(), 1e-9);
  EXPECT_LT((tick(kb, wide) - Eigen::Vector2d(4.5, 0.0)).norm(), 1e-9);
}

// Tests settle_mates (turning model): the team-mate's disk while settling into a slot, as a fraction of
// min(clearance, buffer/2) = 1 m. A mate 0.9 m from the slot leaves it free with the default 0.8 (0.8 m),
// not with 1 (1 m); one 0.5 m from it is kept clear of with 0.8, not with 0.4.
TEST(FormationAlgorithm, SettleMatesSetsTheTeamMatesDiskWhileSettling) {
  kb::KnowledgeBase kb(kb::writer_id_for("p0"));
  put_location(kb, "vip", kVip);
  put_location(kb, "cam", {8.0, 0.0});  // slot 0 at (4, 0), 1.5 m ahead: settling
  const Eigen::Vector2d slot(4.0, 0.0);
  const AlgorithmArgs args = with(formation_args("p0,p1"), "turn_radius", "1.5");
  auto target = [&](const Eigen::Vector2d& mate, const AlgorithmArgs& a) {
    put_location(kb, "p1", mate);
    Protector p{"p0", RecordingPlatform({2.5, 0.0, 0.0}), make("line", a)};
    return tick(kb, p);
  };
  EXPECT_LT((target({4.3, 0.85}, args) - slot).norm(), 1e-9);
  EXPECT_GT((target({4.3, 0.85}, with(args, "settle_mates", "1")) - slot).norm(), 0.05);
  EXPECT_GT((target({4.0, 0.5}, args) - slot).norm(), 0.05);
  EXPECT_LT((target({4.0, 0.5}, with(args, "settle_mates", "0.4")) - slot).norm(), 1e-9);
}

// Tests ring_radius: the guard ring (before detection, idle=ring) lies on a circle of that radius.
TEST(FormationAlgorithm, RingRadiusSetsTheGuardRing) {
  kb::KnowledgeBase kb(kb::writer_id_for("p0"));
  put_location(kb, "vip", kVip);
  put_location(kb, "cam", {40.0, 0.0});
  Protector p{"p0", RecordingPlatform({6.0, 0.5, 0.0}),
              make("line", with(with(formation_args(), "detect_range", "10"), "ring_radius", "5"))};
  EXPECT_LT((tick(kb, p) - Eigen::Vector2d(5.0, 0.0)).norm(), 1e-9);
  for (const Eigen::Vector2d& slot : static_cast<FormationAlgorithm&>(*p.algorithm).last_slots())
    EXPECT_NEAR((slot - kVip).norm(), 5.0, 1e-9);
}

// Tests follow=photographer: the slot is passed to platform.follow() with the velocity it has when the
// photographer moves at its published velocity (slot 0 of a line is the midpoint: half of it), and the
// VIP's velocity is left out.
TEST(FormationAlgorithm, FollowPhotographerPassesTheSlotVelocity) {
  kb::KnowledgeBase kb(kb::writer_id_for("p0"));
  put_location(kb, "vip", kVip);
  put_location(kb, "cam", kPhotographer);
  put_velocity(kb, "cam", {0.0, 1.0});
  put_velocity(kb, "vip", {0.4, 0.0});
  Protector p{"p0", RecordingPlatform({8.0, 0.0, 0.0}),
              make("line", with(formation_args("p0"), "follow", "photographer"))};
  EXPECT_LT((tick(kb, p) - Eigen::Vector2d(10.0, 0.0)).norm(), 1e-9);
  ASSERT_TRUE(p.platform.velocity().has_value());
  EXPECT_LT((*p.platform.velocity() - Eigen::Vector3d(0.0, 0.5, 0.0)).norm(), 1e-9);
}

// Tests follow=all: the VIP's velocity moves the slot too, and a side slot also turns with the sight line.
TEST(FormationAlgorithm, FollowAllAddsTheVipVelocity) {
  kb::KnowledgeBase kb(kb::writer_id_for("p0"));
  put_location(kb, "vip", kVip);
  put_location(kb, "cam", kPhotographer);
  put_velocity(kb, "cam", {0.0, 1.0});
  put_velocity(kb, "vip", {0.4, 0.0});
  Protector p0{"p0", RecordingPlatform({8.0, 0.0, 0.0}),
               make("line", with(formation_args(), "follow", "all"))};
  tick(kb, p0);
  ASSERT_TRUE(p0.platform.velocity().has_value());
  EXPECT_LT((*p0.platform.velocity() - Eigen::Vector3d(0.2, 0.5, 0.0)).norm(), 1e-9);
  // Slot 1, 2 m off the line: over 1 s the line turns and the slot moves unlike slot 0.
  Protector p1{"p1", RecordingPlatform({10.0, 3.0, 0.0}),
               make("line", with(formation_args(), "follow", "all"))};
  const Eigen::Vector2d slot1 = tick(kb, p1);
  auto later = compute_slots(FormationKind::kLine, {}, kVip + Eigen::Vector2d(0.4, 0.0),
                             kPhotographer + Eigen::Vector2d(0.0, 1.0), 3);
  ASSERT_TRUE(later.ok());
  ASSERT_TRUE(p1.platform.velocity().has_value());
  EXPECT_LT((p1.platform.velocity()->head<2>() - (later.value()[1] - slot1)).norm(), 1e-9);
  EXPECT_GT((p1.platform.velocity()->head<2>() - Eigen::Vector2d(0.2, 0.5)).norm(), 0.05);
}

// Tests follow_lead_s: the avoidance tests the way to where the slot will be, so a team-mate just beyond the
// slot, in the way of a following boat, makes a detour (move_to); 1 m from the slot the boat settles into it
// without the lead.
TEST(FormationAlgorithm, FollowLeadTestsTheWayAFollowingBoatHeads) {
  kb::KnowledgeBase kb(kb::writer_id_for("p0"));
  put_location(kb, "vip", kVip);
  put_location(kb, "cam", kPhotographer);
  put_velocity(kb, "cam", {0.0, 1.0});  // slot 0 at (10, 0) moves north at 0.5 m/s
  put_location(kb, "p1", {10.0, 1.2});
  const AlgorithmArgs args = with(formation_args(), "follow", "photographer");
  Protector plain{"p0", RecordingPlatform({10.0, -1.0, 0.0}), make("line", args)};
  Protector leading{"p0", RecordingPlatform({10.0, -1.0, 0.0}),
                    make("line", with(args, "follow_lead_s", "4"))};
  EXPECT_LT((tick(kb, plain) - Eigen::Vector2d(10.0, 0.0)).norm(), 1e-9);
  EXPECT_TRUE(plain.platform.velocity().has_value());
  tick(kb, leading);
  EXPECT_FALSE(leading.platform.velocity().has_value());
}

// Tests that without follow (the default) the slot goes to move_to(), and that with it a detour does too:
// a detour target is not a moving slot.
TEST(FormationAlgorithm, FollowLeavesDefaultsAndDetoursToMoveTo) {
  kb::KnowledgeBase kb(kb::writer_id_for("p0"));
  put_location(kb, "vip", kVip);
  put_location(kb, "cam", kPhotographer);
  put_velocity(kb, "cam", {0.0, 1.0});
  Protector plain{"p0", RecordingPlatform({8.0, 0.0, 0.0}), make("line", formation_args("p0"))};
  tick(kb, plain);
  EXPECT_FALSE(plain.platform.velocity().has_value());
  // slot 0 is at (10, 0) and the VIP in the way, 3 m ahead: a detour.
  Protector detouring{"p0", RecordingPlatform({-3.0, 0.2, 0.0}),
                      make("line", with(formation_args("p0"), "follow", "all"))};
  const Eigen::Vector2d target = tick(kb, detouring);
  EXPECT_GT((target - Eigen::Vector2d(10.0, 0.0)).norm(), 0.5);
  EXPECT_FALSE(detouring.platform.velocity().has_value());
}

}  // namespace
}  // namespace flotilla::algorithms
