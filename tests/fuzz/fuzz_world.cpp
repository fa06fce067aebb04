// Fuzz target: the world. A scenario decoded from the bytes (a field as for the planner target,
// the UAV, up to three targets with moves, pop-ups, withdrawals and weight changes, any method)
// is run for at most 300 steps, twice. Invariants: it returns; the two runs are the same; no
// flown sub-step ends inside a kill zone unless the run ends `destroyed` there; the turn limit
// holds; a hit lies within the hit radius; an ended run says why.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

#include "field_decoder.h"
#include "fuzz_check.h"
#include "sim/world.h"

namespace {

using namespace uav::sim;
using uav::fuzz::ByteReader;
using uav::fuzz::decodePoint;

// Returns false when the bytes decode to what the loader would refuse (a start or target
// strictly inside a kill zone): such inputs are the loader target's business.
bool decodeScenario(ByteReader& in, Scenario& sc) {
  sc.name = "fuzz";
  sc.threats = uav::fuzz::decodeField(in);
  const double size = sc.threats.battlefield.width();
  sc.uav.start = decodePoint(in, size);
  if (sc.threats.inKillZone(sc.uav.start)) return false;
  sc.uav.headingRad = in.flag() ? NAN : in.in(-std::numbers::pi, std::numbers::pi);
  sc.uav.speed = in.logIn(-2.0, 0.5);
  sc.uav.maxTurnRad = in.in(5.0, 180.0) * std::numbers::pi / 180.0;
  sc.uav.hitRadius = in.logIn(-3.0, 1.5);
  sc.uav.sensingRange = in.flag() ? INFINITY : in.unit() * size;
  sc.sim.dt = in.in(0.1, 30.0);
  sc.sim.timeLimit = 1e6;
  sc.sim.order = in.flag() ? TargetOrder::LeastCost : TargetOrder::Scenario;
  sc.planner.method =
      uav::planner::Method::all()[in.below(4)];  // the built-ins, as the corpus has it
  sc.planner.k = in.unit();
  sc.planner.rrtstar.iterations = 300;
  sc.planner.grid.cellKm = size / 48;
  uav::fuzz::scaleApfToField(sc.planner.apf, size);
  sc.planner.apf.maxTurn = std::min(std::numbers::pi, sc.uav.maxTurnRad * sc.planner.apf.step);
  for (int i = 0, n = 1 + in.below(3); i < n; ++i) {
    TargetSpec t;
    t.id = "T" + std::to_string(i);
    t.position = decodePoint(in, size);
    if (sc.threats.inKillZone(t.position)) return false;
    double at = 0.0;
    for (int m = 0, moves = in.below(4); m < moves; ++m) {
      TargetMove mv;
      at += in.in(0.0, 200.0) * sc.sim.dt;
      mv.atTime = at;
      if (in.flag()) {
        mv.to = decodePoint(in, size);
      } else {
        mv.directionRad = in.in(-std::numbers::pi, std::numbers::pi);
        mv.distance = in.unit() * size;
      }
      t.moves.push_back(mv);
    }
    sc.targets.push_back(t);
  }
  for (int i = 0, n = in.below(5); i < n; ++i) {
    ThreatEvent e;
    e.atTime = in.in(0.0, 300.0) * sc.sim.dt;
    switch (in.below(4)) {
      case 0:
        e.kind = ThreatEvent::Kind::AddRadar;
        e.radar = {"P" + std::to_string(i), decodePoint(in, size), in.in(0.0, 0.2) * size,
                   in.logIn(0.0, 12.0)};
        break;
      case 1:
        e.kind = ThreatEvent::Kind::AddSam;
        e.sam.id = "Q" + std::to_string(i);
        e.sam.position = decodePoint(in, size);
        e.sam.gain = in.in(0.0, 1000.0);
        e.sam.range = in.in(0.0, 0.3) * size;
        break;
      case 2: {
        e.kind = ThreatEvent::Kind::Remove;
        // A threat of the field, a pop-up (perhaps not there yet), or one that never was.
        const int which = in.below(8);
        e.threatId = std::string(1, "RSPQ"[which % 4]) + std::to_string(in.below(8));
        break;
      }
      default:
        e.kind = ThreatEvent::Kind::SetWeight;
        e.k = in.unit();
    }
    sc.events.push_back(e);
  }
  std::stable_sort(sc.events.begin(), sc.events.end(),
                   [](const ThreatEvent& a, const ThreatEvent& b) { return a.atTime < b.atTime; });
  return true;
}

void runAndCheck(const Scenario& sc, std::vector<uint64_t>& hashes) {
  World w(sc);
  const double tol = 1e-9 * std::max(1.0, sc.threats.battlefield.diagonal());
  std::vector<bool> wasHit(sc.targets.size(), false);
  for (int step = 0; step < 300 && !w.done(); ++step) {
    w.step();
    hashes.push_back(w.stateHash());
    if (w.outcome() != Outcome::Destroyed)
      FUZZ_CHECK(w.threats().radarMargin(w.uav().position) >= -tol,
                 "t=%g: the UAV is inside a kill zone (margin %g) and flies on", w.time(),
                 w.threats().radarMargin(w.uav().position));
    for (size_t i = 0; i < wasHit.size(); ++i) {
      const TargetState& t = w.targets()[i];
      if (t.hit && !wasHit[i])
        FUZZ_CHECK((t.position - w.uav().position).norm() <= sc.uav.hitRadius * (1 + 1e-12),
                   "target %zu hit from %g km", i, (t.position - w.uav().position).norm());
      wasHit[i] = t.hit;
    }
  }
  FUZZ_CHECK(w.outcome() == Outcome::Destroyed || w.minRadarMargin() >= -tol,
             "a flown sub-step entered a kill zone (margin %g) and the run did not end there",
             w.minRadarMargin());
  FUZZ_CHECK(w.maxTurnPerKm() <= sc.uav.maxTurnRad + 1e-9, "turned %g rad/km, limit %g",
             w.maxTurnPerKm(), sc.uav.maxTurnRad);
  if (w.outcome() == Outcome::Destroyed)
    FUZZ_CHECK(w.recording().destroyed.has_value(), "destroyed without a record");
  if (w.done() && w.outcome() != Outcome::AllTargetsHit)
    FUZZ_CHECK(!w.recording().outcomeReason.empty(), "ended %s without a reason",
               std::string(toString(w.outcome())).c_str());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ByteReader in(data, size);
  Scenario sc;
  if (!decodeScenario(in, sc)) return 0;
  std::vector<uint64_t> first, second;
  runAndCheck(sc, first);
  runAndCheck(sc, second);
  FUZZ_CHECK(first == second, "two runs of one scenario differ");
  return 0;
}
