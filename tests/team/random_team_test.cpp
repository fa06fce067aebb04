// Property tests over a thousand random team missions (2 to 6 UAVs, moving targets, targets
// that need two UAVs at once, pop-up radars, losses, targets that appear): whatever the draw, a
// run ends before its time limit, no UAV enters a kill zone unless its destruction is recorded,
// no flown track turns beyond its UAV's limit, and a run is deterministic. The separation and
// the simultaneous attacks' windows are measured and printed, each conflict by the kind of
// encounter it was; they are held to the counts measured (docs/teams.md), which guards against
// a regression but is not the target (none): timing, holding places and steps aside do not keep
// every pair apart.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <numbers>
#include <string>

#include "random_team_missions.h"
#include "sanitized.h"
#include "team/team_report.h"
#include "team/team_world.h"

namespace uav::team {
namespace {

struct Tally {
  int missions = 0, allHit = 0, unreachable = 0, teamLost = 0, timeLimit = 0;
  int separationMisses = 0, windowMisses = 0, simultaneous = 0, destroyed = 0, lost = 0;
  std::map<std::string, int> conflicts;  ///< by kind of encounter
  int deepMisses = 0;                    ///< missions with a pair closer than half the wanted
  int stepsAside = 0, movesAside = 0;    ///< the changes of way made for the separation
};

/// What kind of encounter a conflict was, from the two UAVs' last samples before its closest
/// moment: both on their way to one target (a simultaneous attack), one with nothing to
/// attack, or two on their ways meeting head-on, side by side or crossing.
std::string encounterKind(const TeamWorld& w, const SeparationConflict& c) {
  auto sampleAt = [&](size_t u) {
    const std::vector<sim::TrackSample>& track = w.uavs()[u].recording.track;
    sim::TrackSample s = track.front();
    for (const sim::TrackSample& x : track)
      if (x.time <= c.closestAtS + 1e-9) s = x;
    return s;
  };
  const sim::TrackSample a = sampleAt(c.a), b = sampleAt(c.b);
  const double turn = std::abs(planner::wrapAngle(a.heading - b.heading));
  if (a.target < 0 || b.target < 0) return "one idle or just done";
  if (a.target == b.target) return "one target";
  if (turn > 0.75 * std::numbers::pi) return "head-on";
  if (turn < 0.25 * std::numbers::pi) return "side by side";
  return "crossing";
}

void checkMission(uint64_t seed, Tally& tally) {
  const sim::Scenario sc = testing::randomTeamMission(seed);
  const std::string what = "seed " + std::to_string(seed);
  TeamWorld w(sc);
  size_t guard = 0;
  while (!w.done()) {
    ASSERT_LT(++guard, 100000u) << what << " does not end";
    w.step();
  }
  ++tally.missions;
  switch (w.outcome()) {
    case TeamOutcome::AllTargetsHit:
      ++tally.allHit;
      break;
    case TeamOutcome::TargetsUnreachable:
      ++tally.unreachable;
      break;
    case TeamOutcome::TeamLost:
      ++tally.teamLost;
      break;
    default:
      ++tally.timeLimit;
  }
  const double tol = w.planner().field().battlefield.tolerance();
  for (const TeamUav& u : w.uavs()) {
    if (u.status == UavStatus::Destroyed) {
      ++tally.destroyed;
      EXPECT_TRUE(u.recording.destroyed || !u.statusReason.empty()) << what;
    } else {
      EXPECT_GE(u.minRadarMargin, -tol) << what << ": " << u.spec.id << " entered a kill zone";
    }
    if (u.status == UavStatus::Lost) ++tally.lost;
    for (const sim::Replan& r : u.recording.replans)
      tally.stepsAside += r.reason == sim::ReplanReason::Separation;
    for (const sim::EventRecord& e : u.recording.events)
      tally.movesAside += e.description.find("moves aside") != std::string::npos;
    EXPECT_LE(u.maxTurnPerKm, u.spec.maxTurnRad * (1 + 1e-9)) << what << ": " << u.spec.id;
  }
  const TeamMeasures m = measure(w);
  for (const AttackRecord& a : w.recording().attacks) {
    if (a.uavs.size() < 2) continue;
    ++tally.simultaneous;
    if (!a.withinWindow) ++tally.windowMisses;
  }
  if (m.separationConflicts > 0) ++tally.separationMisses;
  const SeparationReport separation = w.separation();
  for (const SeparationConflict& c : separation.conflicts) ++tally.conflicts[encounterKind(w, c)];
  if (separation.minimumKm < 0.5 * sc.team.minSeparationKm) ++tally.deepMisses;
  // Deterministic: every tenth mission again, step for step.
  if (seed % 10 == 0) {
    TeamWorld again(sc);
    again.run();
    EXPECT_EQ(again.recording().stateHashes, w.recording().stateHashes) << what;
  }
}

// UAVSIM_TEAM_SEED=N UAVSIM_TEAM_OUT=DIR: writes mission N's record into DIR, to look at it.
TEST(RandomTeamMissions, OneMissionsRecordOnRequest) {
  const char* seed = std::getenv("UAVSIM_TEAM_SEED");
  const char* out = std::getenv("UAVSIM_TEAM_OUT");
  if (seed == nullptr || out == nullptr) GTEST_SKIP() << "UAVSIM_TEAM_SEED and UAVSIM_TEAM_OUT";
  TeamWorld w(testing::randomTeamMission(std::strtoull(seed, nullptr, 10)));
  w.run();
  writeTeamRunOutputs(w, out);
}

TEST(RandomTeamMissions, EndSafelyWithinTheirLimitsAndDeterministically) {
  Tally t;
  const int missions = volumeCases(1000);
  for (int seed = 1; seed <= missions; ++seed) {
    checkMission(static_cast<uint64_t>(seed), t);
    if (HasFatalFailure()) return;
  }
  // Every mission ends by its outcome, none by the time limit (a wait that never ends).
  EXPECT_EQ(t.timeLimit, 0);
  EXPECT_EQ(t.allHit + t.unreachable + t.teamLost, t.missions);
  std::printf(
      "%d missions: %d all targets hit, %d with targets unreachable, %d team lost, %d time "
      "limit; %d UAVs destroyed, %d lost; %d simultaneous attacks, %d outside their window; %d "
      "missions with a separation below the wanted\n",
      t.missions, t.allHit, t.unreachable, t.teamLost, t.timeLimit, t.destroyed, t.lost,
      t.simultaneous, t.windowMisses, t.separationMisses);
  std::printf(
      "%d steps aside of a plan, %d moves aside with nothing to attack; %d missions with a pair "
      "closer than half the separation wanted; conflicts by kind:",
      t.stepsAside, t.movesAside, t.deepMisses);
  for (const auto& [kind, count] : t.conflicts) std::printf(" %s %d;", kind.c_str(), count);
  std::printf("\n");
  // The counts measured (docs/teams.md, "Separation"), in the full volume: a regression guard.
  if (!kSanitizedBuild && missions == 1000) {
    EXPECT_GT(t.stepsAside, 0);  // the change of way is used where timing did not do
    EXPECT_GT(t.movesAside, 0);
    EXPECT_LE(t.windowMisses, 8);
    EXPECT_LE(t.separationMisses, 83);
  }
}

}  // namespace
}  // namespace uav::team
