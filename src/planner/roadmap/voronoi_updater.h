#pragma once
/// The Voronoi roadmap changed in place when a threat pops up or is withdrawn. CGAL stays behind
/// this header (voronoi_updater.cpp, the roadmap's second CGAL translation unit).
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "planner/roadmap/voronoi_roadmap.h"

namespace uav::planner {

/// A roadmap kept with the Delaunay triangulation behind it, so that a threat added or removed
/// changes only the Voronoi edges around it (voronoi_updater.cpp): CGAL inserts or removes the
/// generator, and the edges whose dual changed are taken out and put back, computed as build()
/// computes them. Edge ids are not canonical after a change: a removed edge's id goes to the
/// last edge (swap and pop), new edges are appended, and a per-edge payload (the planner's cost
/// parts) makes the same moves. Nodes are appended (merged within build()'s distance with the
/// nodes they coincide with); nodes no edge uses any more stay, unused.
class VoronoiUpdater {
 public:
  /// Builds the roadmap of `field` (equal to VoronoiRoadmap::build) and keeps its triangulation.
  explicit VoronoiUpdater(const ThreatField& field);
  ~VoronoiUpdater();
  VoronoiUpdater(VoronoiUpdater&&) noexcept;
  VoronoiUpdater& operator=(VoronoiUpdater&&) noexcept;

  VoronoiRoadmap& roadmap() { return map_; }
  const VoronoiRoadmap& roadmap() const { return map_; }

  /// What a change did to the edge ids, so that a per-edge array can follow (applyMoves).
  struct EdgeChanges {
    /// In order: {from, to} moved the last edge `from` into the removed edge's id `to` and
    /// popped; {kAppended, id} appended edge id.
    std::vector<std::pair<uint32_t, uint32_t>> moves;
    static constexpr uint32_t kAppended = UINT32_MAX;
    std::vector<uint32_t> added;  ///< ids (after all moves) of the edges computed anew
    /// Edges kept whose end node moved by a rounding (a node is the least of the end points
    /// merged into it, and those changed): their geometry is the same to 1e-12, not bit for bit.
    std::vector<uint32_t> reshaped;
    /// Makes `moves` in a per-edge array (appended elements value-initialised), calling
    /// gone(element) for each element a move takes out (before it goes) and appended(element)
    /// for each one it appends: a running total over the array can follow.
    template <class T, class Gone, class Appended>
    static void applyMoves(const std::vector<std::pair<uint32_t, uint32_t>>& moves,
                           std::vector<T>& perEdge, Gone&& gone, Appended&& appended) {
      for (const auto& [from, to] : moves) {
        if (from == kAppended) {
          appended(perEdge.emplace_back());
          continue;
        }
        gone(perEdge[to]);
        if (from != to) perEdge[to] = perEdge[from];
        perEdge.pop_back();
      }
    }
  };

  /// Threat t of `field` is new (appended to its radars or SAM sites: no other threat's
  /// generator id moves). False when the triangulation is not 2-D (fewer than three
  /// generators, or all collinear): then the caller rebuilds.
  bool insert(const ThreatField& field, uint32_t t, EdgeChanges& changes);
  /// Threat t of `field` (still in it, indices unchanged) is withdrawn. False as for insert, and
  /// when removing it would leave the triangulation not 2-D.
  bool remove(const ThreatField& field, uint32_t t, EdgeChanges& changes);
  /// Generator `from` is now generator `to` of `field` (the last radar, or SAM site, moved into
  /// a removed one's place; ThreatField::generatorOf). Its edges are computed again: the duals'
  /// rounding follows the generators' order.
  void renameGenerator(const ThreatField& field, uint32_t from, uint32_t to, EdgeChanges& changes);

 private:
  /// Builds the tables of edges, nodes and end points that changes work on (at the first one).
  void indexForChanges();
  struct Impl;
  VoronoiRoadmap map_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace uav::planner
