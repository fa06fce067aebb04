// The roadmap changed in place when a threat pops up or is withdrawn: CGAL inserts or removes
// the generator, and only the Voronoi edges whose dual changed are recomputed, by the same
// addDualOf as VoronoiRoadmap::build (the second of the roadmap's two CGAL translation units).
#include "planner/roadmap/voronoi_updater.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "planner/roadmap/voronoi_dual.h"

namespace uav::planner {

using voronoi::Delaunay;

struct VoronoiUpdater::Impl {
  Delaunay dt;
  /// Edge of each Delaunay edge that has one, by the serials of its two generators.
  std::unordered_map<uint64_t, uint32_t> edgeOf;
  std::vector<uint64_t> keyOf;          ///< edge id -> its key
  std::vector<voronoi::RawEnds> rawOf;  ///< edge id -> its end points before merging
  /// Node -> the end points merged into it. Its position is their least by (x, y), as build()'s
  /// merge makes it: a vertex's three edges compute it with different rounding (p + (q - p)).
  std::vector<std::vector<Vec2>> rawsAt;
  std::vector<uint32_t> touched;  ///< nodes whose rawsAt changed in this change
  /// Nodes by a hash of their cell (cells of twice the merge distance: a node within that
  /// distance of a point lies in the point's cell or a neighbouring one).
  std::unordered_map<uint64_t, std::vector<uint32_t>> nodeCells;
  double mergeDistance = 0.0;
  uint32_t nextSerial = 0;
  bool indexed = false;  ///< the tables above built (VoronoiUpdater::indexForChanges)

  static uint64_t key(Delaunay::Vertex_handle a, Delaunay::Vertex_handle b) {
    uint64_t x = a->info().serial, y = b->info().serial;
    if (x > y) std::swap(x, y);
    return (x << 32) | y;
  }
  std::pair<int64_t, int64_t> cellOf(const Vec2& p) const {
    const double cell = 2.0 * mergeDistance;
    return {floorCell(p.x() / cell), floorCell(p.y() / cell)};
  }
  static uint64_t cellKey(int64_t x, int64_t y) {
    return static_cast<uint64_t>(x) * 0x9E3779B97F4A7C15ull ^ static_cast<uint64_t>(y);
  }
  void addNode(VoronoiRoadmap& map, const Vec2& p) {
    const auto [x, y] = cellOf(p);
    nodeCells[cellKey(x, y)].push_back(static_cast<uint32_t>(map.nodes.size()));
    map.nodes.push_back(p);
    rawsAt.emplace_back();
  }
  void addRaw(uint32_t node, const Vec2& p) {
    rawsAt[node].push_back(p);
    touched.push_back(node);
  }
  void removeRaw(uint32_t node, const Vec2& p) {
    auto& raws = rawsAt[node];
    const auto it = std::find(raws.begin(), raws.end(), p);
    if (it != raws.end()) raws.erase(it);
    touched.push_back(node);
  }
  /// Moves the touched nodes to the least of their end points; edges at a node that moved (by
  /// a rounding) and not new are reported in `changes.reshaped`.
  void settleNodes(VoronoiRoadmap& map, EdgeChanges& changes) {
    std::vector<char> moved(map.nodes.size(), 0);
    bool any = false;
    for (uint32_t n : touched) {
      const auto& raws = rawsAt[n];
      if (raws.empty()) continue;  // unused now; kept, so ids stay
      const Vec2 least =
          *std::min_element(raws.begin(), raws.end(), [](const Vec2& a, const Vec2& b) {
            return std::tie(a.x(), a.y()) < std::tie(b.x(), b.y());
          });
      if (least != map.nodes[n]) {
        map.nodes[n] = least;  // within the merge distance: the node's cell stays a neighbour
        moved[n] = 1;
        any = true;
      }
    }
    touched.clear();
    if (!any) return;
    std::vector<char> isNew(map.edges.size(), 0);
    for (uint32_t id : changes.added) isNew[id] = 1;
    for (uint32_t id : changes.reshaped) isNew[id] = 1;  // listed already
    for (uint32_t i = 0; i < map.edges.size(); ++i)
      if (!isNew[i] && (moved[map.edges[i].a] || moved[map.edges[i].b]))
        changes.reshaped.push_back(i);
  }
  /// The node at p (within the merge distance), appended when there is none.
  uint32_t nodeAt(VoronoiRoadmap& map, const Vec2& p) {
    const auto [x, y] = cellOf(p);
    uint32_t best = UINT32_MAX;
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = nodeCells.find(cellKey(x + dx, y + dy));
        if (it == nodeCells.end()) continue;
        for (uint32_t n : it->second)
          if ((map.nodes[n] - p).norm() <= mergeDistance) best = std::min(best, n);
      }
    if (best != UINT32_MAX) return best;
    addNode(map, p);
    return static_cast<uint32_t>(map.nodes.size() - 1);
  }

  /// The finite edges of a face, as (face, i) with their keys, into `out` once each.
  void finiteEdgesOf(Delaunay::Face_handle f, std::unordered_set<uint64_t>& seen,
                     std::vector<Delaunay::Edge>* out) const {
    for (int i = 0; i < 3; ++i) {
      const auto a = f->vertex(Delaunay::cw(i)), b = f->vertex(Delaunay::ccw(i));
      if (dt.is_infinite(a) || dt.is_infinite(b)) continue;
      if (seen.insert(key(a, b)).second && out) out->emplace_back(f, i);
    }
  }

  void removeEdge(VoronoiRoadmap& map, uint64_t k, EdgeChanges& changes) {
    const auto it = edgeOf.find(k);
    if (it == edgeOf.end()) return;  // its dual was clipped away, or merged into a point
    const uint32_t id = it->second;
    const auto last = static_cast<uint32_t>(map.edges.size() - 1);
    edgeOf.erase(it);
    removeRaw(map.edges[id].a, rawOf[id][0]);
    removeRaw(map.edges[id].b, rawOf[id][1]);
    if (id != last) {
      map.edges[id] = map.edges[last];
      keyOf[id] = keyOf[last];
      rawOf[id] = rawOf[last];
      edgeOf[keyOf[id]] = id;
    }
    map.edges.pop_back();
    keyOf.pop_back();
    rawOf.pop_back();
    changes.moves.emplace_back(last, id);
    // Ids listed from an earlier step of the same change follow the move.
    for (auto* list : {&changes.added, &changes.reshaped}) {
      std::erase(*list, id);
      if (id != last) std::replace(list->begin(), list->end(), last, id);
    }
  }

  void addDuals(const ThreatField& field, VoronoiRoadmap& map,
                const std::vector<Delaunay::Edge>& fresh, EdgeChanges& changes) {
    std::vector<voronoi::RawEdge> raw;
    for (const Delaunay::Edge& e : fresh) {
      raw.clear();
      voronoi::addDualOf(field, dt, e.first, e.second, raw);
      if (raw.empty()) continue;
      uint32_t a = nodeAt(map, raw[0].p), b = nodeAt(map, raw[0].q);
      if (a == b) continue;  // zero length, as build() drops it
      voronoi::RawEnds ends{raw[0].p, raw[0].q};
      if (a > b) {
        std::swap(a, b);
        std::swap(ends[0], ends[1]);
      }
      addRaw(a, ends[0]);
      addRaw(b, ends[1]);
      rawOf.push_back(ends);
      const uint64_t k =
          key(e.first->vertex(Delaunay::cw(e.second)), e.first->vertex(Delaunay::ccw(e.second)));
      const auto id = static_cast<uint32_t>(map.edges.size());
      map.edges.push_back({a, b, raw[0].genA, raw[0].genB});
      keyOf.push_back(k);
      edgeOf[k] = id;
      changes.moves.emplace_back(EdgeChanges::kAppended, id);
      changes.added.push_back(id);
    }
  }

  /// Takes out the Voronoi edges of the Delaunay edges keyed `gone` and of the faces `fresh`
  /// came from, and adds the duals of `fresh`.
  void replace(const ThreatField& field, VoronoiRoadmap& map,
               const std::unordered_set<uint64_t>& gone,
               const std::unordered_set<uint64_t>& freshKeys,
               const std::vector<Delaunay::Edge>& fresh, EdgeChanges& changes) {
    for (uint64_t k : gone) removeEdge(map, k, changes);
    for (uint64_t k : freshKeys)
      if (!gone.count(k)) removeEdge(map, k, changes);
    addDuals(field, map, fresh, changes);
    settleNodes(map, changes);
  }

  /// Vertex v stands for generator g from now on: its edges are computed again (generator ids,
  /// and the duals' rounding, which follows the generators' order).
  void setGenerator(const ThreatField& field, VoronoiRoadmap& map, Delaunay::Vertex_handle v,
                    uint32_t g, EdgeChanges& changes) {
    v->info().generator = g;
    std::unordered_set<uint64_t> keys;
    std::vector<Delaunay::Edge> star;
    auto f = dt.incident_faces(v), done = f;
    do {
      finiteEdgesOf(f, keys, &star);
    } while (++f != done);
    replace(field, map, {}, keys, star, changes);
  }

  Delaunay::Vertex_handle vertexAt(const Vec2& p) const {
    Delaunay::Locate_type lt;
    int li = 0;
    const auto f = dt.locate(Kernel::Point_2(p.x(), p.y()), lt, li);
    return lt == Delaunay::VERTEX ? f->vertex(li) : Delaunay::Vertex_handle();
  }
  using Kernel = voronoi::Kernel;
};

namespace {
/// The lowest generator id of the threats at p other than `except` (UINT32_MAX when none): the
/// one a rebuild keeps for that position.
uint32_t lowestGeneratorAt(const ThreatField& field, const Vec2& p, uint32_t except) {
  for (uint32_t i = 0; i < field.threatCount(); ++i)
    if (field.generatorOf(i) != except && field.threatPosition(i) == p) return field.generatorOf(i);
  return UINT32_MAX;
}
}  // namespace

VoronoiUpdater::VoronoiUpdater(const ThreatField& field) : impl_(std::make_unique<Impl>()) {
  impl_->dt = voronoi::triangulate(field);
  map_ = voronoi::roadmapOf(field, impl_->dt, &impl_->rawOf);
  impl_->mergeDistance = voronoi::mergeDistance(field.battlefield);
  // Past every radar's generator id, below every SAM site's (threat counts stay below 2^31).
  impl_->nextSerial = static_cast<uint32_t>(field.threatCount());
}

void VoronoiUpdater::indexForChanges() {
  // The tables a change needs, built at the first change rather than with the roadmap: most
  // planners never see one, and at 100,000 threats the tables were a fifth of the build, on
  // its critical path. Built before the change touches anything, from the state the
  // constructor left, they are the constructor's tables.
  if (impl_->indexed) return;
  impl_->indexed = true;
  // At build every vertex's serial is its generator id, so the edges' generators are the keys.
  impl_->keyOf.reserve(map_.edges.size());
  impl_->edgeOf.reserve(map_.edges.size());
  for (uint32_t id = 0; id < map_.edges.size(); ++id) {
    const RoadmapEdge& e = map_.edges[id];
    const uint64_t k = (static_cast<uint64_t>(e.generatorA) << 32) | e.generatorB;
    impl_->keyOf.push_back(k);
    impl_->edgeOf.emplace(k, id);
  }
  const std::vector<Vec2> nodes = std::move(map_.nodes);
  map_.nodes.clear();
  for (const Vec2& p : nodes) impl_->addNode(map_, p);
  for (uint32_t id = 0; id < map_.edges.size(); ++id) {
    impl_->rawsAt[map_.edges[id].a].push_back(impl_->rawOf[id][0]);
    impl_->rawsAt[map_.edges[id].b].push_back(impl_->rawOf[id][1]);
  }
}

VoronoiUpdater::~VoronoiUpdater() = default;
VoronoiUpdater::VoronoiUpdater(VoronoiUpdater&&) noexcept = default;
VoronoiUpdater& VoronoiUpdater::operator=(VoronoiUpdater&&) noexcept = default;

bool VoronoiUpdater::insert(const ThreatField& field, uint32_t t, EdgeChanges& changes) {
  indexForChanges();
  Impl& m = *impl_;
  if (m.dt.dimension() != 2) return false;
  const Vec2 pos = field.threatPosition(t);
  const uint32_t g = field.generatorOf(t);
  const Impl::Kernel::Point_2 point(pos.x(), pos.y());
  Delaunay::Locate_type lt;
  int li = 0;
  const auto hint = m.dt.locate(point, lt, li);
  if (lt == Delaunay::VERTEX) {  // a duplicate position: the lower index stands for it
    const auto v = hint->vertex(li);
    if (g < v->info().generator) m.setGenerator(field, map_, v, g, changes);
    return true;
  }
  // The Delaunay edges of the faces in conflict are the ones whose dual goes or changes.
  std::vector<Delaunay::Face_handle> conflicts;
  m.dt.get_conflicts(point, std::back_inserter(conflicts), hint);
  std::unordered_set<uint64_t> gone;
  for (const auto& f : conflicts) m.finiteEdgesOf(f, gone, nullptr);

  const auto v = m.dt.insert(point, hint);
  v->info() = {g, m.nextSerial++};
  std::unordered_set<uint64_t> freshKeys;
  std::vector<Delaunay::Edge> fresh;
  auto f = m.dt.incident_faces(v), done = f;
  do {
    m.finiteEdgesOf(f, freshKeys, &fresh);
  } while (++f != done);
  m.replace(field, map_, gone, freshKeys, fresh, changes);
  map_.generatorCount = m.dt.number_of_vertices();
  return true;
}

bool VoronoiUpdater::remove(const ThreatField& field, uint32_t t, EdgeChanges& changes) {
  indexForChanges();
  Impl& m = *impl_;
  if (m.dt.dimension() != 2 || m.dt.number_of_vertices() <= 3) return false;
  const Vec2 pos = field.threatPosition(t);
  const uint32_t g = field.generatorOf(t);
  const auto v = m.vertexAt(pos);
  if (v == Delaunay::Vertex_handle()) return false;  // not a generator: cannot happen; rebuild
  if (v->info().generator != g) return true;         // a duplicate the triangulation never held
  if (const uint32_t next = lowestGeneratorAt(field, pos, g); next != UINT32_MAX) {
    m.setGenerator(field, map_, v, next, changes);  // another threat there stands for it now
    return true;
  }
  std::unordered_set<uint64_t> gone;
  std::unordered_set<const void*> ring;  // the vertices around v: the hole's corners
  auto f = m.dt.incident_faces(v), done = f;
  do {
    m.finiteEdgesOf(f, gone, nullptr);
  } while (++f != done);
  std::vector<Delaunay::Vertex_handle> around;
  auto c = m.dt.incident_vertices(v), cdone = c;
  do {
    ring.insert(&*c);
    around.push_back(c);
  } while (++c != cdone);

  m.dt.remove(v);
  if (m.dt.dimension() != 2) return false;  // the rest is collinear: the caller rebuilds
  // The faces that fill the hole have all their corners on the ring (others that do are
  // recomputed too, to the same edges).
  std::unordered_set<uint64_t> freshKeys;
  std::vector<Delaunay::Edge> fresh;
  for (const auto& w : around) {
    if (m.dt.is_infinite(w)) continue;
    auto g = m.dt.incident_faces(w), gdone = g;
    do {
      if (ring.count(&*g->vertex(0)) && ring.count(&*g->vertex(1)) && ring.count(&*g->vertex(2)))
        m.finiteEdgesOf(g, freshKeys, &fresh);
    } while (++g != gdone);
  }
  m.replace(field, map_, gone, freshKeys, fresh, changes);
  map_.generatorCount = m.dt.number_of_vertices();
  return true;
}

void VoronoiUpdater::renameGenerator(const ThreatField& field, uint32_t from, uint32_t to,
                                     EdgeChanges& changes) {
  indexForChanges();
  const Vec2 pos = field.generatorPosition(to);
  const auto v = impl_->vertexAt(pos);
  if (v == Delaunay::Vertex_handle()) return;
  if (v->info().generator == from) {
    impl_->setGenerator(field, map_, v, std::min(to, lowestGeneratorAt(field, pos, to)), changes);
  } else if (to < v->info().generator) {
    impl_->setGenerator(field, map_, v, to, changes);  // a duplicate that is now the lowest
  }
}

}  // namespace uav::planner
