#include "planner/cost/threat_sums.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace uav::planner {

/// The split sums: one for the radars, one per distinct SAM height (the slant kernel depends on
/// it; fields have few distinct heights).
struct ThreatSums::Split {
  std::unique_ptr<SplitSum<InverseFourthKernel>> radars;
  std::vector<SplitSum<InverseSlantKernel>> samGroups;
  // Threats added after construction that no grid can take (radars into a field built without
  // any, SAM sites of a height no group has): summed exactly.
  std::vector<Radar> looseRadars;
  std::vector<SamSite> looseSams;
};

namespace {

/// Mean spacing of n points spread over the field's battlefield and their own extent, km.
double meanSpacing(const Rect& box, size_t n) {
  const double area = std::max(box.width() * box.height(), 1e-12);
  return std::sqrt(area / static_cast<double>(std::max<size_t>(n, 1)));
}

Rect extent(const ThreatField& field) {
  Rect box = field.battlefield;
  for (const Radar& r : field.radars) {
    box.min = box.min.cwiseMin(r.position);
    box.max = box.max.cwiseMax(r.position);
  }
  for (const SamSite& s : field.sams) {
    box.min = box.min.cwiseMin(s.position);
    box.max = box.max.cwiseMax(s.position);
  }
  return box;
}

SplitGrid gridFor(double smoothing, const ThreatSumOptions& o) {
  const double relativeError = o.relativeError;
  SplitGrid g;
  g.smoothing = smoothing;
  g.spacingOverSmoothing = o.spacingOverSmoothing;
  g.tail = 0.1 * relativeError;  // the cutoff's share of the error budget
  return g;
}

}  // namespace

ThreatSums::ThreatSums(const ThreatField& field, const ThreatSumOptions& options) {
  exact_ = field.threatCount() <= options.exactUpTo;
  if (exact_) {
    exactField_ = field;
    return;
  }
  split_ = std::make_unique<Split>();
  const Rect box = extent(field);
  if (!field.radars.empty()) {
    std::vector<Vec2> at;
    std::vector<double> gain;
    for (const Radar& r : field.radars) {
      at.push_back(r.position);
      gain.push_back(r.gain);
    }
    InverseFourthKernel k;
    k.a = options.smoothingOverSpacing * meanSpacing(box, at.size());
    split_->radars = std::make_unique<SplitSum<InverseFourthKernel>>(
        k, std::move(at), std::move(gain), field.battlefield, gridFor(k.a, options));
  }
  // Sites with dh = 0 contribute nothing (K dh / slant = 0 wherever slant > 0).
  std::map<double, std::vector<const SamSite*>> byHeight;
  for (const SamSite& s : field.sams) {
    if (s.relativeHeight != 0.0) byHeight[s.relativeHeight].push_back(&s);
  }
  for (const auto& [height, sites] : byHeight) {
    std::vector<Vec2> at;
    std::vector<double> weight;
    for (const SamSite* s : sites) {
      at.push_back(s->position);
      weight.push_back(s->gain * s->relativeHeight);
    }
    InverseSlantKernel k;
    k.height = height;
    // Half the radars' ratio: the SAM sum is mostly far field, so a shorter split keeps the
    // erfc evaluations of the short-range part few (the grid it needs is no finer than the
    // radars', the sites being four times sparser).
    k.b = 0.5 * options.smoothingOverSpacing * meanSpacing(box, at.size());
    split_->samGroups.emplace_back(k, std::move(at), std::move(weight), field.battlefield,
                                   gridFor(k.b, options));
  }
}

ThreatSums::~ThreatSums() = default;
ThreatSums::ThreatSums(ThreatSums&&) noexcept = default;
ThreatSums& ThreatSums::operator=(ThreatSums&&) noexcept = default;

double ThreatSums::radar(const Vec2& q) const {
  if (exact_) {
    double sum = 0.0;
    for (const Radar& r : exactField_.radars) sum += radarTerm(r, q);
    return sum;
  }
  double sum = split_->radars ? (*split_->radars)(q) : 0.0;
  for (const Radar& r : split_->looseRadars) sum += radarTerm(r, q);
  return sum;
}

double ThreatSums::sam(const Vec2& q) const {
  if (exact_) {
    double sum = 0.0;
    for (const SamSite& s : exactField_.sams) sum += samTerm(s, q);
    return sum;
  }
  double sum = 0.0;
  for (const auto& group : split_->samGroups) sum += group(q);
  for (const SamSite& s : split_->looseSams) sum += samTerm(s, q);
  return sum;
}

void ThreatSums::samples(const std::array<Vec2, 3>& q, std::array<double, 3>& radar,
                         std::array<double, 3>& sam) const {
  if (exact_) {
    for (int i = 0; i < 3; ++i) {
      radar[i] = this->radar(q[i]);
      sam[i] = this->sam(q[i]);
    }
    return;
  }
  radar = {0.0, 0.0, 0.0};
  if (split_->radars) (*split_->radars)(q, radar);
  sam = {0.0, 0.0, 0.0};
  std::array<double, 3> group{};
  for (const auto& g : split_->samGroups) {
    g(q, group);
    for (int i = 0; i < 3; ++i) sam[i] += group[i];
  }
  for (int i = 0; i < 3; ++i) {
    for (const Radar& r : split_->looseRadars) radar[i] += radarTerm(r, q[i]);
    for (const SamSite& s : split_->looseSams) sam[i] += samTerm(s, q[i]);
  }
}

namespace {
/// Erases the first element equal to x by `same`; false when there is none.
template <class T, class Same>
bool eraseFirst(std::vector<T>& v, const T& x, Same same) {
  const auto it = std::find_if(v.begin(), v.end(), [&](const T& y) { return same(x, y); });
  if (it == v.end()) return false;
  v.erase(it);
  return true;
}
bool sameRadar(const Radar& a, const Radar& b) {
  return a.position == b.position && a.gain == b.gain;
}
bool sameSam(const SamSite& a, const SamSite& b) {
  return a.position == b.position && a.gain == b.gain && a.relativeHeight == b.relativeHeight;
}
}  // namespace

void ThreatSums::add(const Radar& r) {
  ++changes_;
  if (exact_) {
    exactField_.radars.push_back(r);
  } else if (split_->radars) {
    split_->radars->add(r.position, r.gain);
  } else {
    split_->looseRadars.push_back(r);
  }
}

void ThreatSums::add(const SamSite& s) {
  ++changes_;
  if (exact_) {
    exactField_.sams.push_back(s);
    return;
  }
  if (s.relativeHeight == 0.0) return;  // contributes nothing (see the constructor)
  for (auto& group : split_->samGroups) {
    if (group.kernel().height == s.relativeHeight) {
      group.add(s.position, s.gain * s.relativeHeight);
      return;
    }
  }
  split_->looseSams.push_back(s);
}

bool ThreatSums::remove(const Radar& r) {
  ++changes_;
  if (exact_) return eraseFirst(exactField_.radars, r, sameRadar);
  if (eraseFirst(split_->looseRadars, r, sameRadar)) return true;
  return split_->radars && split_->radars->remove(r.position, r.gain);
}

bool ThreatSums::remove(const SamSite& s) {
  ++changes_;
  if (exact_) return eraseFirst(exactField_.sams, s, sameSam);
  if (s.relativeHeight == 0.0) return true;
  if (eraseFirst(split_->looseSams, s, sameSam)) return true;
  for (auto& group : split_->samGroups) {
    if (group.kernel().height == s.relativeHeight)
      return group.remove(s.position, s.gain * s.relativeHeight);
  }
  return false;
}

}  // namespace uav::planner
