#include "planner/cost/edge_cost.h"

#include <array>
#include <cmath>

namespace uav::planner {

CostParts segmentCost(const ThreatField& field, const Vec2& a, const Vec2& b) {
  CostParts c;
  const Vec2 ab = b - a;
  c.fuel = ab.norm();
  c.lethal = field.radarMargin(a, b) <= 0.0;

  double radarSum = 0.0;
  for (const Radar& r : field.radars) {
    // d > 0 unless lethal (r0 > 0) or r0 == 0 on the radar
    for (double f : kSampleFractions) radarSum += radarTerm(r, a + f * ab);
  }
  c.radar = c.fuel / 3.0 * radarSum;
  if (!std::isfinite(c.radar)) c.lethal = true;  // a sample exactly on a radar of r0 = 0

  for (const SamSite& s : field.sams) {
    for (double f : kSampleFractions) c.sam += samTerm(s, a + f * ab);
  }
  return c;
}

CostParts segmentCost(const ThreatSums& sums, const ThreatIndex& index, const Vec2& a,
                      const Vec2& b) {
  CostParts c;
  const Vec2 ab = b - a;
  c.fuel = ab.norm();
  c.lethal = index.lethal(a, b);
  std::array<Vec2, 3> q;
  for (int i = 0; i < 3; ++i) q[i] = a + kSampleFractions[i] * ab;
  std::array<double, 3> radar{}, sam{};
  sums.samples(q, radar, sam);
  double radarSum = 0.0;
  for (int i = 0; i < 3; ++i) {
    radarSum += radar[i];
    c.sam += sam[i];
  }
  c.radar = c.fuel / 3.0 * radarSum;
  if (!std::isfinite(c.radar)) c.lethal = true;
  return c;
}

CostParts polylineCost(const ThreatField& field, const Polyline& line, double pieceLength) {
  return polylineCost(field, ThreatIndex(field, 0.0), line, pieceLength);
}

CostParts polylineCost(const ThreatField& field, const ThreatIndex& index, const Polyline& line,
                       double pieceLength) {
  return polylineCost(CostModel{field}, index, line, pieceLength);
}

CostParts polylineCost(const CostModel& model, const ThreatIndex& index, const Polyline& line,
                       double pieceLength) {
  CostParts total;
  if (line.size() < 2) return total;
  const double length = polylineLength(line);
  const int pieces = ceilCount(length / std::max(pieceLength, 1e-9), 1, 1 << 30);
  const double each = length / pieces;

  // Walk the polyline, emitting the chord of every piece of arc length `each`.
  Vec2 pieceStart = line.front();
  double acc = 0.0;  // arc length covered inside the current piece
  int emitted = 0;
  for (size_t i = 1; i < line.size(); ++i) {
    Vec2 p = line[i - 1];
    double segLeft = (line[i] - p).norm();
    const Vec2 dir = segLeft > 0.0 ? Vec2((line[i] - p) / segLeft) : Vec2(0.0, 0.0);
    while (emitted < pieces - 1 && acc + segLeft >= each) {
      const double take = each - acc;
      p += take * dir;
      segLeft -= take;
      CostParts piece = model.segment(pieceStart, p);
      piece.fuel = each;  // arc length, not chord: fuel is what is flown
      total += piece;
      pieceStart = p;
      acc = 0.0;
      ++emitted;
    }
    acc += segLeft;
  }
  CostParts last = model.segment(pieceStart, line.back());
  last.fuel = length - each * (pieces - 1);
  total += last;
  // The chords may cut corners of the flown steps: lethal is decided on every real step.
  total.lethal = index.lethal(line);
  return total;
}

}  // namespace uav::planner
