#include "team/separation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace uav::team {
namespace {

using planner::Vec2;

/// The track's position at t (t within its span), straight between samples; `at` is a cursor
/// that only moves forward.
Vec2 positionAt(const TimedTrack& track, double t, size_t& at) {
  while (at + 1 < track.size() && track[at + 1].timeS < t) ++at;
  if (at + 1 >= track.size()) return track.back().position;
  const TimedPoint& p = track[at];
  const TimedPoint& q = track[at + 1];
  const double span = q.timeS - p.timeS;
  const double f = span > 0.0 ? (t - p.timeS) / span : 1.0;
  return p.position + std::clamp(f, 0.0, 1.0) * (q.position - p.position);
}

void checkOrder(const TimedTrack& track, size_t index) {
  for (size_t i = 1; i < track.size(); ++i)
    if (!(track[i].timeS >= track[i - 1].timeS))
      throw std::invalid_argument("checkSeparation: track " + std::to_string(index) +
                                  " has samples out of time order at sample " + std::to_string(i));
}

/// Two tracks over [t0, t1], where both fly straight: their relative position is r0 + s v for
/// s in [0, t1 - t0]. The closest approach, and the sub-span where |r| < d (empty: lo > hi).
struct Piece {
  double closest, closestAt, lo, hi;
};

Piece piece(const Vec2& r0, const Vec2& r1, double t0, double t1, double d) {
  const double span = t1 - t0;
  const Vec2 v = span > 0.0 ? Vec2((r1 - r0) / span) : Vec2(Vec2::Zero());
  const double vv = v.squaredNorm();
  const double s = vv > 0.0 ? std::clamp(-r0.dot(v) / vv, 0.0, span) : 0.0;
  Piece out{(r0 + s * v).norm(), t0 + s, 1.0, 0.0};
  // |r0 + s v|^2 < d^2: vv s^2 + 2 (r0.v) s + |r0|^2 - d^2 < 0.
  const double b = r0.dot(v), c = r0.squaredNorm() - d * d;
  if (vv <= 0.0) {
    if (c < 0.0) out.lo = t0, out.hi = t1;
    return out;
  }
  const double disc = b * b - vv * c;
  if (disc <= 0.0) return out;
  const double root = std::sqrt(disc);
  const double s0 = std::max(0.0, (-b - root) / vv), s1 = std::min(span, (-b + root) / vv);
  if (s0 < s1) out.lo = t0 + s0, out.hi = t0 + s1;
  return out;
}

}  // namespace

SeparationReport checkSeparation(const std::vector<TimedTrack>& tracks, double minSeparationKm) {
  for (size_t i = 0; i < tracks.size(); ++i) checkOrder(tracks[i], i);
  SeparationReport report;
  for (size_t a = 0; a < tracks.size(); ++a)
    for (size_t b = a + 1; b < tracks.size(); ++b) {
      const TimedTrack& p = tracks[a];
      const TimedTrack& q = tracks[b];
      if (p.empty() || q.empty()) continue;
      const double from = std::max(p.front().timeS, q.front().timeS);
      const double to = std::min(p.back().timeS, q.back().timeS);
      if (from > to) continue;  // never in the air together
      // Every sample time of either track within [from, to]: straight pieces of both.
      std::vector<double> times{from, to};
      for (const TimedTrack* t : {&p, &q})
        for (const TimedPoint& s : *t)
          if (s.timeS > from && s.timeS < to) times.push_back(s.timeS);
      std::sort(times.begin(), times.end());
      times.erase(std::unique(times.begin(), times.end()), times.end());
      size_t atP = 0, atQ = 0;
      Vec2 r0 = positionAt(q, times[0], atQ) - positionAt(p, times[0], atP);
      auto consider = [&](const Piece& k) {
        if (k.closest < report.minimumKm) {
          report.minimumKm = k.closest;
          report.minimumAtS = k.closestAt;
          report.a = a;
          report.b = b;
        }
        if (k.lo > k.hi) return;
        std::vector<SeparationConflict>& list = report.conflicts;
        if (!list.empty() && list.back().a == a && list.back().b == b &&
            list.back().toS >= k.lo) {  // the conflict goes on into this piece
          list.back().toS = k.hi;
          if (k.closest < list.back().closestKm) {
            list.back().closestKm = k.closest;
            list.back().closestAtS = k.closestAt;
          }
        } else {
          list.push_back({a, b, k.lo, k.hi, k.closest, k.closestAt});
        }
      };
      if (times.size() == 1) consider(piece(r0, r0, from, from, minSeparationKm));
      for (size_t i = 1; i < times.size(); ++i) {
        const Vec2 r1 = positionAt(q, times[i], atQ) - positionAt(p, times[i], atP);
        consider(piece(r0, r1, times[i - 1], times[i], minSeparationKm));
        r0 = r1;
      }
    }
  return report;
}

}  // namespace uav::team
