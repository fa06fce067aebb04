// The Planner: one field's shared parts built (the roadmap, its edge costs, the index, the
// graph), plans asked of the method registry, and threat changes applied (a rebuild on small
// fields, in place at scale).
#include "planner/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <thread>

#include "planner/corridor/corridor_graph.h"
#include "planner/fine_cost.h"
#include "planner/method_registry.h"
#include "planner/parallel_for.h"
#include "planner/roadmap/edge_buckets.h"
#include "planner/roadmap/threat_region.h"
#include "planner/roadmap/voronoi_updater.h"

namespace uav::planner {
Planner::Planner(ThreatField field, PlannerParams params)
    : field_(std::move(field)),
      params_(params),
      index_(ThreatField{}, params_.apf.rho0),
      sums_(ThreatField{}) {
  build();
}

void Planner::buildSumsAndDiagram() {
  // The threat sums, the Voronoi diagram and the threat index depend on the field alone. At
  // scale, where the first two take tens to hundreds of milliseconds and the index a tenth of
  // that, they are built side by side (the index beside whichever ends first); the result is
  // the same either way.
  auto indexOfField = [this] { return ThreatIndex(field_, params_.apf.rho0); };
#ifndef UAVSIM_SINGLE_THREADED
  if (field_.threatCount() > ThreatSumOptions{}.exactUpTo &&
      std::thread::hardware_concurrency() > 1) {
    std::future<ThreatSums> sums =
        std::async(std::launch::async, [this] { return ThreatSums(field_); });
    std::future<ThreatIndex> index = std::async(std::launch::async, indexOfField);
    voronoi_ = std::make_unique<VoronoiUpdater>(field_);  // should this throw, ~future waits
    sums_ = sums.get();
    index_ = index.get();
    return;
  }
#endif
  index_ = indexOfField();
  sums_ = ThreatSums(field_);
  voronoi_ = std::make_unique<VoronoiUpdater>(field_);
}

void Planner::build() {
  buildSumsAndDiagram();
  roadmap_ = &voronoi_->roadmap();
  const VoronoiRoadmap& map = voronoi_->roadmap();
  edgeCosts_.assign(map.edges.size(), CostParts{});
  forgetReached();
  if (sums_.exact()) {
    // The paper's loops as they always were: its fields' numbers stay bit for bit.
    for (size_t i = 0; i < edgeCosts_.size(); ++i)
      edgeCosts_[i] = costEdge(static_cast<uint32_t>(i));
  } else if (costsWhenReached()) {
    // Only the kill-zone tests now (the safe edges' tally and the connectors' candidates need
    // them all): a twentieth of the costs' time. The threat sums wait for a search.
    costed_ = std::make_unique<std::atomic<uint8_t>[]>(edgeCosts_.size());
    edgeLethal_.assign(edgeCosts_.size(), 0);
    parallelFor(edgeCosts_.size(), 0, [&](size_t i) {
      const RoadmapEdge& e = map.edges[i];
      edgeLethal_[i] = index_.lethal(map.edgeStart(e), map.edgeEnd(e));
    });
    costedCount_.store(0, std::memory_order_relaxed);
    allCosted_.store(false, std::memory_order_release);
  } else {
    parallelFor(edgeCosts_.size(), 0,
                [&](size_t i) { edgeCosts_[i] = costEdge(static_cast<uint32_t>(i)); });
  }
  Polyline sites;
  for (size_t i = 0; i < field_.threatCount(); ++i) sites.push_back(field_.threatPosition(i));
  hull_ = convexHull(std::move(sites));
  changesInPlace_ = 0;
  buckets_.reset();
  finishBuild();
}

namespace {

double pieceLengthOf(const PlannerParams& params, double safeLength, size_t safeEdges) {
  if (params.connectorPiece > 0.0) return params.connectorPiece;
  if (safeEdges > 0) return safeLength / static_cast<double>(safeEdges);
  return 100.0;
}

}  // namespace

void Planner::finishBuild() {
  safeLength_ = 0.0;
  safeEdgeCount_ = 0;
  const VoronoiRoadmap& map = roadmap();
  if (allCosted_.load(std::memory_order_acquire)) {
    for (const CostParts& c : edgeCosts_) tallyIn(c);
  } else {
    // What the tally reads of a cost, from the build's tests: its fuel is the same length, and
    // with every kill radius above 0 a lethal edge is one the kill-zone test finds (an infinite
    // radar term needs a sample point on a radar).
    for (size_t i = 0; i < map.edges.size(); ++i) {
      const RoadmapEdge& e = map.edges[i];
      CostParts c;
      c.fuel = (map.edgeEnd(e) - map.edgeStart(e)).norm();
      c.lethal = edgeLethal_[i] != 0;
      tallyIn(c);
    }
  }
  pieceLength_ = pieceLengthOf(params_, safeLength_, safeEdgeCount_);
  {
    std::lock_guard<std::mutex> lock(corridorsLock_);
    corridors_.reset();
  }
  if (allCosted_.load(std::memory_order_acquire)) {
    weighGraph();
  } else {
    topology_.assign(static_cast<uint32_t>(map.nodes.size()), edgeEnds(),
                     std::vector<double>(map.edges.size(), 0.0));
  }
}

bool Planner::costsWhenReached() const {
  if (params_.edgeCosting != EdgeCosting::WhenReached || sums_.exact()) return false;
  return std::all_of(field_.radars.begin(), field_.radars.end(),
                     [](const Radar& r) { return r.killRadius > 0.0; });
}

CostParts Planner::costEdge(uint32_t i) const {
  const VoronoiRoadmap& map = roadmap();
  const RoadmapEdge& e = map.edges[i];
  if (sums_.exact()) return segmentCost(field_, map.edgeStart(e), map.edgeEnd(e));
  return segmentCost(sums_, index_, map.edgeStart(e), map.edgeEnd(e));
}

CostParts Planner::edgeCost(uint32_t i) const {
  if (allCosted_.load(std::memory_order_acquire) || costed_[i].load(std::memory_order_acquire))
    return edgeCosts_[i];
  const CostParts c = costEdge(i);  // outside the lock: two threads may cost an edge, alike
  std::lock_guard<std::mutex> lock(costingLock_);
  if (costed_[i].load(std::memory_order_relaxed) == 0) {
    edgeCosts_[i] = c;
    costed_[i].store(1, std::memory_order_release);
    costedCount_.fetch_add(1, std::memory_order_relaxed);
  }
  return c;
}

size_t Planner::costedEdgeCount() const {
  return allCosted_.load(std::memory_order_acquire) ? edgeCosts_.size()
                                                    : costedCount_.load(std::memory_order_relaxed);
}

const std::vector<CostParts>& Planner::edgeCosts() const {
  costAllEdges();
  return edgeCosts_;
}

const Graph& Planner::graph() const {
  costAllEdges();
  return graph_;
}

void Planner::costAllEdges() const {
  if (allCosted_.load(std::memory_order_acquire)) return;
  std::lock_guard<std::mutex> lock(costingLock_);
  if (allCosted_.load(std::memory_order_relaxed)) return;
  // Searches on other threads read only edges flagged costed (never written again) and the
  // topology; edgeCost's writers wait for the lock.
  parallelFor(edgeCosts_.size(), 0, [&](size_t i) {
    if (costed_[i].load(std::memory_order_acquire) != 0) return;
    edgeCosts_[i] = costEdge(static_cast<uint32_t>(i));
    costed_[i].store(1, std::memory_order_release);
  });
  weighGraph();
  allCosted_.store(true, std::memory_order_release);
}

void Planner::forgetReached() {
  costed_.reset();
  edgeLethal_.clear();
  topology_ = Graph{0, {}, {}};
  allCosted_.store(true, std::memory_order_release);
}

std::vector<ShortestPath> Planner::searchRoadmap(const std::vector<Source>& sources,
                                                 const std::vector<uint32_t>& targets,
                                                 const std::vector<double>& targetExtra) const {
  if (allCosted_.load(std::memory_order_acquire))
    return dijkstra(graph_, sources, targets, targetExtra);
  const double k = params_.k;
  const size_t allAt = static_cast<size_t>(kReachedShareBeforeAll * double(edgeCosts_.size()));
  return dijkstraWith(
      topology_,
      [&](const Graph::Arc& a) {
        // The rest at once when this search has gone far (every cost the same bits either way).
        if (costedCount_.load(std::memory_order_relaxed) > allAt) costAllEdges();
        return edgeCost(a.edge).weighted(k);
      },
      sources, targets, targetExtra);
}

void Planner::finishChange(const std::vector<char>& touched) {
  pieceLength_ = pieceLengthOf(params_, safeLength_, safeEdgeCount_);
  {
    std::lock_guard<std::mutex> lock(corridorsLock_);
    corridors_.reset();
  }
  const VoronoiRoadmap& map = roadmap();
  const auto edges = static_cast<uint32_t>(map.edges.size());
  const auto changed =
      static_cast<size_t>(edges - std::count(touched.begin(), touched.begin() + edges, char{0}));
  if (changed > edges / 2) {  // a SAM site's change: every edge (a rebuild is quicker)
    setWeight(params_.k);
    return;
  }
  std::vector<Graph::EdgeUpdate> updates;
  updates.reserve(changed);
  for (uint32_t i = 0; i < edges; ++i) {
    if (touched[i])
      updates.push_back({i, map.edges[i].a, map.edges[i].b, edgeCosts_[i].weighted(params_.k)});
  }
  graph_.patch(static_cast<uint32_t>(map.nodes.size()), edges, std::move(updates));
}

void Planner::tallyOut(const CostParts& c) {
  if (c.lethal) return;
  safeLength_ -= c.fuel;
  --safeEdgeCount_;
}

void Planner::tallyIn(const CostParts& c) {
  if (c.lethal) return;
  safeLength_ += c.fuel;
  ++safeEdgeCount_;
}

EdgeBuckets& Planner::buckets() {
  if (!buckets_) buckets_ = std::make_unique<EdgeBuckets>(roadmap(), edgeCosts_);
  return *buckets_;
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
  if (allCosted_.load(std::memory_order_acquire)) weighGraph();  // else searches weigh as they go
}

const std::vector<std::pair<uint32_t, uint32_t>>& Planner::edgeEnds() const {
  const VoronoiRoadmap& map = roadmap();
  graphEnds_.resize(map.edges.size());
  for (size_t i = 0; i < map.edges.size(); ++i) graphEnds_[i] = {map.edges[i].a, map.edges[i].b};
  return graphEnds_;
}

void Planner::weighGraph() const {
  const double k = params_.k;
  const VoronoiRoadmap& map = roadmap();
  // Into the memory of the last graph (and of the last edge lists): no fresh pages to fault in.
  graphWeights_.resize(map.edges.size());
  for (size_t i = 0; i < map.edges.size(); ++i)
    graphWeights_[i] = edgeCosts_[i].weighted(k);  // lethal edges are infinite: left out
  graph_.assign(static_cast<uint32_t>(map.nodes.size()), edgeEnds(), graphWeights_);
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

// Threat changes (Planner::apply).

namespace {

/// A threat's exact share of an edge's cost parts, as segmentCost sums it (the paper's three
/// sample points), so that adding it to an edge costed by the sums gives the edge's cost in the
/// changed field.
double radarShare(const Radar& r, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  double sum = 0.0;
  for (double f : kSampleFractions) sum += radarTerm(r, a + f * ab);
  return ab.norm() / 3.0 * sum;
}

double samShare(const SamSite& s, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  double sum = 0.0;
  for (double f : kSampleFractions) sum += samTerm(s, a + f * ab);
  return sum;
}

/// The change made to a list of threats as the scenario's events always made it: appended, or
/// every threat with the id erased (order kept).
void applyToField(const ThreatChange& c, ThreatField& field) {
  switch (c.kind) {
    case ThreatChange::Kind::AddRadar:
      field.radars.push_back(c.radar);
      break;
    case ThreatChange::Kind::AddSam:
      field.sams.push_back(c.sam);
      break;
    case ThreatChange::Kind::Remove:
      std::erase_if(field.radars, [&](const Radar& r) { return r.id == c.id; });
      std::erase_if(field.sams, [&](const SamSite& s) { return s.id == c.id; });
      break;
  }
}

bool hasThreat(const ThreatField& field, const std::string& id) {
  return std::any_of(field.radars.begin(), field.radars.end(),
                     [&](const Radar& r) { return r.id == id; }) ||
         std::any_of(field.sams.begin(), field.sams.end(),
                     [&](const SamSite& s) { return s.id == id; });
}

/// At least how many threats the field holds after the changes: each removal may take every
/// threat of its id, additions only add.
size_t fewestThreatsAfter(const ThreatField& field, const std::vector<ThreatChange>& changes) {
  size_t removable = 0;
  for (const ThreatChange& c : changes) {
    if (c.kind != ThreatChange::Kind::Remove) continue;
    removable += std::count_if(field.radars.begin(), field.radars.end(),
                               [&](const Radar& r) { return r.id == c.id; });
    removable += std::count_if(field.sams.begin(), field.sams.end(),
                               [&](const SamSite& s) { return s.id == c.id; });
  }
  return field.threatCount() - std::min(removable, field.threatCount());
}

}  // namespace

ThreatUpdate Planner::apply(const std::vector<ThreatChange>& changes) {
  ThreatUpdate done;
  if (changes.empty()) return done;
  const size_t exactUpTo = ThreatSumOptions{}.exactUpTo;
  // Small after the changes (or exact now): one rebuild, exactly as a new planner would be.
  // Decided on a copy of the field only when it may end small: at scale a copy of every threat
  // would be most of a pop-up's cost.
  if (sums_.exact() || fewestThreatsAfter(field_, changes) <= exactUpTo) {
    ThreatField after = field_;
    for (const ThreatChange& c : changes) {
      if (c.kind == ThreatChange::Kind::Remove && !hasThreat(after, c.id)) ++done.unknown;
      applyToField(c, after);
    }
    if (sums_.exact() || after.threatCount() <= exactUpTo) {
      field_ = std::move(after);
      build();
      ++done.rebuilds;
      return done;
    }
    done.unknown = 0;  // counted again below, as the changes are made
  }
  for (const ThreatChange& c : changes) {
    // A change in place works on every edge's cost (each gets the threat's exact term).
    if (!allCosted_.load(std::memory_order_acquire)) {
      costAllEdges();
      forgetReached();
    }
    bool inPlace = true;
    switch (c.kind) {
      case ThreatChange::Kind::AddRadar:
        inPlace = addInPlace(c.radar);
        break;
      case ThreatChange::Kind::AddSam:
        inPlace = addInPlace(c.sam);
        break;
      case ThreatChange::Kind::Remove:
        if (!hasThreat(field_, c.id)) ++done.unknown;
        while (hasThreat(field_, c.id)) inPlace = removeInPlace(c.id) && inPlace;
        break;
    }
    if (!inPlace) {
      ++done.rebuilds;
    } else if (++changesInPlace_ >= kChangesBeforeRebuild) {
      build();  // the sums' and index's lists of changes would slow every query
      ++done.rebuilds;
    } else {
      ++done.updates;
    }
  }
  return done;
}

void Planner::costEdges(const std::vector<uint32_t>& ids) {
  const VoronoiRoadmap& map = roadmap();
  for (uint32_t i : ids) tallyOut(edgeCosts_[i]);
  parallelFor(
      ids.size(), 0,
      [&](size_t k) {
        const RoadmapEdge& e = map.edges[ids[k]];
        edgeCosts_[ids[k]] = segmentCost(sums_, index_, map.edgeStart(e), map.edgeEnd(e));
      },
      64);
  for (uint32_t i : ids) {
    tallyIn(edgeCosts_[i]);
    buckets().place(i, map, edgeCosts_[i]);
  }
}

void Planner::followMoves(const std::vector<std::pair<uint32_t, uint32_t>>& moves,
                          std::vector<char>& touched) {
  using Changes = VoronoiUpdater::EdgeChanges;
  Changes::applyMoves(
      moves, edgeCosts_, [&](const CostParts& gone) { tallyOut(gone); },
      [&](const CostParts& appended) { tallyIn(appended); });
  Changes::applyMoves(
      moves, touched, [](char) {}, [](char) {});
  buckets().applyMoves(moves);
  for (const auto& [from, to] : moves)
    if (to < touched.size()) touched[to] = 1;  // a new edge in that id, or none
}

bool Planner::insertGenerator(uint32_t t, std::vector<char>& touched) {
  VoronoiUpdater::EdgeChanges changes;
  if (!voronoi_->insert(field_, t, changes)) {
    build();
    return false;
  }
  followMoves(changes.moves, touched);
  std::vector<uint32_t> recost = changes.added;
  recost.insert(recost.end(), changes.reshaped.begin(), changes.reshaped.end());
  costEdges(recost);
  for (uint32_t i : recost) touched[i] = 1;
  const Vec2 p = field_.threatPosition(t);
  if (!insideConvex(hull_, p)) {  // the hull grows only by a point outside it
    Polyline sites = hull_;
    sites.push_back(p);
    hull_ = convexHull(std::move(sites));
  }
  finishChange(touched);
  return true;
}

template <class F>
void Planner::forEachReached(const std::vector<char>& reach, F&& f) const {
  // In id order, in chunks dealt out in turn: the edges a radar reaches lie in a few runs of
  // ids (the roadmap's ids follow the triangulation's spatial order), which halves of the ids
  // would leave to one thread; each edge's data is read in order.
  constexpr size_t kChunk = 2048;
  const size_t edges = edgeCosts_.size();
  parallelFor((edges + kChunk - 1) / kChunk, 0, [&](size_t chunk) {
    for (size_t i = chunk * kChunk; i < std::min(edges, (chunk + 1) * kChunk); ++i)
      if (buckets_->reaches(reach, static_cast<uint32_t>(i))) f(static_cast<uint32_t>(i));
  });
}

bool Planner::addInPlace(const Radar& r) {
  buckets();  // of the roadmap before the change: its moves are followed from there
  const auto t = static_cast<uint32_t>(field_.radars.size());
  field_.radars.push_back(r);
  sums_.add(r);
  index_.addRadar(r);
  // Every edge within the radar's reach gains its exact term (and is lethal if it crosses its
  // kill zone); the edges around it are then taken out and recomputed. An edge that is lethal
  // already, or whose cost the term changes by at most kFarShare, is left as it is.
  const std::vector<char> reach = buckets().reach(r.position, r.gain, r.killRadius, kFarShare);
  const VoronoiRoadmap& map = roadmap();
  std::vector<char> touched(edgeCosts_.size(), 0);  // 1 changed, 2 made lethal
  forEachReached(reach, [&](uint32_t i) {
    CostParts& c = edgeCosts_[i];
    if (c.lethal) return;
    const RoadmapEdge& e = map.edges[i];
    const Vec2 a = map.edgeStart(e), b = map.edgeEnd(e);
    const double share = radarShare(r, a, b);
    const bool kills = killMargin(distancePointSegment(a, b, r.position), r.killRadius) <= 0.0;
    if (!kills && share <= kFarShare * c.radar) return;
    c.radar += share;
    touched[i] = 1;
    if (kills || !std::isfinite(c.radar)) {
      c.lethal = true;
      touched[i] = 2;
    }
  });
  for (size_t i = 0; i < touched.size(); ++i) {
    if (touched[i] != 2) continue;
    CostParts before = edgeCosts_[i];
    before.lethal = false;
    tallyOut(before);
  }
  return insertGenerator(t, touched);
}

bool Planner::addInPlace(const SamSite& s) {
  buckets();
  const auto t = static_cast<uint32_t>(field_.threatCount());
  field_.sams.push_back(s);
  sums_.add(s);
  index_.addSam(s);
  const VoronoiRoadmap& map = roadmap();
  parallelFor(edgeCosts_.size(), 0, [&](size_t i) {
    edgeCosts_[i].sam += samShare(s, map.edgeStart(map.edges[i]), map.edgeEnd(map.edges[i]));
  });
  std::vector<char> touched(edgeCosts_.size(), 1);
  return insertGenerator(t, touched);
}

bool Planner::removeInPlace(const std::string& id) {
  buckets();
  const auto radarIt = std::find_if(field_.radars.begin(), field_.radars.end(),
                                    [&](const Radar& r) { return r.id == id; });
  const bool isRadar = radarIt != field_.radars.end();
  const auto radars = static_cast<uint32_t>(field_.radars.size());
  uint32_t t = 0;  // threat index
  Radar goneRadar;
  SamSite goneSam;
  if (isRadar) {
    t = static_cast<uint32_t>(radarIt - field_.radars.begin());
    goneRadar = *radarIt;
  } else {
    const auto samIt = std::find_if(field_.sams.begin(), field_.sams.end(),
                                    [&](const SamSite& s) { return s.id == id; });
    t = radars + static_cast<uint32_t>(samIt - field_.sams.begin());
    goneSam = *samIt;
  }
  const Vec2 gonePos = field_.threatPosition(t);

  VoronoiUpdater::EdgeChanges changes;
  const bool inPlace = voronoi_->remove(field_, t, changes);
  // The list loses the threat: the last of its kind takes its place.
  if (isRadar) {
    const uint32_t last = radars - 1;
    field_.radars[t] = field_.radars[last];
    field_.radars.pop_back();
    if (!inPlace) {
      build();
      return false;
    }
    if (t != last) voronoi_->renameGenerator(field_, last, t, changes);  // radars' ids: indices
    sums_.remove(goneRadar);
    index_.removeRadar(t);
  } else {
    const uint32_t j = t - radars, last = static_cast<uint32_t>(field_.sams.size() - 1);
    field_.sams[j] = field_.sams[last];
    field_.sams.pop_back();
    if (!inPlace) {
      build();
      return false;
    }
    if (j != last)
      voronoi_->renameGenerator(field_, ThreatField::kSamGenerator + last,
                                ThreatField::kSamGenerator + j, changes);
    sums_.remove(goneSam);
    index_.removeSam(j);
  }

  const VoronoiRoadmap& map = roadmap();
  std::vector<char> touched(edgeCosts_.size(), 0);  // 1 changed, 2 to be costed again
  followMoves(changes.moves, touched);
  std::vector<uint32_t> recost = changes.added;
  recost.insert(recost.end(), changes.reshaped.begin(), changes.reshaped.end());
  std::sort(changes.added.begin(), changes.added.end());  // costed from scratch below anyway
  // The edges the threat's term reaches lose it: a radar's within its reach (as for a pop-up),
  // a SAM site's everywhere.
  auto loseTheTerm = [&](uint32_t i) {
    if (std::binary_search(changes.added.begin(), changes.added.end(), i)) return;
    const Vec2 a = map.edgeStart(map.edges[i]), b = map.edgeEnd(map.edges[i]);
    CostParts& c = edgeCosts_[i];
    if (!isRadar) {
      c.sam -= samShare(goneSam, a, b);
      touched[i] = 1;
      return;
    }
    // An edge whose cost was infinite, or that the radar made lethal, is costed again from
    // scratch (its kill-zone verdict may change; infinity minus its share is no number).
    // Another lethal edge stays so, whatever its sum.
    if (!std::isfinite(c.radar) ||
        (c.lethal &&
         killMargin(distancePointSegment(a, b, goneRadar.position), goneRadar.killRadius) <= 0.0)) {
      touched[i] = 2;
      return;
    }
    if (c.lethal) return;
    const double share = radarShare(goneRadar, a, b);
    if (share <= kFarShare * c.radar) return;
    c.radar -= share;
    touched[i] = 1;
  };
  if (isRadar) {
    forEachReached(
        buckets().reach(goneRadar.position, goneRadar.gain, goneRadar.killRadius, kFarShare),
        loseTheTerm);
  } else {
    parallelFor(map.edges.size(), 0, [&](size_t i) { loseTheTerm(static_cast<uint32_t>(i)); });
  }
  for (uint32_t i = 0; i < touched.size(); ++i) {
    if (touched[i] == 2) {
      recost.push_back(i);
      touched[i] = 1;
    } else if (touched[i] && isRadar) {
      buckets().lower(i, edgeCosts_[i]);  // its radar cost went down
    }
  }
  std::sort(recost.begin(), recost.end());
  recost.erase(std::unique(recost.begin(), recost.end()), recost.end());
  costEdges(recost);
  for (uint32_t i : recost) touched[i] = 1;

  // The hull changes only when it loses a corner.
  if (std::find(hull_.begin(), hull_.end(), gonePos) != hull_.end()) {
    Polyline sites;
    for (size_t i = 0; i < field_.threatCount(); ++i) sites.push_back(field_.threatPosition(i));
    hull_ = convexHull(std::move(sites));
  }
  finishChange(touched);
  return true;
}

}  // namespace uav::planner
