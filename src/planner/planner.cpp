#include "planner/planner.h"

#include <chrono>

#include "planner/corridor/corridor_graph.h"
#include "planner/fine_cost.h"
#include "planner/method_registry.h"
#include "planner/parallel_for.h"
#include "planner/roadmap/threat_region.h"
#include "planner/roadmap/voronoi_updater.h"

namespace uav::planner {
Planner::Planner(ThreatField field, PlannerParams params)
    : field_(std::move(field)), params_(params), index_(field_, params_.apf.rho0), sums_(field_) {
  build();
}

void Planner::build() {
  voronoi_ = std::make_unique<VoronoiUpdater>(field_);
  roadmap_ = &voronoi_->roadmap();
  const VoronoiRoadmap& map = voronoi_->roadmap();
  edgeCosts_.assign(map.edges.size(), CostParts{});
  if (sums_.exact()) {
    // The paper's loops as they always were: its fields' numbers stay bit for bit.
    for (size_t i = 0; i < edgeCosts_.size(); ++i) {
      const RoadmapEdge& e = map.edges[i];
      edgeCosts_[i] = segmentCost(field_, map.edgeStart(e), map.edgeEnd(e));
    }
  } else {
    parallelFor(edgeCosts_.size(), 0, [&](size_t i) {
      const RoadmapEdge& e = map.edges[i];
      edgeCosts_[i] = segmentCost(sums_, index_, map.edgeStart(e), map.edgeEnd(e));
    });
  }
  Polyline sites;
  for (size_t i = 0; i < field_.threatCount(); ++i) sites.push_back(field_.threatPosition(i));
  hull_ = convexHull(std::move(sites));
  changesInPlace_ = 0;
  finishUpdate();
}

void Planner::rebuild() {
  index_ = ThreatIndex(field_, params_.apf.rho0);
  sums_ = ThreatSums(field_);
  build();
}

void Planner::finishUpdate() {
  double safeLength = 0.0;
  safeEdgeCount_ = 0;
  for (const CostParts& c : edgeCosts_) {
    if (!c.lethal) {
      safeLength += c.fuel;
      ++safeEdgeCount_;
    }
  }
  if (params_.connectorPiece > 0.0) {
    pieceLength_ = params_.connectorPiece;
  } else if (safeEdgeCount_ > 0) {
    pieceLength_ = safeLength / static_cast<double>(safeEdgeCount_);
  } else {
    pieceLength_ = 100.0;
  }
  {
    std::lock_guard<std::mutex> lock(corridorsLock_);
    corridors_.reset();
  }
  setWeight(params_.k);
}

Planner::~Planner() = default;

bool Planner::insideThreatRegion(const Vec2& p) const {
  return field_.battlefield.contains(p) && insideConvex(hull_, p);
}

const CorridorGraph& Planner::corridors() const {
  std::lock_guard<std::mutex> lock(corridorsLock_);
  if (!corridors_)
    corridors_ = std::make_unique<CorridorGraph>(field_, pieceLength_, params_.refined);
  return *corridors_;
}

void Planner::setWeight(double k) {
  params_.k = k;
  const VoronoiRoadmap& map = roadmap();
  std::vector<std::pair<uint32_t, uint32_t>> ends;
  std::vector<double> weights;
  ends.reserve(map.edges.size());
  weights.reserve(map.edges.size());
  for (size_t i = 0; i < map.edges.size(); ++i) {
    ends.emplace_back(map.edges[i].a, map.edges[i].b);
    weights.push_back(edgeCosts_[i].weighted(k));  // lethal edges are infinite: left out
  }
  graph_ = Graph(static_cast<uint32_t>(map.nodes.size()), ends, weights);
}

Plan Planner::plan(const PlanRequest& request) const {
  return plan(params_.method, request);
}

Plan Planner::plan(Method method, const PlanRequest& request) const {
  const auto t0 = std::chrono::steady_clock::now();
  Plan plan = method.entry().plan(*this, request);
  plan.method = method;
  plan.k = params_.k;
  plan.startInsideThreatRegion = insideThreatRegion(request.start);
  plan.goalInsideThreatRegion = insideThreatRegion(request.goal);
  plan.planningMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (request.yardstick) addFineCost(costModel(), pieceLength_, plan);
  return plan;
}

}  // namespace uav::planner
