#pragma once
// A scale scenario (docs/performance.md, "Scale"): bench_scale's seeded field
// (planner::scaleField) as a scenario, with three targets that each move once. Written to a file
// by scale_scenario (for timing a whole `uavsim run`), parsed from text by bench_scale (loading).
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "planner/field_generators.h"

namespace uav::bench {
namespace detail {

using uav::planner::Vec2;

/// The nearest point to `want` (on a spiral of 10 km steps) at least 20 km outside every kill zone.
inline Vec2 clearOf(const uav::planner::ThreatField& f, Vec2 want) {
  for (int k = 0; k < 100000; ++k) {
    const double a = 0.5 * k, r = 10.0 * std::sqrt(static_cast<double>(k));
    const Vec2 p = want + r * Vec2(std::cos(a), std::sin(a));
    if (f.radarMargin(p) > 20.0 && f.battlefield.contains(p)) return p;
  }
  return want;
}

inline nlohmann::json point(const Vec2& p) {
  return {p.x(), p.y()};
}

}  // namespace detail

inline nlohmann::json scaleScenarioJson(int radars, bool clustered) {
  using detail::point;
  using uav::planner::Vec2;
  const auto field = uav::planner::scaleField(
      800 + radars, radars,
      clustered ? uav::planner::FieldLayout::Clustered : uav::planner::FieldLayout::Uniform);
  nlohmann::json j;
  j["name"] = "scale-" + std::to_string(radars) + (clustered ? "-clustered" : "-uniform");
  j["description"] = "bench_scale's seeded field as a mission: three targets that move once";
  j["battlefield"] = {{"min_km", point(field.battlefield.min)},
                      {"max_km", point(field.battlefield.max)}};
  j["uav"] = {{"start_km", {200, 200}},
              {"speed_km_s", 0.25},
              {"max_turn_deg_per_km", 60},
              {"hit_radius_km", 2}};
  j["sim"] = {{"dt_s", 4}, {"time_limit_s", 200000}};
  for (const auto& r : field.radars)
    j["threats"]["radars"].push_back({{"id", r.id},
                                      {"position_km", point(r.position)},
                                      {"kill_radius_km", r.killRadius},
                                      {"gain_km4", r.gain}});
  for (const auto& s : field.sams)
    j["threats"]["sams"].push_back({{"id", s.id},
                                    {"position_km", point(s.position)},
                                    {"relative_height_km", s.relativeHeight},
                                    {"gain", s.gain},
                                    {"range_km", s.range}});
  const Vec2 wants[3][2] = {
      {{3800, 3800}, {3600, 3300}}, {{3700, 600}, {3300, 900}}, {{600, 3600}, {900, 3300}}};
  for (int t = 0; t < 3; ++t) {
    const Vec2 at = detail::clearOf(field, wants[t][0]);
    const Vec2 to = detail::clearOf(field, wants[t][1]);
    j["targets"].push_back({{"id", "T" + std::to_string(t + 1)},
                            {"position_km", point(at)},
                            {"moves", {{{"at_s", 2000 + 12000 * t}, {"to_km", point(to)}}}}});
  }
  return j;
}

}  // namespace uav::bench
