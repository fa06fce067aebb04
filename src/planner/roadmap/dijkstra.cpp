#include "planner/roadmap/dijkstra.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <tuple>

namespace uav::planner {

Graph::Graph(uint32_t nodeCount, const std::vector<std::pair<uint32_t, uint32_t>>& ends,
             const std::vector<double>& weights) {
  assign(nodeCount, ends, weights);
}

void Graph::assign(uint32_t nodeCount, const std::vector<std::pair<uint32_t, uint32_t>>& ends,
                   const std::vector<double>& weights) {
  // Counting sort into the compact form (one allocation, not one list per node: at 300,000
  // edges the lists' allocations were most of a replan's graph rebuild), then each node's few
  // arcs sorted by (to, edge). first_ holds the running offsets (one more than the nodes) until
  // the arcs are placed.
  auto usable = [&](size_t i) { return std::isfinite(weights[i]) && weights[i] >= 0.0; };
  std::vector<uint32_t>& offsets = first_;
  offsets.assign(static_cast<size_t>(nodeCount) + 1, 0);
  for (size_t i = 0; i < ends.size(); ++i) {
    if (!usable(i)) continue;
    ++offsets[ends[i].first + 1];
    ++offsets[ends[i].second + 1];
  }
  for (uint32_t v = 0; v < nodeCount; ++v) offsets[v + 1] += offsets[v];
  const uint32_t total = offsets.back();
  arcs_.resize(total);
  // Each node's arcs placed from its end backwards (offsets[v + 1] counts down to v's start,
  // no cursor array to allocate); the order within a node is the sort's below.
  for (size_t i = 0; i < ends.size(); ++i) {
    if (!usable(i)) continue;
    const auto [a, b] = ends[i];
    arcs_[--offsets[a + 1]] = {b, static_cast<uint32_t>(i), weights[i]};
    arcs_[--offsets[b + 1]] = {a, static_cast<uint32_t>(i), weights[i]};
  }
  // offsets[v + 1] is now v's start.
  last_.resize(nodeCount);
  capacity_.resize(nodeCount);
  for (uint32_t v = 0; v < nodeCount; ++v) {
    last_[v] = v + 1 < nodeCount ? offsets[v + 2] : total;
    capacity_[v] = last_[v] - offsets[v + 1];
  }
  std::copy(offsets.begin() + 1, offsets.end(), offsets.begin());
  first_.pop_back();
  edgeEnds_ = ends;
  slotA_.assign(ends.size(), kNoSlot);
  slotB_.assign(ends.size(), kNoSlot);
  for (uint32_t v = 0; v < nodeCount; ++v) sortAndRecordSlots(v);
}

void Graph::sortAndRecordSlots(uint32_t v) {
  // A node has a handful of arcs: insertion sort, without std::sort's set-up per node (with
  // std::sort the sorts were 2.7 of the 6.7 ms of a 250,000-node graph). (to, edge) is a total
  // order: the result is std::sort's.
  const auto before = [](const Arc& x, const Arc& y) {
    return std::tie(x.to, x.edge) < std::tie(y.to, y.edge);
  };
  Arc* first = arcs_.data() + first_[v];
  Arc* last = arcs_.data() + last_[v];
  for (Arc* i = first + (first != last ? 1 : 0); i < last; ++i) {
    const Arc x = *i;
    Arc* j = i;
    for (; j > first && before(x, *(j - 1)); --j) *j = *(j - 1);
    *j = x;
  }
  for (uint32_t p = first_[v]; p < last_[v]; ++p) {
    const uint32_t e = arcs_[p].edge;
    const auto [a, b] = edgeEnds_[e];
    // A loop's two arcs are both at v, side by side after the sort: the first is slot A.
    const bool second = a == b && p > first_[v] && arcs_[p - 1].edge == e;
    (v == a && !second ? slotA_ : slotB_)[e] = p;
  }
}

void Graph::patch(uint32_t nodeCount, uint32_t edgeCount, std::vector<EdgeUpdate> updates) {
  if (nodeCount < this->nodeCount())
    throw std::invalid_argument("Graph::patch: nodes can be added, not removed");
  const auto byId = [](const EdgeUpdate& x, const EdgeUpdate& y) { return x.id < y.id; };
  if (!std::is_sorted(updates.begin(), updates.end(), byId))
    std::sort(updates.begin(), updates.end(), byId);
  // Checked before anything changes: a refused patch leaves the graph as it was.
  for (size_t i = 0; i < updates.size(); ++i) {
    if (updates[i].id >= edgeCount || (i > 0 && updates[i].id == updates[i - 1].id))
      throw std::invalid_argument("Graph::patch: an update's edge id is past the edges or twice");
    if (updates[i].a >= nodeCount || updates[i].b >= nodeCount)
      throw std::invalid_argument("Graph::patch: an edge's end is past the nodes");
  }
  const auto usable = [](double w) { return std::isfinite(w) && w >= 0.0; };
  const uint32_t oldEdges = this->edgeCount();
  std::vector<uint32_t> dirty;       // nodes whose arcs are re-sorted
  std::vector<uint32_t> structural;  // edges (below edgeCount) whose old arcs go, ascending
  std::vector<std::pair<uint32_t, Arc>> arriving;  // new arcs, by node
  auto leave = [&](uint32_t id) {
    if (slotA_[id] == kNoSlot) return;
    dirty.push_back(edgeEnds_[id].first);
    dirty.push_back(edgeEnds_[id].second);
  };
  for (uint32_t id = edgeCount; id < oldEdges; ++id) leave(id);
  // Weights first, where the arcs still are: a dirty node's rewrite below copies them along.
  for (const EdgeUpdate& u : updates) {
    const bool wasKept = u.id < oldEdges && slotA_[u.id] != kNoSlot;
    const bool kept = usable(u.weight);
    if (wasKept && kept && edgeEnds_[u.id] == std::pair{u.a, u.b}) {
      arcs_[slotA_[u.id]].weight = u.weight;
      arcs_[slotB_[u.id]].weight = u.weight;
      continue;
    }
    if (u.id < oldEdges) leave(u.id);
    structural.push_back(u.id);
    if (kept) {
      arriving.push_back({u.a, Arc{u.b, u.id, u.weight}});
      arriving.push_back({u.b, Arc{u.a, u.id, u.weight}});
      dirty.push_back(u.a);
      dirty.push_back(u.b);
    }
  }
  edgeEnds_.resize(edgeCount);
  slotA_.resize(edgeCount, kNoSlot);
  slotB_.resize(edgeCount, kNoSlot);
  for (const EdgeUpdate& u : updates) {
    if (!std::binary_search(structural.begin(), structural.end(), u.id)) continue;
    edgeEnds_[u.id] = {u.a, u.b};
    slotA_[u.id] = slotB_[u.id] = kNoSlot;  // set again where its arcs land
  }
  first_.resize(nodeCount, 0);
  last_.resize(nodeCount, 0);
  capacity_.resize(nodeCount, 0);

  std::sort(dirty.begin(), dirty.end());
  dirty.erase(std::unique(dirty.begin(), dirty.end()), dirty.end());
  std::sort(arriving.begin(), arriving.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<Arc> scratch;
  auto next = arriving.begin();
  for (uint32_t v : dirty) {
    scratch.clear();
    for (uint32_t p = first_[v]; p < last_[v]; ++p) {
      const uint32_t e = arcs_[p].edge;
      if (e < edgeCount && !std::binary_search(structural.begin(), structural.end(), e))
        scratch.push_back(arcs_[p]);
    }
    while (next != arriving.end() && next->first < v) ++next;
    for (; next != arriving.end() && next->first == v; ++next) scratch.push_back(next->second);
    const auto size = static_cast<uint32_t>(scratch.size());
    if (size > capacity_[v]) {  // moved to the end, with room for two more arcs
      first_[v] = static_cast<uint32_t>(arcs_.size());
      capacity_[v] = size + 2;
      arcs_.resize(arcs_.size() + capacity_[v]);
    }
    std::copy(scratch.begin(), scratch.end(), arcs_.begin() + first_[v]);
    last_[v] = first_[v] + size;
    sortAndRecordSlots(v);
  }
}

std::vector<ShortestPath> dijkstra(const Graph& g, const std::vector<Source>& sources,
                                   const std::vector<uint32_t>& targets,
                                   const std::vector<double>& targetExtra) {
  return dijkstraWith(
      g, [](const Graph::Arc& a) { return a.weight; }, sources, targets, targetExtra);
}

}  // namespace uav::planner
