#include "team/allocation.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

namespace uav::team {
namespace {

constexpr double kInf = INFINITY;
constexpr int kRuinRounds = 200;
constexpr uint32_t kRuinSeed = 20261223;

}  // namespace

double routeCost(const LegCosts& c, size_t u, const std::vector<size_t>& route) {
  double sum = 0.0;
  size_t from = LegCosts::kStart;
  for (size_t t : route) {
    sum += c.leg(u, from, t);
    from = t;
  }
  return sum;
}

namespace {

double combine(Objective o, double a, double b) {
  return o == Objective::TotalCost ? a + b : std::max(a, b);
}

/// What local search and insertion compare: the objective first, then the team's total cost
/// (so that a makespan plateau still prefers the shorter routes).
struct Key {
  double objective = 0.0;
  double total = 0.0;
  bool operator<(const Key& o) const {
    if (!std::isfinite(objective) || !std::isfinite(o.objective)) return objective < o.objective;
    const double eps = 1e-12 * std::max(1.0, std::abs(o.objective));
    if (objective < o.objective - eps) return true;
    if (objective > o.objective + eps) return false;
    return total < o.total - 1e-12 * std::max(1.0, std::abs(o.total));
  }
};

Key keyOf(const LegCosts& c, Objective o, const std::vector<std::vector<size_t>>& routes) {
  Key k;
  for (size_t u = 0; u < routes.size(); ++u) {
    const double r = routeCost(c, u, routes[u]);
    k.total += r;
    k.objective = o == Objective::TotalCost ? k.total : std::max(k.objective, r);
  }
  return k;
}

void fillUnassigned(Allocation& a, size_t targets) {
  std::vector<char> used(targets, 0);
  for (const auto& r : a.routes)
    for (size_t t : r) used[t] = 1;
  a.unassigned.clear();
  for (size_t t = 0; t < targets; ++t)
    if (!used[t]) a.unassigned.push_back(t);
}

/// The cheapest path of one UAV through every subset of targets (bitmask), ending anywhere.
struct SubsetPaths {
  std::vector<double> best;    ///< per subset: least cost of a path visiting exactly it
  std::vector<int8_t> end;     ///< its last target
  std::vector<int8_t> before;  ///< per (subset, last): the target before last, -1 for none
  size_t n = 0;

  SubsetPaths(const LegCosts& c, size_t u) : n(c.targets()) {
    const size_t count = size_t{1} << n;
    std::vector<double> path(count * n, kInf);
    before.assign(count * n, -1);
    for (size_t j = 0; j < n; ++j) path[(size_t{1} << j) * n + j] = c.leg(u, LegCosts::kStart, j);
    for (size_t s = 1; s < count; ++s) {
      for (size_t j = 0; j < n; ++j) {
        const double here = path[s * n + j];
        if (!(s >> j & 1) || !std::isfinite(here)) continue;
        for (size_t k = 0; k < n; ++k) {
          if (s >> k & 1) continue;
          const size_t next = s | size_t{1} << k;
          const double d = here + c.leg(u, j, k);
          if (d < path[next * n + k]) {
            path[next * n + k] = d;
            before[next * n + k] = static_cast<int8_t>(j);
          }
        }
      }
    }
    best.assign(count, kInf);
    end.assign(count, -1);
    best[0] = 0.0;
    for (size_t s = 1; s < count; ++s)
      for (size_t j = 0; j < n; ++j)
        if (path[s * n + j] < best[s]) {  // strict: ties keep the lowest last target
          best[s] = path[s * n + j];
          end[s] = static_cast<int8_t>(j);
        }
  }

  std::vector<size_t> route(size_t s) const {
    std::vector<size_t> out;
    if (s == 0) return out;
    int j = end[s];
    while (j >= 0) {
      out.push_back(static_cast<size_t>(j));
      const int prev = before[s * n + static_cast<size_t>(j)];
      s &= ~(size_t{1} << j);
      j = prev;
    }
    std::reverse(out.begin(), out.end());
    return out;
  }
};

/// Inserts `t` where the key grows least; false when no UAV can reach it.
bool insertCheapest(const LegCosts& c, Objective o, std::vector<std::vector<size_t>>& routes,
                    size_t t, Key* reached = nullptr) {
  Key best{kInf, kInf};
  size_t bestU = 0, bestAt = 0;
  for (size_t u = 0; u < routes.size(); ++u) {
    for (size_t at = 0; at <= routes[u].size(); ++at) {
      routes[u].insert(routes[u].begin() + static_cast<std::ptrdiff_t>(at), t);
      const Key k = keyOf(c, o, routes);
      routes[u].erase(routes[u].begin() + static_cast<std::ptrdiff_t>(at));
      if (std::isfinite(k.objective) && k < best) {
        best = k;
        bestU = u;
        bestAt = at;
      }
    }
  }
  if (!std::isfinite(best.objective)) return false;
  routes[bestU].insert(routes[bestU].begin() + static_cast<std::ptrdiff_t>(bestAt), t);
  if (reached) *reached = best;
  return true;
}

/// Inserts `targets`, each round the one (of those left, in their order on ties) whose
/// cheapest insertion leaves the least key, until none left can be inserted; returns those.
std::vector<size_t> insertAllCheapest(const LegCosts& c, Objective o,
                                      std::vector<std::vector<size_t>>& routes,
                                      std::vector<size_t> targets) {
  while (!targets.empty()) {
    Key best{kInf, kInf};
    size_t bestIndex = targets.size();
    std::vector<std::vector<size_t>> bestRoutes;
    for (size_t i = 0; i < targets.size(); ++i) {
      std::vector<std::vector<size_t>> attempt = routes;
      Key k;
      if (insertCheapest(c, o, attempt, targets[i], &k) && k < best) {
        best = k;
        bestIndex = i;
        bestRoutes = std::move(attempt);
      }
    }
    if (bestIndex == targets.size()) break;
    routes = std::move(bestRoutes);
    targets.erase(targets.begin() + static_cast<std::ptrdiff_t>(bestIndex));
  }
  return targets;
}

/// One improving move (a target moved to its best place, or two targets swapped), or false.
bool improveOnce(const LegCosts& c, Objective o, std::vector<std::vector<size_t>>& routes) {
  const Key now = keyOf(c, o, routes);
  for (size_t u = 0; u < routes.size(); ++u) {
    for (size_t i = 0; i < routes[u].size(); ++i) {
      std::vector<std::vector<size_t>> trial = routes;
      const size_t t = trial[u][i];
      trial[u].erase(trial[u].begin() + static_cast<std::ptrdiff_t>(i));
      Key k;
      if (insertCheapest(c, o, trial, t, &k) && k < now) {
        routes = std::move(trial);
        return true;
      }
    }
  }
  // A stretch of one route flown the other way round (2-opt).
  for (size_t u = 0; u < routes.size(); ++u)
    for (size_t i = 0; i + 1 < routes[u].size(); ++i)
      for (size_t j = i + 2; j <= routes[u].size(); ++j) {
        auto first = routes[u].begin() + static_cast<std::ptrdiff_t>(i);
        auto last = routes[u].begin() + static_cast<std::ptrdiff_t>(j);
        std::reverse(first, last);
        if (keyOf(c, o, routes) < now) return true;
        std::reverse(first, last);
      }
  // Two UAVs trading the tails of their routes (after any place of each, "2-opt*"): a faster
  // or nearer UAV taking over a chain of targets, which no move of one target reaches; with
  // whole routes as tails, two UAVs trading their routes.
  for (size_t u = 0; u < routes.size(); ++u)
    for (size_t v = 0; v < routes.size(); ++v) {
      if (u == v) continue;
      for (size_t i = 0; i <= routes[u].size(); ++i)
        for (size_t j = 0; j <= routes[v].size(); ++j) {
          if (i == routes[u].size() && j == routes[v].size()) continue;  // nothing traded
          std::vector<std::vector<size_t>> trial = routes;
          trial[u].assign(routes[u].begin(), routes[u].begin() + static_cast<std::ptrdiff_t>(i));
          trial[u].insert(trial[u].end(), routes[v].begin() + static_cast<std::ptrdiff_t>(j),
                          routes[v].end());
          trial[v].assign(routes[v].begin(), routes[v].begin() + static_cast<std::ptrdiff_t>(j));
          trial[v].insert(trial[v].end(), routes[u].begin() + static_cast<std::ptrdiff_t>(i),
                          routes[u].end());
          if (keyOf(c, o, trial) < now) {
            routes = std::move(trial);
            return true;
          }
        }
    }
  for (size_t u = 0; u < routes.size(); ++u)
    for (size_t i = 0; i < routes[u].size(); ++i)
      for (size_t v = u; v < routes.size(); ++v)
        for (size_t j = v == u ? i + 1 : 0; j < routes[v].size(); ++j) {
          std::swap(routes[u][i], routes[v][j]);
          if (keyOf(c, o, routes) < now) return true;
          std::swap(routes[u][i], routes[v][j]);
        }
  return false;
}

}  // namespace

std::string_view toString(Objective o) {
  return o == Objective::TotalCost ? "total_cost" : "makespan";
}

LegCosts::LegCosts(size_t uavs, size_t targets)
    : uavs_(uavs), targets_(targets), cost_(uavs * (targets + 1) * targets, kInf) {}

double evaluate(const LegCosts& costs, Objective objective,
                const std::vector<std::vector<size_t>>& routes) {
  double value = 0.0;
  for (size_t u = 0; u < routes.size(); ++u)
    value = combine(objective, value, routeCost(costs, u, routes[u]));
  return value;
}

Allocation allocateExact(const LegCosts& costs, Objective objective) {
  const size_t n = costs.targets(), m = costs.uavs();
  if (n > kExactMaxTargets)
    throw std::invalid_argument("allocateExact: " + std::to_string(n) + " targets, at most " +
                                std::to_string(kExactMaxTargets));
  Allocation out;
  out.routes.assign(m, {});
  const size_t count = size_t{1} << n;
  std::vector<SubsetPaths> paths;
  paths.reserve(m);
  for (size_t u = 0; u < m; ++u) paths.emplace_back(costs, u);
  // covered[k][s]: the best objective of the first k UAVs serving exactly the targets s;
  // share[k][s]: the subset the k-th UAV takes there.
  std::vector<std::vector<double>> covered(m + 1, std::vector<double>(count, kInf));
  std::vector<std::vector<uint32_t>> share(m + 1, std::vector<uint32_t>(count, 0));
  covered[0][0] = 0.0;
  for (size_t k = 1; k <= m; ++k) {
    const SubsetPaths& p = paths[k - 1];
    for (size_t s = 0; s < count; ++s) {
      // Every subset t of s, s itself first, the empty set last (ties: the larger share).
      for (size_t t = s;; t = (t - 1) & s) {
        const double rest = covered[k - 1][s & ~t];
        if (std::isfinite(rest) && std::isfinite(p.best[t])) {
          const double v = combine(objective, rest, p.best[t]);
          if (v < covered[k][s]) {
            covered[k][s] = v;
            share[k][s] = static_cast<uint32_t>(t);
          }
        }
        if (t == 0) break;
      }
    }
  }
  // As many targets as can be served, then the least objective (ties: the lowest mask).
  size_t chosen = 0;
  for (size_t s = 1; s < count; ++s) {
    if (!std::isfinite(covered[m][s])) continue;
    const int a = std::popcount(s), b = std::popcount(chosen);
    if (a > b || (a == b && covered[m][s] < covered[m][chosen])) chosen = s;
  }
  out.value = covered[m][chosen];
  for (size_t k = m, s = chosen; k >= 1; --k) {
    const size_t t = share[k][s];
    out.routes[k - 1] = paths[k - 1].route(t);
    s &= ~t;
  }
  fillUnassigned(out, n);
  return out;
}

Allocation allocateFast(const LegCosts& costs, Objective objective) {
  const size_t n = costs.targets(), m = costs.uavs();
  Allocation out;
  out.routes.assign(m, {});
  // Cheapest insertion of every target (ties: the lowest index); what no UAV can reach stays out.
  std::vector<size_t> all(n);
  for (size_t t = 0; t < n; ++t) all[t] = t;
  const size_t placedCount = n - insertAllCheapest(costs, objective, out.routes, all).size();
  // Local search; each move lowers the key, so it ends; the cap only bounds the time.
  auto polish = [&](std::vector<std::vector<size_t>>& routes) {
    for (int round = 0; round < 10000 && improveOnce(costs, objective, routes); ++round) {
    }
  };
  polish(out.routes);
  // Ruin and recreate: a few targets taken out at random and put back by cheapest insertion,
  // kept when the key drops; a local optimum of single moves is left this way. Seeded: the
  // same costs give the same answer.
  std::mt19937 rng(kRuinSeed);
  Key best = keyOf(costs, objective, out.routes);
  for (int round = 0; round < kRuinRounds && placedCount >= 2; ++round) {
    std::vector<std::vector<size_t>> trial = out.routes;
    const size_t ruin = std::min(placedCount, 2 + rng() % std::max<size_t>(1, placedCount / 2));
    std::vector<size_t> removed;
    for (size_t r = 0; r < ruin; ++r) {
      size_t pick = rng() % (placedCount - r);  // the pick-th target still in a route
      for (auto& route : trial) {
        if (pick < route.size()) {
          removed.push_back(route[pick]);
          route.erase(route.begin() + static_cast<std::ptrdiff_t>(pick));
          break;
        }
        pick -= route.size();
      }
    }
    // A target that cannot go back (legs it needs are impossible) spoils the round.
    if (!insertAllCheapest(costs, objective, trial, removed).empty()) continue;
    const Key k = keyOf(costs, objective, trial);
    if (k < best) {
      best = k;
      out.routes = std::move(trial);
    }
  }
  polish(out.routes);
  out.value = m == 0 ? 0.0 : evaluate(costs, objective, out.routes);
  fillUnassigned(out, n);
  return out;
}

Allocation allocate(const LegCosts& costs, Objective objective) {
  return costs.targets() <= kAutoExactTargets ? allocateExact(costs, objective)
                                              : allocateFast(costs, objective);
}

}  // namespace uav::team
