#pragma once
// A test oracle: the exact shortest path among discs in a rectangle (the k = 0 optimum), by
// the tangent visibility graph. Shortest paths among discs consist of segments tangent to the
// circles (or ending at the start and goal) and arcs of the circles between tangent points;
// Dijkstra over all of them gives the length of the shortest safe path (touching allowed).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <vector>

#include "planner/geometry.h"
#include "planner/threat_field.h"

namespace uav::planner::testing {

/// Length of the shortest path from s to g that never enters a kill disc (touching allowed) and
/// stays in the battlefield, km; infinity when there is none. O(n^3) for n radars: small fields.
inline double shortestSafeLength(const ThreatField& f, const Vec2& s, const Vec2& g) {
  struct Node {
    Vec2 p;
    int disc;      // -1 for s and g
    double angle;  // on the disc
  };
  std::vector<Node> nodes{{s, -1, 0}, {g, -1, 0}};
  struct Edge {
    int a, b;
    double w;
  };
  std::vector<Edge> edges;
  const auto& R = f.radars;
  const double eps = 1e-9 * std::max(1.0, f.battlefield.diagonal());
  auto inRect = [&](const Vec2& p) {
    return p.x() >= f.battlefield.min.x() - eps && p.x() <= f.battlefield.max.x() + eps &&
           p.y() >= f.battlefield.min.y() - eps && p.y() <= f.battlefield.max.y() + eps;
  };
  auto segmentFree = [&](const Vec2& a, const Vec2& b) {
    if (!inRect(a) || !inRect(b)) return false;
    for (const Radar& r : R)
      if (distancePointSegment(a, b, r.position) <
          r.killRadius - 1e-7 * std::max(1.0, r.killRadius))
        return false;
    return true;
  };
  auto addNode = [&](const Vec2& p, int disc) {
    const Vec2 d = p - R[disc].position;
    nodes.push_back({p, disc, std::atan2(d.y(), d.x())});
    return static_cast<int>(nodes.size()) - 1;
  };
  auto tryEdge = [&](int a, int b) {
    if (segmentFree(nodes[a].p, nodes[b].p))
      edges.push_back({a, b, (nodes[a].p - nodes[b].p).norm()});
  };
  if (segmentFree(s, g)) edges.push_back({0, 1, (s - g).norm()});
  // Point-to-disc tangents.
  for (int pi = 0; pi < 2; ++pi) {
    const Vec2 p = nodes[pi].p;
    for (size_t j = 0; j < R.size(); ++j) {
      const Vec2 d = p - R[j].position;
      const double dist = d.norm(), r = R[j].killRadius;
      if (dist <= r) continue;
      const double phi = std::atan2(d.y(), d.x()), a = std::acos(r / dist);
      for (double sgn : {1.0, -1.0}) {
        const double t = phi + sgn * a;
        const int n =
            addNode(R[j].position + r * Vec2(std::cos(t), std::sin(t)), static_cast<int>(j));
        tryEdge(pi, n);
      }
    }
  }
  // Disc-to-disc bitangents (outer always, inner when the discs are apart).
  for (size_t i = 0; i < R.size(); ++i) {
    for (size_t j = i + 1; j < R.size(); ++j) {
      const Vec2 c1 = R[i].position, c2 = R[j].position;
      const double r1 = R[i].killRadius, r2 = R[j].killRadius;
      const Vec2 d = c2 - c1;
      const double dist = d.norm();
      if (dist <= std::abs(r1 - r2)) continue;
      const double base = std::atan2(d.y(), d.x());
      // Outer: the normal n at angle base +- acos((r1 - r2) / dist): points c1 + r1 n, c2 + r2 n.
      const double ao = std::acos((r1 - r2) / dist);
      for (double sgn : {1.0, -1.0}) {
        const Vec2 n(std::cos(base + sgn * ao), std::sin(base + sgn * ao));
        tryEdge(addNode(c1 + r1 * n, static_cast<int>(i)),
                addNode(c2 + r2 * n, static_cast<int>(j)));
      }
      if (dist > r1 + r2) {
        const double ai = std::acos((r1 + r2) / dist);
        for (double sgn : {1.0, -1.0}) {
          const Vec2 n(std::cos(base + sgn * ai), std::sin(base + sgn * ai));
          tryEdge(addNode(c1 + r1 * n, static_cast<int>(i)),
                  addNode(c2 - r2 * n, static_cast<int>(j)));
        }
      }
    }
  }
  // Arcs between angularly consecutive tangent points of each circle, where the arc is free.
  for (size_t j = 0; j < R.size(); ++j) {
    std::vector<int> on;
    for (int n = 2; n < static_cast<int>(nodes.size()); ++n)
      if (nodes[n].disc == static_cast<int>(j)) on.push_back(n);
    std::sort(on.begin(), on.end(), [&](int a, int b) { return nodes[a].angle < nodes[b].angle; });
    for (size_t k = 0; k < on.size(); ++k) {
      const int a = on[k], b = on[(k + 1) % on.size()];
      double sweep = nodes[b].angle - nodes[a].angle;
      if (sweep < 0) sweep += 2 * std::numbers::pi;
      if (on.size() == 1) sweep = 0;
      bool free = true;
      const double r = R[j].killRadius;
      for (int q = 0; q <= 32 && free; ++q) {
        const double t = nodes[a].angle + sweep * q / 32.0;
        const Vec2 p = R[j].position + r * Vec2(std::cos(t), std::sin(t));
        if (!inRect(p)) free = false;
        for (size_t o = 0; o < R.size() && free; ++o)
          if (o != j && (p - R[o].position).norm() < R[o].killRadius) free = false;
      }
      if (free) edges.push_back({a, b, r * sweep});
    }
  }
  std::vector<std::vector<std::pair<int, double>>> adj(nodes.size());
  for (const Edge& e : edges) {
    adj[e.a].push_back({e.b, e.w});
    adj[e.b].push_back({e.a, e.w});
  }
  std::vector<double> dist(nodes.size(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  dist[0] = 0;
  heap.push({0, 0});
  while (!heap.empty()) {
    const auto [d, v] = heap.top();
    heap.pop();
    if (d > dist[v]) continue;
    for (const auto& [to, w] : adj[v])
      if (d + w < dist[to]) {
        dist[to] = d + w;
        heap.push({dist[to], to});
      }
  }
  return dist[1];
}

}  // namespace uav::planner::testing
