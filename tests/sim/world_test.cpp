#include "sim/world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "planner/field_generators.h"
#include "sim/summary.h"

namespace uav::sim {
namespace {

// Tests run from the source root (see tests/CMakeLists.txt).
Scenario load(const std::string& name) {
  return loadScenario(name);
}

std::vector<const Replan*> replansWith(const World& w, ReplanReason reason) {
  std::vector<const Replan*> out;
  for (const Replan& r : w.recording().replans)
    if (r.reason == reason) out.push_back(&r);
  return out;
}

// Steps a world to its end, checking every step's flown segment against the threats in force
// at that step (pop-ups included) and the heading change against the turn limit.
void runChecked(World& w) {
  const double limit = w.scenario().uav.maxTurnRad;
  Vec2 prev = w.uav().position;
  double prevHeading = w.uav().heading;
  size_t guard = 0;
  while (!w.done()) {
    ASSERT_LT(++guard, 1000000u) << "the run does not end";
    w.step();
    const Vec2 now = w.uav().position;
    EXPECT_GT(w.threats().radarMargin(prev, now), 0.0) << "entered a kill zone at t=" << w.time();
    const double flown = (now - prev).norm();
    if (!std::isnan(prevHeading) && flown > 0.0) {
      // One step of dt = 4 s at 0.25 km/s is one 1 km sub-step: its heading change is bounded.
      EXPECT_LE(std::abs(planner::wrapAngle(w.uav().heading - prevHeading)),
                limit * std::max(flown, 1.0) + 1e-9)
          << "t=" << w.time();
    }
    prev = now;
    prevHeading = w.uav().heading;
  }
}

TEST(World, PaperScenarioHitsAllThreeTargetsWithAReplanForAMove) {
  World w(load("scenarios/paper-fig4.json"));
  runChecked(w);
  EXPECT_EQ(w.outcome(), Outcome::AllTargetsHit) << w.recording().outcomeReason;
  ASSERT_EQ(w.recording().hits.size(), 3u);
  EXPECT_GE(replansWith(w, ReplanReason::TargetMoved).size(), 1u);
  EXPECT_GT(w.minRadarMargin(), 0.0);
  EXPECT_LE(w.maxTurnPerKm(), w.scenario().uav.maxTurnRad + 1e-12);
  for (const TargetState& t : w.targets()) EXPECT_TRUE(t.hit);
  // What the summary reports, as the done-when reads it.
  const nlohmann::json track = summaryJson(w).at("track");
  EXPECT_LE(track.at("max_turn_deg_per_km").get<double>(), 60.0);
  EXPECT_GT(track.at("min_radar_margin_km").get<double>(), 0.0);
}

TEST(World, ATargetMoveTriggersExactlyOneReplanTowardsTheNewPosition) {
  World w(load("scenarios/paper-fig4.json"));
  w.run();
  const TargetMoveRecord& move = w.recording().moves.at(0);  // T1 moves while attacked
  ASSERT_EQ(move.target, 0);
  int replansForMove = 0;
  for (const Replan* r : replansWith(w, ReplanReason::TargetMoved)) {
    if (r->target != 0) continue;
    ++replansForMove;
    EXPECT_DOUBLE_EQ(r->time, move.time) << "the UAV sees the move at once";
    EXPECT_EQ(r->goal, move.to);
    EXPECT_FALSE(r->initialOfLeg) << "a replan is drawn red, not green";
  }
  EXPECT_EQ(replansForMove, 1);
}

TEST(World, AfterAHitTheNextPlanStartsAtTheHitPoint) {
  World w(load("scenarios/paper-fig4.json"));
  w.run();
  const auto afterHits = replansWith(w, ReplanReason::TargetHit);
  ASSERT_EQ(afterHits.size(), 2u);
  for (size_t i = 0; i < afterHits.size(); ++i) {
    const HitRecord& hit = w.recording().hits[i];
    EXPECT_EQ(afterHits[i]->from, hit.position);
    EXPECT_EQ(afterHits[i]->plan.path.front(), hit.position);
    EXPECT_DOUBLE_EQ(afterHits[i]->time, hit.time);
    EXPECT_TRUE(afterHits[i]->initialOfLeg);
    EXPECT_LE((hit.position - w.targets()[hit.target].position).norm(), w.scenario().uav.hitRadius);
  }
}

TEST(World, UnchangedThreatsReuseTheRoadmap) {
  World paper(load("scenarios/paper-fig4.json"));
  paper.run();
  EXPECT_EQ(paper.roadmapBuilds(), 1);
  World k(load("scenarios/k-change.json"));
  k.run();
  EXPECT_EQ(k.roadmapBuilds(), 1) << "a k change reweights, it does not rebuild";
  World popup(load("scenarios/popup-threat.json"));
  popup.run();
  EXPECT_EQ(popup.roadmapBuilds(), 2);
}

TEST(World, APopUpThreatAcrossTheRouteMakesTheTrackLeaveItsOldLine) {
  World w(load("scenarios/popup-threat.json"));
  runChecked(w);
  ASSERT_EQ(w.outcome(), Outcome::AllTargetsHit) << w.recording().outcomeReason;
  const auto changed = replansWith(w, ReplanReason::ThreatChanged);
  ASSERT_EQ(changed.size(), 1u);
  const planner::Radar& popup = w.threats().radars.back();
  ASSERT_EQ(popup.id, "P1");
  // The old plan crossed the new kill zone; the flown track keeps out of it.
  const Replan& old = w.recording().replans.front();
  planner::ThreatField popupOnly;
  popupOnly.radars = {popup};
  EXPECT_LT(popupOnly.radarMargin(old.plan.path), 0.0);
  double farthest = 0.0;
  for (const TrackSample& s : w.recording().track) {
    if (s.time < changed[0]->time) continue;
    EXPECT_GT((s.position - popup.position).norm(), popup.killRadius);
    double toOld = INFINITY;
    for (size_t i = 1; i < old.plan.path.size(); ++i)
      toOld = std::min(
          toOld, planner::distancePointSegment(old.plan.path[i - 1], old.plan.path[i], s.position));
    farthest = std::max(farthest, toOld);
  }
  EXPECT_GT(farthest, 50.0) << "the track left the old line by a wide margin";
}

TEST(World, AKChangeReplansWithTheNewWeight) {
  World w(load("scenarios/k-change.json"));
  runChecked(w);
  EXPECT_EQ(w.outcome(), Outcome::AllTargetsHit);
  const auto changed = replansWith(w, ReplanReason::WeightChanged);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_DOUBLE_EQ(changed[0]->time, 600.0);
  EXPECT_DOUBLE_EQ(changed[0]->plan.k, 0.95);
  EXPECT_DOUBLE_EQ(w.k(), 0.95);
  const planner::Plan& before = w.recording().replans.front().plan;
  EXPECT_LT(changed[0]->plan.cost.threat(), before.cost.threat())
      << "fearing threats, it meets less";
}

TEST(World, AnOperatorKChangeReplansLikeAnEvent) {
  Scenario sc = load("scenarios/k-change.json");
  sc.events.clear();
  World w(std::move(sc));
  for (int i = 0; i < 150; ++i) w.step();  // t = 600 s, as the scenario's own event
  w.requestWeight(0.95);
  w.run();
  const auto changed = replansWith(w, ReplanReason::WeightChanged);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_DOUBLE_EQ(changed[0]->time, 600.0);
  EXPECT_DOUBLE_EQ(changed[0]->plan.k, 0.95);
  // The same change as the scenario's set_k event at 600 s gives the same mission.
  World scripted(load("scenarios/k-change.json"));
  scripted.run();
  EXPECT_EQ(trackCsv(w), trackCsv(scripted));
}

TEST(World, ATargetThatMovesTwiceIsSeenTwice) {
  World w(load("scenarios/target-moves-twice.json"));
  runChecked(w);
  EXPECT_EQ(w.outcome(), Outcome::AllTargetsHit);
  EXPECT_EQ(w.targets()[0].movesSeen, 2);
  EXPECT_EQ(replansWith(w, ReplanReason::TargetMoved).size(), 2u);
  // The first move happened beyond sensing range: it is seen later than it happened.
  const TargetMoveRecord& first = w.recording().moves.at(0);
  EXPECT_GT(first.seenTime, first.time);
}

TEST(World, AnImpossibleTargetEndsInNoSafePathNotAHang) {
  World w(load("tests/sim/data/walled-target.json"));
  runChecked(w);
  EXPECT_EQ(w.outcome(), Outcome::NoSafePath);
  EXPECT_FALSE(w.recording().outcomeReason.empty());
  EXPECT_LE(w.steps(), 2u) << "it is known at the first plan";
  EXPECT_FALSE(w.threats().inKillZone(w.uav().position));
}

TEST(World, LeastCostOrderAttacksTheCheapestTargetFirst) {
  Scenario sc = load("scenarios/paper-fig4.json");
  std::reverse(sc.targets.begin(), sc.targets.end());  // file order would start with T3
  sc.sim.order = TargetOrder::LeastCost;
  const planner::Planner planner(sc.threats, sc.planner);
  int cheapest = -1;
  double least = INFINITY;
  for (size_t i = 0; i < sc.targets.size(); ++i) {
    const double j = planner.plan({sc.uav.start, sc.targets[i].position, sc.uav.headingRad}).total;
    if (j < least) {
      least = j;
      cheapest = static_cast<int>(i);
    }
  }
  ASSERT_NE(cheapest, 0) << "the test needs a cheapest target that is not first in the file";
  World w(std::move(sc));
  w.run();
  EXPECT_EQ(w.outcome(), Outcome::AllTargetsHit);
  EXPECT_EQ(w.recording().replans.front().target, cheapest);
  EXPECT_EQ(w.recording().hits.front().target, cheapest);
}

TEST(World, RemovingAndAddingThreatsRebuildsAndReplans) {
  Scenario sc = load("scenarios/paper-fig4.json");
  ThreatEvent removal;
  removal.kind = ThreatEvent::Kind::Remove;
  removal.atTime = 1000;
  removal.threatId = "R1";
  ThreatEvent sam;
  sam.kind = ThreatEvent::Kind::AddSam;
  sam.atTime = 2000;
  sam.sam.id = "S9";
  sam.sam.position = {400, 2600};
  sam.sam.relativeHeight = 6;
  sam.sam.gain = 1000;
  sc.events = {removal, sam};
  const size_t radars = sc.threats.radars.size(), sams = sc.threats.sams.size();
  World w(std::move(sc));
  w.run();
  EXPECT_EQ(w.roadmapBuilds(), 3);
  EXPECT_EQ(w.threats().radars.size(), radars - 1);
  EXPECT_EQ(w.threats().sams.size(), sams + 1);
  const auto changed = replansWith(w, ReplanReason::ThreatChanged);
  ASSERT_EQ(changed.size(), 2u);
  EXPECT_DOUBLE_EQ(changed[0]->time, 1000.0);
  EXPECT_DOUBLE_EQ(changed[1]->time, 2000.0);
  ASSERT_EQ(w.recording().events.size(), 2u);
  EXPECT_EQ(w.recording().events[0].description, "threat R1 is removed");
}

// At scale (above 1,000 threats) a pop-up radar changes the roadmap in place: no rebuild, and
// the mission goes round the new kill zone as it does on small fields.
TEST(World, APopUpRadarAtScaleUpdatesTheRoadmapInPlaceAndIsAvoided) {
  Scenario sc = load("scenarios/paper-fig4.json");
  sc.threats = planner::scaleField(21, 1600);
  sc.uav.start = {200.0, 200.0};
  sc.uav.headingRad = NAN;
  TargetSpec target;
  target.id = "T1";
  target.position = {3800.0, 3800.0};
  sc.targets = {target};
  sc.events.clear();
  // Where the first plan would be at 40 % of its way: the pop-up lands on the route.
  const planner::Polyline route = World(sc).planner().plan({sc.uav.start, target.position}).path;
  ASSERT_GE(route.size(), 2u);
  double length = 0.0;
  for (size_t i = 1; i < route.size(); ++i) length += (route[i] - route[i - 1]).norm();
  Vec2 on = route.back();
  double left = 0.0;
  for (size_t i = 1; i < route.size(); ++i) {
    const double step = (route[i] - route[i - 1]).norm();
    if (left + step >= 0.4 * length) {
      on = route[i - 1] + (0.4 * length - left) / step * (route[i] - route[i - 1]);
      break;
    }
    left += step;
  }
  ThreatEvent pop;
  pop.kind = ThreatEvent::Kind::AddRadar;
  pop.atTime = 800.0;  // 200 km flown of about 5,000
  pop.radar.id = "POP";
  pop.radar.position = on;
  pop.radar.killRadius = 40.0;
  pop.radar.gain = 1.0e10 * std::pow(40.0 / 120.0, 4);
  sc.events = {pop};
  World w(std::move(sc));
  runChecked(w);
  EXPECT_EQ(w.outcome(), Outcome::AllTargetsHit) << w.recording().outcomeReason;
  EXPECT_EQ(w.roadmapBuilds(), 1);
  EXPECT_EQ(w.roadmapUpdates(), 1);
  ASSERT_EQ(replansWith(w, ReplanReason::ThreatChanged).size(), 1u);
  EXPECT_EQ(w.threats().radars.back().id, "POP");
  planner::ThreatField popOnly;
  popOnly.radars = {w.threats().radars.back()};
  EXPECT_LT(popOnly.radarMargin(w.recording().replans.front().plan.path), 0.0)
      << "the first plan crossed the pop-up's kill zone";
  for (const TrackSample& s : w.recording().track)
    EXPECT_GT((s.position - on).norm(), 40.0) << "t=" << s.time;
}

// A radar that pops up with its kill zone over the UAV destroys it (the paper's model): the run
// ends at once with outcome `destroyed`, which says when, by which radar and where.
Scenario withAmbushAt2000(double offsetKm, double killRadiusKm, Vec2* uavAt) {
  Scenario sc = load("scenarios/paper-fig4.json");
  sc.events.clear();
  World probe(sc);
  while (probe.time() < 2000.0 - 1e-9) probe.step();
  *uavAt = probe.uav().position;
  ThreatEvent pop;
  pop.kind = ThreatEvent::Kind::AddRadar;
  pop.atTime = 2000.0;
  pop.radar.id = "AMBUSH";
  pop.radar.position = *uavAt + Vec2(offsetKm, 0.0);
  pop.radar.killRadius = killRadiusKm;
  pop.radar.gain = kDefaultRadarGainKm4;
  sc.events = {pop};
  return sc;
}

TEST(World, APopUpRadarOverTheUavDestroysIt) {
  Vec2 at;
  World w(withAmbushAt2000(10.0, 60.0, &at));
  w.run();
  ASSERT_EQ(w.outcome(), Outcome::Destroyed) << w.recording().outcomeReason;
  ASSERT_TRUE(w.recording().destroyed.has_value());
  const DestructionRecord& d = *w.recording().destroyed;
  EXPECT_DOUBLE_EQ(d.time, 2000.0);
  EXPECT_EQ(d.threat, "AMBUSH");
  EXPECT_EQ(d.position, at);
  EXPECT_NEAR(d.distance, 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(d.killRadius, 60.0);
  EXPECT_DOUBLE_EQ(w.time(), 2000.0) << "nothing flies after the destruction";
  EXPECT_EQ(w.uav().position, at);
  const nlohmann::json j = summaryJson(w);
  EXPECT_EQ(j["outcome"], "destroyed");
  EXPECT_EQ(j["destroyed"]["threat"], "AMBUSH");
  EXPECT_DOUBLE_EQ(j["destroyed"]["time_s"].get<double>(), 2000.0);
  EXPECT_DOUBLE_EQ(j["destroyed"]["position_km"][0].get<double>(), at.x());
  EXPECT_NE(j["outcome_reason"].get<std::string>().find("radar AMBUSH"), std::string::npos);
  // Other runs' summaries keep their keys.
  World paper(load("scenarios/paper-fig4.json"));
  paper.run();
  EXPECT_FALSE(summaryJson(paper).contains("destroyed"));
}

TEST(World, APopUpRadarWithTheUavOnItsKillCircleDoesNotDestroyIt) {
  Vec2 at;
  World w(withAmbushAt2000(60.0, 60.0, &at));  // exactly on the circle: it plans away
  w.run();
  EXPECT_NE(w.outcome(), Outcome::Destroyed) << w.recording().outcomeReason;
  EXPECT_FALSE(w.recording().destroyed.has_value());
  EXPECT_GT(w.time(), 2000.0);
}

// A radar that pops up with its kill circle 300 m ahead of the UAV, across its heading and far
// wider than a turn: no heading within the turn limit keeps out, so the UAV flies in and is
// destroyed there, in the middle of the step (not flown on through the zone).
TEST(World, APopUpRadarTooCloseAheadToTurnAwayFromDestroysTheUavWhereItEnters) {
  Scenario sc = load("scenarios/paper-fig4.json");
  sc.events.clear();
  World probe(sc);
  while (probe.time() < 2000.0 - 1e-9) probe.step();
  const Vec2 at = probe.uav().position;
  const double h = probe.uav().heading;
  ThreatEvent pop;
  pop.kind = ThreatEvent::Kind::AddRadar;
  pop.atTime = 2000.0;
  pop.radar.id = "WALL";
  pop.radar.killRadius = 200.0;
  pop.radar.position = at + (200.0 + 0.3) * Vec2(std::cos(h), std::sin(h));
  pop.radar.gain = kDefaultRadarGainKm4;
  sc.events = {pop};
  World w(sc);
  w.run();
  ASSERT_EQ(w.outcome(), Outcome::Destroyed) << w.recording().outcomeReason;
  ASSERT_TRUE(w.recording().destroyed.has_value());
  const DestructionRecord& d = *w.recording().destroyed;
  EXPECT_EQ(d.threat, "WALL");
  EXPECT_GT(d.time, 2000.0);
  EXPECT_LE(d.time, 2000.0 + sc.sim.dt);
  EXPECT_DOUBLE_EQ(w.time(), d.time) << "the run ends where the UAV entered";
  EXPECT_EQ(d.position, w.uav().position);
  EXPECT_LT(d.distance, d.killRadius);
  // It entered within one sub-step of the circle: it did not fly on inside.
  EXPECT_GT(d.distance, d.killRadius - 1.0);
  EXPECT_NE(w.recording().outcomeReason.find("flew into the kill zone of radar WALL"),
            std::string::npos)
      << w.recording().outcomeReason;
}

// Awkward but legal geometry (docs/errors.md): each has a defined outcome.
TEST(World, ATargetThatMovesIntoAKillZoneIsLeftAndTheMissionGoesOn) {
  Scenario sc = load("scenarios/paper-fig4.json");
  const planner::Radar& r5 = sc.threats.radars[4];
  ASSERT_EQ(r5.id, "R5");
  sc.targets[0].moves = {TargetMove{3000.0, r5.position + Vec2(20.0, 0.0), 0.0, 0.0}};
  World w(std::move(sc));
  runChecked(w);
  EXPECT_EQ(w.outcome(), Outcome::NoSafePath) << w.recording().outcomeReason;
  EXPECT_FALSE(w.targets()[0].hit);
  EXPECT_TRUE(w.targets()[1].hit) << "the mission went on to T2";
  EXPECT_TRUE(w.targets()[2].hit) << "and to T3";
  EXPECT_NE(w.recording().outcomeReason.find("T1"), std::string::npos)
      << w.recording().outcomeReason;
}

TEST(World, ARadarOfZeroKillRadiusAndThreatsOnTheBorderAreFlownPast) {
  Scenario sc = load("scenarios/paper-fig4.json");
  const planner::Rect field = sc.threats.battlefield;
  planner::Radar point;  // a radar with no kill zone, on the first leg's way
  point.id = "R0";
  point.position = {600.0, 3000.0};
  point.killRadius = 0.0;
  point.gain = kDefaultRadarGainKm4;
  planner::Radar onBorder = point;
  onBorder.id = "RB";
  onBorder.position = {field.min.x(), 2000.0};
  onBorder.killRadius = 100.0;
  planner::SamSite corner;
  corner.id = "SC";
  corner.position = field.max;
  corner.relativeHeight = 6.0;
  corner.gain = 1000.0;
  sc.threats.radars.push_back(point);
  sc.threats.radars.push_back(onBorder);
  sc.threats.sams.push_back(corner);
  World w(std::move(sc));
  runChecked(w);
  EXPECT_EQ(w.outcome(), Outcome::AllTargetsHit) << w.recording().outcomeReason;
  EXPECT_GT(w.minRadarMargin(), 0.0);
}

TEST(World, ATargetThatMovesEveryStepEndsTheRunAndReplansAtMostOnceAStep) {
  Scenario sc = load("scenarios/paper-fig4.json");
  sc.targets.resize(1);
  sc.targets[0].moves.clear();
  for (int k = 1; k <= 400; ++k) {  // 2 km every 4 s step for 1,600 s, away and back
    TargetMove m;
    m.atTime = 4.0 * k;
    m.directionRad = (k / 50) % 2 == 0 ? 0.0 : std::numbers::pi;
    m.distance = 2.0;
    sc.targets[0].moves.push_back(m);
  }
  World w(std::move(sc));
  runChecked(w);
  EXPECT_NE(w.outcome(), Outcome::Running);
  EXPECT_LE(w.recording().replans.size(), w.steps() + 1) << "at most one replan a step";
  EXPECT_EQ(w.outcome(), Outcome::AllTargetsHit) << w.recording().outcomeReason;
}

TEST(World, TimeLimitEndsTheRun) {
  Scenario sc = load("scenarios/paper-fig4.json");
  sc.sim.timeLimit = 400.0;
  World w(std::move(sc));
  w.run();
  EXPECT_EQ(w.outcome(), Outcome::TimeLimit);
  EXPECT_EQ(w.steps(), 100u);
}

TEST(World, TwoRunsGiveTheSameStateHashAtEveryStep) {
  World a(load("scenarios/paper-fig4.json")), b(load("scenarios/paper-fig4.json"));
  a.run();
  b.run();
  ASSERT_EQ(a.recording().stateHashes.size(), b.recording().stateHashes.size());
  EXPECT_EQ(a.recording().stateHashes, b.recording().stateHashes);
  EXPECT_EQ(trackCsv(a), trackCsv(b));
}

// Masks the measured times (fields named *_ms) so summaries can be compared byte for byte.
void maskTimings(nlohmann::json& j) {
  if (j.is_object()) {
    for (auto& [key, value] : j.items()) {
      if (key.size() > 3 && key.compare(key.size() - 3, 3, "_ms") == 0) {
        value = 0;
      } else {
        maskTimings(value);
      }
    }
  } else if (j.is_array()) {
    for (auto& v : j) maskTimings(v);
  }
}

TEST(World, SummariesOfTwoRunsAreIdenticalWithTimingsMasked) {
  World a(load("scenarios/popup-threat.json")), b(load("scenarios/popup-threat.json"));
  a.run();
  b.run();
  nlohmann::json ja = summaryJson(a), jb = summaryJson(b);
  maskTimings(ja);
  maskTimings(jb);
  EXPECT_EQ(ja.dump(), jb.dump());
}

TEST(RunOutputs, WritesWholeFilesIntoANewFolder) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "uavsim-run-outputs-test" / "nested";
  std::filesystem::remove_all(dir.parent_path());
  World w(load("scenarios/k-change.json"));
  w.run();
  writeRunOutputs(w, dir.string());
  std::ifstream summary(dir / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(summary);
  EXPECT_EQ(j.at("outcome"), "all_targets_hit");
  EXPECT_EQ(j.at("steps"), w.steps());
  EXPECT_EQ(j.at("targets").size(), 1u);
  EXPECT_EQ(j.at("replans").at(1).at("reason"), "weight_changed");
  EXPECT_GT(j.at("track").at("min_radar_margin_km").get<double>(), 0.0);
  std::ifstream csv(dir / "track.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "time_s,x_km,y_km,heading_deg,target,plan_id");
  size_t rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, w.recording().track.size());
  std::ifstream plansFile(dir / "plans.json");
  const nlohmann::json plans = nlohmann::json::parse(plansFile);
  ASSERT_EQ(plans.at("plans").size(), w.recording().replans.size());
  const nlohmann::json& first = plans.at("plans").at(0);
  EXPECT_EQ(first.at("reason"), "initial");
  EXPECT_EQ(first.at("path").front(),
            nlohmann::json::array({w.scenario().uav.start.x(), w.scenario().uav.start.y()}));
  EXPECT_EQ(plans.at("plans").at(1).at("kind"), "replanned");
  EXPECT_EQ(plans.at("final_roadmap").at("edges").size(), w.planner().roadmap().edges.size());
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    EXPECT_NE(entry.path().extension(), ".tmp") << "no temporary file is left behind";
  std::filesystem::remove_all(dir.parent_path());
}

// Every method flies the paper's mission as the paper's plans are flown: every target hit,
// never inside a kill zone, within the turn limit, every replan by that method, and the same
// record twice.
TEST(World, EveryMethodFliesThePaperMissionSafelyAndTheSameTwice) {
  for (planner::Method m :
       {planner::Method::Refined, planner::Method::Grid, planner::Method::RrtStar}) {
    SCOPED_TRACE(std::string(planner::toString(m)));
    Scenario sc = load("scenarios/paper-fig4.json");
    sc.planner.method = m;
    World a(sc);
    runChecked(a);
    EXPECT_EQ(a.outcome(), Outcome::AllTargetsHit) << a.recording().outcomeReason;
    EXPECT_GT(a.minRadarMargin(), 0.0);
    for (const Replan& r : a.recording().replans) {
      EXPECT_EQ(r.plan.method, m);
      EXPECT_TRUE(r.plan.costFine.has_value());
    }
    World b(sc);
    b.run();
    EXPECT_EQ(a.recording().stateHashes, b.recording().stateHashes);
  }
}

}  // namespace
}  // namespace uav::sim
