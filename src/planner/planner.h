#pragma once
/// The planner: one threat field's shared parts (Voronoi roadmap, edge costs, threat index,
/// corridor graph) and the seam that asks a planning method for a plan. Geometry in, plan out;
/// knows nothing of time, files or rendering.
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "planner/cost/edge_cost.h"
#include "planner/method.h"
#include "planner/methods/paper/apf.h"
#include "planner/plan.h"
#include "planner/roadmap/dijkstra.h"
#include "planner/roadmap/voronoi_roadmap.h"
#include "planner/threat_field.h"

namespace uav::planner {

class CorridorGraph;
class EdgeBuckets;
class VoronoiUpdater;

/// The refined method's settings (docs/planner.md, "The refined method").
struct RefinedParams {
  /// Corridor routes (each in its own homotopy class) refined per plan; the cheapest after
  /// refinement wins. 1 refines only the corridor graph's cheapest route.
  size_t candidates = 4;
  /// Corridor routes whose graph cost is up to (1 + classSlack) times the cheapest are
  /// candidates (refinement can turn a route far behind in the graph into the best).
  double classSlack = 1.0;
  /// Portal points on every free stretch of a power-diagram edge, at most (at least 1).
  size_t portalPoints = 3;
  /// Threads the candidates are refined on, and the corridor graph is built on; 0 = the
  /// machine's cores. The plan is the same for any number (each candidate is refined on its
  /// own; each cell's arcs are built on their own and laid out in cell order).
  size_t threads = 0;
};

/// The grid baseline's settings.
struct GridParams {
  /// Wanted cell size, km (the grid tiles the battlefield exactly); 0: sized from the field
  /// (defaultGridCell: 20 km, coarser on a field too large for 4e6 such cells).
  double cellKm = 0.0;
};

/// OMPL RRT*'s settings. An iteration budget and a seed instead of a time budget, so that the
/// same request gives the same path on every run (docs/planner.md, "Baselines as methods").
struct RrtStarParams {
  size_t iterations = 2000;  ///< calls of the planner's main loop (about 0.2 s on the paper field)
  uint32_t seed = 1;         ///< of the sampler and the planner's own RNG
  double rangeKm = 0.0;      ///< longest motion, km; 0 = OMPL's default (0.2 x the field's extent)
};

/// When the roadmap's edges are costed (docs/planner.md, "Costs when reached").
enum class EdgeCosting {
  /// Every edge at the build, on every core: for planners that replan, change threats or show
  /// the whole roadmap (the engine, the viewer).
  AtBuild,
  /// An edge when a search first reaches it, kept for later plans: for one plan on a field at
  /// scale, where a plan's search reaches a part of the roadmap. Anything that asks for all the
  /// costs (edgeCosts(), graph(), apply) gets all of them, costed then. The plans are the same
  /// to the bit as AtBuild's. Small fields (exact sums) and fields with a radar of kill radius 0
  /// are costed at the build regardless.
  WhenReached,
};

struct PlannerParams {
  Method method = Method::Paper;
  EdgeCosting edgeCosting = EdgeCosting::AtBuild;
  double k = 0.5;  ///< equation (4) weight in [0, 1]: 1 fears threats, 0 saves fuel
  ApfParams apf;
  /// Roadmap edges tried as entry (and as exit) corridors, nearest first. Each is joined at its
  /// point nearest the start (goal); the chosen pair is the one of least total cost:
  /// connector + route + connector, not merely the nearest point.
  size_t connectorCandidates = 8;
  /// Threads the connectors' APF walks run on; 0 = the machine's cores. The plan is the same for
  /// any number (each walk is made on its own, into its own slot).
  size_t connectorThreads = 0;
  /// Arc length of the pieces a connector is costed in, km; 0 = the roadmap's mean edge
  /// length, so a connector is costed like the edges it competes with.
  double connectorPiece = 0.0;
  /// Also consider one APF leg straight from start to goal. Off by default: the paper always
  /// routes along the Voronoi edges; with no roadmap edges at all it is used regardless.
  bool allowDirect = false;
  RefinedParams refined;
  GridParams grid;
  RrtStarParams rrtstar;
};

/// A threat popping up or withdrawn (the scenario's events).
struct ThreatChange {
  enum class Kind { AddRadar, AddSam, Remove };
  Kind kind = Kind::AddRadar;
  Radar radar;     ///< AddRadar
  SamSite sam;     ///< AddSam
  std::string id;  ///< Remove: the id of a radar or SAM site
};

/// What Planner::apply did: rebuilt everything once, or changed the roadmap in place.
struct ThreatUpdate {
  int rebuilds = 0;  ///< whole rebuilds (small fields, and where in place is impossible)
  int updates = 0;   ///< changes applied in place
  int unknown = 0;   ///< removals whose id no threat has (nothing changed)
};

/// Holds the roadmap and its per-edge cost parts for one threat field, so a change of k or
/// of start and goal replans without rebuilding the Voronoi diagram, and a threat change
/// rebuilds only the roadmap around the threat.
class Planner {
 public:
  Planner(ThreatField field, PlannerParams params);
  ~Planner();
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  const ThreatField& field() const { return field_; }
  const PlannerParams& params() const { return params_; }
  /// The Voronoi roadmap. Its edge ids are canonical (build order) until a change is applied in
  /// place (apply); then removed edges' ids are reused and new edges appended.
  const VoronoiRoadmap& roadmap() const { return *roadmap_; }
  /// Cost parts of roadmap edge i (lethal edges included, flagged). Costs every edge not yet
  /// costed (EdgeCosting::WhenReached).
  const std::vector<CostParts>& edgeCosts() const;
  /// Cost parts of roadmap edge i, costed now if it was not yet: the same bits as edgeCosts()[i].
  /// Safe to call from several threads at once.
  CostParts edgeCost(uint32_t i) const;
  /// Whether roadmap edge i comes within a kill zone (edgeCosts()[i].lethal), without costing it.
  bool edgeLethal(uint32_t i) const {
    return edgeLethal_.empty() ? edgeCosts_[i].lethal : edgeLethal_[i] != 0;
  }
  /// Roadmap edges costed so far (all of them, but after a build with EdgeCosting::WhenReached).
  size_t costedEdgeCount() const;
  /// Roadmap edges that keep outside every kill zone.
  size_t safeEdgeCount() const { return safeEdgeCount_; }
  /// The roadmap weighted with the current k (lethal edges left out). Costs every edge not yet
  /// costed (EdgeCosting::WhenReached).
  const Graph& graph() const;
  /// dijkstra over graph(), with the edges not yet costed costed as the search reaches them: the
  /// same routes, to the bit. Once kReachedShareBeforeAll of the edges are costed, the rest are
  /// costed at once, on every core.
  /// With `targetExtra` (dijkstra's), the search stops once no target left can do better.
  std::vector<ShortestPath> searchRoadmap(const std::vector<Source>& sources,
                                          const std::vector<uint32_t>& targets,
                                          const std::vector<double>& targetExtra = {}) const;
  /// A search that has costed an eighth of the roadmap will cost most of it (a plan across a
  /// uniform field settles 81-84 % of the nodes): the rest on two cores then, rather than one
  /// by one, costs such a plan 0.125 + 0.875 / 2 = 0.56 of costing them one by one, 12 % more
  /// than costing all at the build (docs/performance.md, "Costs when reached").
  static constexpr double kReachedShareBeforeAll = 0.125;
  /// Of field(), reach rho0: the APF walks' force and the kill-zone checks.
  const ThreatIndex& threatIndex() const { return index_; }
  /// The field's radar and SAM sums: the exact loops on small fields, the split sums at scale.
  const ThreatSums& threatSums() const { return sums_; }
  /// How this planner costs a segment: the exact loops on small fields, the sums at scale.
  CostModel costModel() const { return CostModel{field_, &sums_, &index_}; }
  /// The threats' convex hull (counter-clockwise), the "threat region" of docs/paper-notes.md.
  const Polyline& threatRegion() const { return hull_; }
  bool insideThreatRegion(const Vec2& p) const;
  /// Arc length of the pieces a connector (or any flown polyline) is costed in, km. Also the
  /// SAM share of the fine yardstick (fine_cost.h).
  double costPieceLength() const { return pieceLength_; }
  /// The corridor graph over the power diagram of the kill discs (corridor_graph.h), built on
  /// first use (and again after a threat change): the refined method's search space and every
  /// method's completeness fallback.
  const CorridorGraph& corridors() const;

  /// Changes k (combat intention): reweights the graph, keeps roadmap and edge cost parts.
  void setWeight(double k);

  /// Applies threat changes, in order. Where the changed field is small (its sums exact: at most
  /// ThreatSumOptions::exactUpTo threats) the changes are made to the field as a list would
  /// make them (appended; removed in place, order kept) and everything is rebuilt once: the
  /// same planner, bit for bit, as one built from that field. At scale each change is applied
  /// in place: the Voronoi edges around the threat recomputed (VoronoiUpdater), every other
  /// edge's cost changed by the threat's exact term, the sums and index updated; the result
  /// equals a planner built from field() within the sums' bound (tests/planner/
  /// planner_update_test.cpp). There a removed threat's place in its list is taken by the last
  /// one. After kChangesBeforeRebuild changes in place everything is rebuilt.
  ThreatUpdate apply(const std::vector<ThreatChange>& changes);
  static constexpr size_t kChangesBeforeRebuild = 64;
  /// A radar changed in place changes the edges its exact term changes by more than this share
  /// of their radar cost, and those its kill zone touches (EdgeBuckets::reach finds the buckets
  /// where it may; each of their edges is then checked). The others keep their cost: after
  /// kChangesBeforeRebuild changes they are off by at most 64 x 1e-9 = 6.4e-8 of it, which the
  /// sums' measured error (at most 3.8e-7, threat_sums.h) leaves inside their bound of 1e-6.
  /// At 100,000 radars a pop-up's buckets hold a third of the roadmap's 375,000 edges, and it
  /// changes 55,000 of them. SAM sites, whose term falls like 1 / d, change every edge.
  static constexpr double kFarShare = 1e-9;

  /// Plans with params().method: the method's plan, its planningMs, and the yardstick when
  /// asked for.
  Plan plan(const PlanRequest& request) const;
  /// The same with a chosen method (`uavsim compare` plans one leg with each).
  Plan plan(Method method, const PlanRequest& request) const;

 private:
  /// Everything derived from field_: at construction, and again after changes a rebuild suits.
  void build();
  /// sums_, voronoi_ and index_ from field_ (side by side at scale).
  void buildSumsAndDiagram();
  /// After a build: safe edges, piece length, the corridor graph dropped, the graph built (or,
  /// costs when reached, the roadmap's topology in its place).
  void finishBuild();
  /// Whether this build costs its edges when reached (EdgeCosting::WhenReached, where it applies).
  bool costsWhenReached() const;
  /// Edge i's cost parts from scratch, as the build costs it.
  CostParts costEdge(uint32_t i) const;
  /// Costs every edge not yet costed and builds the weighted graph (costs when reached).
  void costAllEdges() const;
  /// graph_ from edgeCosts_ and the current k.
  void weighGraph() const;
  /// Each roadmap edge's {a, b}, in graphEnds_ (reused): the weighted graph's and the topology's.
  const std::vector<std::pair<uint32_t, uint32_t>>& edgeEnds() const;
  /// Every edge counted as costed, and the state of costs when reached dropped (a build's
  /// start, and before a change in place, once all are costed).
  void forgetReached();
  /// After a change in place: piece length from the running tally, the corridor graph
  /// dropped, the graph patched where `touched` (per edge, after the change's moves) is set.
  void finishChange(const std::vector<char>& touched);
  /// The Voronoi edges around new threat t recomputed and costed; false when it rebuilt.
  /// `touched`: per edge (before the change's moves), the edges changed so far; the change's
  /// own are added.
  bool insertGenerator(uint32_t t, std::vector<char>& touched);
  bool addInPlace(const Radar& r);
  bool addInPlace(const SamSite& s);
  /// Removes the first threat with this id in place; false when it had to rebuild instead.
  bool removeInPlace(const std::string& id);
  /// The edge ids' moves of a change made in edgeCosts_, the tally, the buckets and `touched`
  /// (per edge), where the ids they moved into are set.
  void followMoves(const std::vector<std::pair<uint32_t, uint32_t>>& moves,
                   std::vector<char>& touched);
  /// Costs the edges `ids` (each once) from scratch with the sums and index, in the tally and
  /// the buckets too.
  void costEdges(const std::vector<uint32_t>& ids);
  /// The safe edges' count and length without edge cost c, or with it.
  void tallyOut(const CostParts& c);
  void tallyIn(const CostParts& c);
  /// Calls f(edge id) for every edge in a bucket `reach` marks, on every core, each once.
  template <class F>
  void forEachReached(const std::vector<char>& reach, F&& f) const;
  /// The edges by where they lie, built at the first change in place (most planners see none).
  EdgeBuckets& buckets();

  ThreatField field_;
  PlannerParams params_;
  std::unique_ptr<VoronoiUpdater> voronoi_;
  const VoronoiRoadmap* roadmap_ =
      nullptr;  ///< voronoi_'s roadmap (the updater stays behind its header)
  /// Costs when reached: edges are costed from const plans, so these are mutable. An edge's
  /// parts are written once, before its flag in costed_ is set (release), and read only after
  /// the flag is seen (acquire) or once allCosted_ is; writes hold costingLock_.
  mutable std::vector<CostParts> edgeCosts_;
  mutable std::unique_ptr<std::atomic<uint8_t>[]> costed_;  ///< per edge; null when all costed
  mutable std::atomic<bool> allCosted_{true};
  mutable std::atomic<size_t> costedCount_{0};  ///< read only until allCosted_
  mutable std::mutex costingLock_;
  std::vector<char> edgeLethal_;  ///< costs when reached: each edge's kill-zone test, at the build
  size_t safeEdgeCount_ = 0;
  double safeLength_ = 0.0;  ///< of the safe edges, km: summed in order at a build, then tallied
  std::unique_ptr<EdgeBuckets> buckets_;
  ThreatIndex index_;  ///< of field_, reach rho0: the APF walks' force and kill-zone checks
  ThreatSums sums_;    ///< of field_: the radar and SAM sums, exact or at scale
  Polyline hull_;
  double pieceLength_ = 100.0;
  /// The weighted roadmap; with costs when reached, until all are costed, its topology: every
  /// edge, of weight 0 (searchRoadmap weighs the arcs it reaches).
  mutable Graph graph_{0, {}, {}};
  /// Costs when reached: every edge of the roadmap, of weight 0, until the next build (a search
  /// may still read it while another thread weighs graph_).
  Graph topology_{0, {}, {}};
  mutable std::vector<std::pair<uint32_t, uint32_t>> graphEnds_;  ///< edgeEnds()'s, reused
  mutable std::vector<double> graphWeights_;
  size_t changesInPlace_ = 0;  ///< since the last build
  mutable std::mutex corridorsLock_;
  mutable std::unique_ptr<CorridorGraph> corridors_;
};

}  // namespace uav::planner
