#include "scenario/scenario.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <string_view>
#include <unordered_map>

#include "io/json/json_reader.h"
#include "io/read_file.h"
#include "planner/method_registry.h"

namespace uav::sim {

// The threat gains used when neither the threat nor the planner section gives one. They set the
// scale of threat cost against fuel cost; tune them here (docs/scenario-format.md quotes them).
const double kDefaultRadarGainKm4 = 1.0e10;
const double kDefaultSamGain = 1000.0;

namespace {

namespace json = io::json;
using json::Json;
using json::ObjectReader;
using json::Presence;
using json::Problems;
using json::Range;

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr auto kRequired = Presence::Required;
constexpr auto kOptional = Presence::Optional;

Vec2 toVec(const std::array<double, 2>& a) {
  return {a[0], a[1]};
}

/// A heading in degrees (any number) as radians in (-pi, pi]. Wrapped in degrees, where
/// std::remainder is exact, so 180 stays +pi and 540 becomes it too.
double headingFromDegrees(double degrees) {
  double wrapped = std::remainder(degrees, 360.0);
  if (wrapped <= -180.0) wrapped += 360.0;
  return wrapped * kRadPerDeg;
}

std::string formatPoint(const Vec2& p) {
  return json::formatPoint(p.x(), p.y());
}

std::string inQuotes(const std::string& s) {
  return "\"" + s + "\"";
}

// Parsed pieces with what the cross-checks need: where they came from, and which of their
// values were valid (a value that failed to parse is not checked again, to avoid echoes).

struct RadarDraft {
  planner::Radar radar;
  std::string path;
  bool positionOk = false;
  bool gainGiven = false;
};

struct SamDraft {
  planner::SamSite sam;
  std::string path;
  bool positionOk = false;
  bool gainGiven = false;
};

struct TargetDraft {
  TargetSpec target;
  std::string path;
  bool positionOk = false;
  std::vector<std::string> movePaths;
  /// Moves up to this count parsed fully, so their destinations can be followed.
  size_t validMovePrefix = 0;
  std::string requiredPath;  ///< where required_uavs was given, if it was
};

struct EventDraft {
  ThreatEvent event;
  std::string path;
  /// Time and type known: the event has a place in the timeline.
  bool placed = false;
  RadarDraft radar;
  SamDraft sam;
  TargetDraft target;  ///< add_target
  std::string idPath;  ///< path of the id it adds or removes
};

struct UavDraft {
  UavSpec uav;
  std::string path;  ///< "uav" or "uavs[i]"
  bool startOk = false;
};

struct Draft {
  Scenario scenario;
  bool battlefieldOk = false;
  std::vector<UavDraft> uavs;
  std::vector<RadarDraft> radars;
  std::vector<SamDraft> sams;
  std::vector<TargetDraft> targets;
  std::vector<EventDraft> events;
  double radarGain = kDefaultRadarGainKm4;
  double samGain = kDefaultSamGain;
};

// ---------------------------------------------------------------------------------------------
// Sections

void readBattlefield(ObjectReader& root, Draft& draft) {
  auto section = root.object("battlefield", kRequired);
  if (!section) return;
  const auto lo = section->point("min_km", kRequired);
  const auto hi = section->point("max_km", kRequired);
  section->finish();
  if (!lo || !hi) return;
  planner::Rect& rect = draft.scenario.threats.battlefield;
  rect.min = toVec(*lo);
  rect.max = toVec(*hi);
  // Work bounds: beyond these the Voronoi clipping and the APF walks would overflow or run for
  // hours rather than fail, so a file cannot make the program hang.
  const double kMaxCoordinate = 1.0e6;  // km, 25 times the Earth's circumference
  if (rect.min.cwiseAbs().maxCoeff() > kMaxCoordinate ||
      rect.max.cwiseAbs().maxCoeff() > kMaxCoordinate) {
    root.problems().add(section->path(), "coordinates beyond +-1e6 km are not supported (min_km " +
                                             formatPoint(rect.min) + ", max_km " +
                                             formatPoint(rect.max) + ")");
    return;
  }
  if (rect.max.x() <= rect.min.x() || rect.max.y() <= rect.min.y()) {
    root.problems().add(section->path(), "max_km " + formatPoint(rect.max) +
                                             " must exceed min_km " + formatPoint(rect.min) +
                                             " on both axes");
    return;
  }
  draft.battlefieldOk = true;
}

/// The keys of one UAV, in "uav" or in an element of "uavs" (where `id` is required).
UavDraft readUavFields(ObjectReader& section, bool inTeam) {
  UavDraft draft;
  draft.path = section.path();
  UavSpec& uav = draft.uav;
  if (inTeam) {
    if (auto id = section.string("id", kRequired, true)) {
      // It names the UAV's files of a run (track-ID.csv): no character a path would change.
      const bool plain =
          id->size() <= 64 && std::all_of(id->begin(), id->end(), [](unsigned char c) {
            return std::isalnum(c) || c == '-' || c == '_';
          });
      if (plain) {
        uav.id = *id;
      } else {
        section.problems().add(section.pathOf("id"),
                               inQuotes(*id) +
                                   " is not 1 to 64 letters, digits, - and _ (it "
                                   "names the UAV's files, track-ID.csv)");
      }
    }
  }
  if (auto p = section.point("start_km", kRequired)) {
    uav.start = toVec(*p);
    draft.startOk = true;
  }
  if (auto h = section.number("heading_deg", kOptional)) {
    uav.headingRad = headingFromDegrees(*h);
  }
  const auto speed = section.number("speed_km_s", kRequired, Range::above(0.0));
  if (speed) uav.speed = *speed;
  if (auto t = section.number("max_turn_deg_per_km", kRequired, Range::aboveUpTo(0.0, 180.0))) {
    uav.maxTurnRad = *t * kRadPerDeg;
  }
  if (auto r = section.number("hit_radius_km", kRequired, Range::above(0.0))) uav.hitRadius = *r;
  if (auto s = section.number("sensing_range_km", kOptional, Range::above(0.0))) {
    uav.sensingRange = *s;
  }
  uav.minSpeed = uav.maxSpeed = uav.speed;
  if (inTeam) {
    if (auto range = section.point("speed_range_km_s", kOptional, "km/s")) {
      const double lo = (*range)[0], hi = (*range)[1];
      const std::string key = section.pathOf("speed_range_km_s");
      if (!(lo > 0.0) || hi < lo) {
        section.problems().add(key, "[" + json::formatNumber(lo) + ", " + json::formatNumber(hi) +
                                        "] is not [min, max] with 0 < min <= max");
      } else if (speed && (*speed < lo || *speed > hi)) {
        section.problems().add(key, "[" + json::formatNumber(lo) + ", " + json::formatNumber(hi) +
                                        "] does not hold speed_km_s " + json::formatNumber(*speed) +
                                        ", expected min <= speed_km_s <= max");
      } else {
        uav.minSpeed = lo;
        uav.maxSpeed = hi;
      }
    }
  }
  section.finish();
  return draft;
}

/// "uav" (the paper's one UAV) or "uavs" (a team, docs/teams.md): exactly one of the two.
void readUavs(ObjectReader& root, Draft& draft) {
  const bool one = root.has("uav"), team = root.has("uavs");
  if (one && team) {
    // The team is read all the same, so that its own problems are told at once too.
    root.problems().add("uavs",
                        "given with \"uav\", expected either \"uav\" (one UAV) or "
                        "\"uavs\" (a team)");
  }
  if (!team) {
    if (auto section = root.object("uav", kRequired))
      draft.uavs.push_back(readUavFields(*section, false));
    return;
  }
  draft.scenario.isTeam = true;
  const Json* uavs = root.array("uavs", kRequired, "an array of UAVs");
  if (uavs == nullptr) return;
  if (uavs->empty() || uavs->size() > kMaxUavs) {
    root.problems().add("uavs", "holds " + std::to_string(uavs->size()) + " UAVs, expected 1 to " +
                                    std::to_string(kMaxUavs));
    return;
  }
  for (size_t i = 0; i < uavs->size(); ++i) {
    ObjectReader section((*uavs)[i], json::indexPath("uavs", i), root.problems());
    if (section.valid()) draft.uavs.push_back(readUavFields(section, true));
  }
}

void readTeam(ObjectReader& root, Draft& draft) {
  auto section = root.object("team", kOptional);
  if (!section) return;
  draft.scenario.isTeam = true;
  TeamSpec& team = draft.scenario.team;
  if (auto v = section->choice("objective", kOptional, {"total_cost", "makespan"}))
    team.objective = *v == "makespan" ? TeamObjective::Makespan : TeamObjective::TotalCost;
  if (auto v = section->number("min_separation_km", kOptional, Range::atLeast(0.0)))
    team.minSeparationKm = *v;
  if (auto v = section->choice("sensing", kOptional, {"shared", "private"}))
    team.sensing = *v == "private" ? TeamSensing::Private : TeamSensing::Shared;
  if (auto v = section->choice("allocation", kOptional, {"auto", "exact", "fast"})) {
    team.allocation = *v == "exact"  ? TeamAllocationMethod::Exact
                      : *v == "fast" ? TeamAllocationMethod::Fast
                                     : TeamAllocationMethod::Auto;
  }
  section->finish();
}

RadarDraft readRadar(const Json& value, const std::string& path, Problems& problems) {
  RadarDraft draft;
  draft.path = path;
  ObjectReader r(value, path, problems);
  if (auto id = r.string("id", kRequired, true)) draft.radar.id = *id;
  if (auto p = r.point("position_km", kRequired)) {
    draft.radar.position = toVec(*p);
    draft.positionOk = true;
  }
  if (auto k = r.number("kill_radius_km", kRequired, Range::atLeast(0.0))) {
    draft.radar.killRadius = *k;
  }
  if (auto g = r.number("gain_km4", kOptional, Range::atLeast(0.0))) {
    draft.radar.gain = *g;
    draft.gainGiven = true;
  }
  r.finish();
  return draft;
}

SamDraft readSam(const Json& value, const std::string& path, Problems& problems) {
  SamDraft draft;
  draft.path = path;
  ObjectReader r(value, path, problems);
  if (auto id = r.string("id", kRequired, true)) draft.sam.id = *id;
  if (auto p = r.point("position_km", kRequired)) {
    draft.sam.position = toVec(*p);
    draft.positionOk = true;
  }
  if (auto h = r.number("relative_height_km", kRequired, Range::atLeast(0.0))) {
    draft.sam.relativeHeight = *h;
  }
  if (auto g = r.number("gain", kOptional, Range::atLeast(0.0))) {
    draft.sam.gain = *g;
    draft.gainGiven = true;
  }
  draft.sam.range = 0.0;
  if (auto range = r.number("range_km", kOptional, Range::atLeast(0.0))) draft.sam.range = *range;
  r.finish();
  return draft;
}

/// The fields of a well-formed threat, read without the reader's messages (no strings built):
/// a field of 100,000 threats is mostly well-formed, and the reader's per-field paths and
/// expectations were most of its loading time. Anything unusual returns false, and the full
/// reader then reads the threat again and says what is wrong.
struct QuickFields {
  const Json& object;
  size_t used = 0;  ///< keys read

  const Json* find(const char* key) {
    const auto it = object.find(key);
    if (it == object.end()) return nullptr;
    ++used;
    return &*it;
  }
  bool nonNegative(const char* key, bool required, double& out) {
    const Json* v = find(key);
    if (v == nullptr) return !required;
    if (!v->is_number()) return false;
    out = v->get<double>();
    return std::isfinite(out) && out >= 0.0;
  }
  bool id(std::string& out) {
    const Json* v = find("id");
    if (v == nullptr || !v->is_string()) return false;
    out = v->get_ref<const std::string&>();
    return !out.empty();
  }
  bool position(Vec2& out) {
    const Json* v = find("position_km");
    if (v == nullptr || !v->is_array() || v->size() != 2 || !(*v)[0].is_number() ||
        !(*v)[1].is_number())
      return false;
    out = {(*v)[0].get<double>(), (*v)[1].get<double>()};
    return std::isfinite(out.x()) && std::isfinite(out.y());
  }
  bool allKnown() const { return used == object.size(); }
};

bool readRadarQuickly(const Json& value, RadarDraft& draft) {
  if (!value.is_object()) return false;
  QuickFields f{value};
  double gain = NAN;
  if (!f.id(draft.radar.id) || !f.position(draft.radar.position) ||
      !f.nonNegative("kill_radius_km", true, draft.radar.killRadius) ||
      !f.nonNegative("gain_km4", false, gain) || !f.allKnown())
    return false;
  draft.positionOk = true;
  if (!std::isnan(gain)) {
    draft.radar.gain = gain;
    draft.gainGiven = true;
  }
  return true;
}

bool readSamQuickly(const Json& value, SamDraft& draft) {
  if (!value.is_object()) return false;
  QuickFields f{value};
  double gain = NAN;
  draft.sam.range = 0.0;
  if (!f.id(draft.sam.id) || !f.position(draft.sam.position) ||
      !f.nonNegative("relative_height_km", true, draft.sam.relativeHeight) ||
      !f.nonNegative("gain", false, gain) || !f.nonNegative("range_km", false, draft.sam.range) ||
      !f.allKnown())
    return false;
  draft.positionOk = true;
  if (!std::isnan(gain)) {
    draft.sam.gain = gain;
    draft.gainGiven = true;
  }
  return true;
}

void readThreats(ObjectReader& root, Draft& draft, size_t maxThreats) {
  auto section = root.object("threats", kOptional);
  if (!section) return;
  Problems& problems = root.problems();
  const Json* radars = section->array("radars", kOptional, "an array of radars");
  const Json* sams = section->array("sams", kOptional, "an array of SAM sites");
  const size_t count = (radars ? radars->size() : 0) + (sams ? sams->size() : 0);
  if (count > maxThreats) {
    problems.add("threats", std::to_string(count) + " radars and SAM sites, more than the " +
                                std::to_string(maxThreats) +
                                " a scenario may hold (docs/scenario-format.md, \"Limits\")");
    section->finish();
    return;
  }
  if (radars) {
    const std::string base = section->pathOf("radars");
    draft.radars.reserve(radars->size());
    for (size_t i = 0; i < radars->size(); ++i) {
      RadarDraft quick;
      if (readRadarQuickly((*radars)[i], quick)) {
        quick.path = json::indexPath(base, i);
        draft.radars.push_back(std::move(quick));
      } else {
        draft.radars.push_back(readRadar((*radars)[i], json::indexPath(base, i), problems));
      }
    }
  }
  if (sams) {
    const std::string base = section->pathOf("sams");
    draft.sams.reserve(sams->size());
    for (size_t i = 0; i < sams->size(); ++i) {
      SamDraft quick;
      if (readSamQuickly((*sams)[i], quick)) {
        quick.path = json::indexPath(base, i);
        draft.sams.push_back(std::move(quick));
      } else {
        draft.sams.push_back(readSam((*sams)[i], json::indexPath(base, i), problems));
      }
    }
  }
  section->finish();
}

struct MoveStatus {
  bool ok = false;      ///< fully read: its destination can be followed
  bool timeOk = false;  ///< its time was read
};

/// Reads one move and appends it to target.moves (a placeholder when unreadable, so that
/// moves and their paths stay in step).
MoveStatus readMove(const Json& value, const std::string& path, Problems& problems,
                    TargetSpec& target) {
  ObjectReader m(value, path, problems);
  TargetMove& move = target.moves.emplace_back();
  if (!m.valid()) return {};
  bool ok = true;
  const auto at = m.number("at_s", kRequired, Range::atLeast(0.0));
  if (at) {
    move.atTime = *at;
  } else {
    ok = false;
  }
  const bool hasTo = m.has("to_km");
  const bool hasDirection = m.has("direction_deg");
  const bool hasDistance = m.has("distance_km");
  if (hasTo && (hasDirection || hasDistance)) {
    problems.add(path,
                 "gives both \"to_km\" and \"direction_deg\"/\"distance_km\", expected either "
                 "\"to_km\" or \"direction_deg\" with \"distance_km\"");
    ok = false;
  } else if (hasTo) {
    if (auto to = m.point("to_km", kRequired)) {
      move.to = toVec(*to);
    } else {
      ok = false;
    }
  } else if (hasDirection || hasDistance) {
    const auto direction = m.number("direction_deg", kRequired);
    const auto distance = m.number("distance_km", kRequired, Range::atLeast(0.0));
    if (direction && distance) {
      move.directionRad = headingFromDegrees(*direction);
      move.distance = *distance;
    } else {
      ok = false;
    }
  } else {
    problems.add(path,
                 "says nowhere to go, expected \"to_km\", or \"direction_deg\" with "
                 "\"distance_km\"");
    ok = false;
  }
  m.finish();
  return {ok, at.has_value()};
}

TargetDraft readTarget(const Json& value, const std::string& path, Problems& problems) {
  TargetDraft draft;
  draft.path = path;
  ObjectReader t(value, path, problems);
  if (auto id = t.string("id", kRequired, true)) draft.target.id = *id;
  if (auto p = t.point("position_km", kRequired)) {
    draft.target.position = toVec(*p);
    draft.positionOk = true;
  }
  if (auto n = t.integer("required_uavs", kOptional, 1, static_cast<int64_t>(kMaxUavs))) {
    draft.target.requiredUavs = static_cast<int>(*n);
    draft.requiredPath = t.pathOf("required_uavs");
  }
  if (auto w = t.number("window_s", kOptional, Range::atLeast(0.0))) draft.target.windowS = *w;
  if (const Json* moves = t.array("moves", kOptional, "an array of moves")) {
    bool prefixOk = true;
    std::optional<double> previousTime;
    for (size_t i = 0; i < moves->size(); ++i) {
      const std::string movePath = json::indexPath(t.pathOf("moves"), i);
      const MoveStatus status = readMove((*moves)[i], movePath, problems, draft.target);
      draft.movePaths.push_back(movePath);
      prefixOk = prefixOk && status.ok;
      if (prefixOk) draft.validMovePrefix = i + 1;
      if (!status.timeOk) continue;
      // Moves come in time order; equal times are applied in file order.
      const double time = draft.target.moves.back().atTime;
      if (previousTime && time < *previousTime) {
        problems.add(json::childPath(movePath, "at_s"),
                     json::formatNumber(time) + " is earlier than the previous move's " +
                         json::formatNumber(*previousTime) +
                         ", expected moves sorted by at_s, ascending");
      }
      previousTime = time;
    }
  }
  t.finish();
  return draft;
}

void readTargets(ObjectReader& root, Draft& draft) {
  const Json* targets = root.array("targets", kRequired, "an array of targets");
  if (targets == nullptr) return;
  if (targets->empty()) {
    root.problems().add(root.pathOf("targets"), "is empty, expected at least one target");
    return;
  }
  for (size_t i = 0; i < targets->size(); ++i) {
    draft.targets.push_back(
        readTarget((*targets)[i], json::indexPath(root.pathOf("targets"), i), root.problems()));
  }
}

void readApf(ObjectReader& planner, planner::ApfParams& apf) {
  auto section = planner.object("apf", kOptional);
  if (!section) return;
  if (auto v = section->number("xi", kOptional, Range::above(0.0))) apf.xi = *v;
  if (auto v = section->number("eta", kOptional, Range::atLeast(0.0))) apf.eta = *v;
  if (auto v = section->number("rho0_km", kOptional, Range::above(0.0))) apf.rho0 = *v;
  if (auto v = section->number("n", kOptional, Range::above(0.0))) apf.n = *v;
  if (auto v = section->number("step_km", kOptional, Range::above(0.0))) apf.step = *v;
  if (auto v = section->number("goal_tolerance_km", kOptional, Range::above(0.0))) {
    apf.goalTolerance = *v;
  }
  // At most 200000 steps a walk: 16 connector walks a plan stay well under a second.
  if (auto v = section->integer("max_steps", kOptional, 1, 200000))
    apf.maxSteps = static_cast<size_t>(*v);
  if (auto v = section->integer("stall_window", kOptional, 1)) {
    apf.stallWindow = static_cast<size_t>(*v);
  }
  section->finish();
}

/// The settings of the methods other than the paper's: planner.refined, .grid and .rrtstar.
void readMethodSettings(ObjectReader& planner, planner::PlannerParams& params) {
  if (auto refined = planner.object("refined", kOptional)) {
    if (auto v = refined->integer("candidates", kOptional, 1, 16))
      params.refined.candidates = static_cast<size_t>(*v);
    if (auto v = refined->integer("portal_points", kOptional, 1, 9))
      params.refined.portalPoints = static_cast<size_t>(*v);
    refined->finish();
  }
  if (auto grid = planner.object("grid", kOptional)) {
    if (auto v = grid->number("cell_km", kOptional, Range::above(0.0))) params.grid.cellKm = *v;
    grid->finish();
  }
  if (auto rrt = planner.object("rrtstar", kOptional)) {
    // At most 10^6 iterations: about a minute a plan on the paper field; no file can make the
    // program hang on it.
    if (auto v = rrt->integer("iterations", kOptional, 1, 1000000))
      params.rrtstar.iterations = static_cast<size_t>(*v);
    if (auto v = rrt->integer("seed", kOptional, 0, 4294967295LL))
      params.rrtstar.seed = static_cast<uint32_t>(*v);
    if (auto v = rrt->number("range_km", kOptional, Range::atLeast(0.0)))
      params.rrtstar.rangeKm = *v;
    rrt->finish();
  }
}

void readPlanner(ObjectReader& root, Draft& draft) {
  auto section = root.object("planner", kOptional);
  planner::PlannerParams& params = draft.scenario.planner;
  if (section) {
    if (auto v = section->choice("method", kOptional, planner::methodNames()))
      params.method = *planner::parseMethod(*v);
    if (auto v = section->number("k", kOptional, Range::closed(0.0, 1.0))) params.k = *v;
    if (auto v = section->number("radar_gain_km4", kOptional, Range::atLeast(0.0))) {
      draft.radarGain = *v;
    }
    if (auto v = section->number("sam_gain", kOptional, Range::atLeast(0.0))) draft.samGain = *v;
    if (auto v = section->integer("connector_candidates", kOptional, 1, 64)) {
      params.connectorCandidates = static_cast<size_t>(*v);
    }
    if (auto v = section->number("connector_piece_km", kOptional, Range::atLeast(0.0))) {
      params.connectorPiece = *v;
    }
    if (auto v = section->boolean("allow_direct", kOptional)) params.allowDirect = *v;
    readApf(*section, params.apf);
    readMethodSettings(*section, params);
    section->finish();
  }
  // The connectors are flown by the UAVs: no sharper per step than any can turn over one step.
  double maxTurnRad = UavSpec{}.maxTurnRad;
  if (!draft.uavs.empty()) {
    maxTurnRad = draft.uavs.front().uav.maxTurnRad;
    for (const UavDraft& u : draft.uavs) maxTurnRad = std::min(maxTurnRad, u.uav.maxTurnRad);
  }
  params.apf.maxTurn = std::min(std::numbers::pi, maxTurnRad * params.apf.step);
}

const std::vector<std::string>& eventTypes() {
  static const std::vector<std::string> types = {"add_radar", "add_sam",  "remove_threat",
                                                 "set_k",     "uav_lost", "add_target"};
  return types;
}

EventDraft readEvent(const Json& value, const std::string& path, Problems& problems) {
  EventDraft draft;
  draft.path = path;
  ObjectReader e(value, path, problems);
  if (!e.valid()) return draft;
  ThreatEvent& event = draft.event;
  const auto at = e.number("at_s", kRequired, Range::atLeast(0.0));
  if (at) event.atTime = *at;
  const auto type = e.choice("type", kRequired, eventTypes());
  if (!type) {
    // Unknown type: its other keys cannot be judged; do not call them unknown.
    for (const char* key : {"radar", "sam", "id", "k", "uav", "target"}) e.has(key);
  } else if (*type == "add_radar") {
    event.kind = ThreatEvent::Kind::AddRadar;
    if (const Json* radar = e.get("radar", kRequired, "an object (a radar)")) {
      draft.radar = readRadar(*radar, e.pathOf("radar"), problems);
      event.radar = draft.radar.radar;
      draft.idPath = json::childPath(e.pathOf("radar"), "id");
    }
  } else if (*type == "add_sam") {
    event.kind = ThreatEvent::Kind::AddSam;
    if (const Json* sam = e.get("sam", kRequired, "an object (a SAM site)")) {
      draft.sam = readSam(*sam, e.pathOf("sam"), problems);
      event.sam = draft.sam.sam;
      draft.idPath = json::childPath(e.pathOf("sam"), "id");
    }
  } else if (*type == "remove_threat") {
    event.kind = ThreatEvent::Kind::Remove;
    if (auto id = e.string("id", kRequired, true)) event.threatId = *id;
    draft.idPath = e.pathOf("id");
  } else if (*type == "uav_lost") {
    event.kind = ThreatEvent::Kind::UavLost;
    if (auto id = e.string("uav", kRequired, true)) event.uavId = *id;
    draft.idPath = e.pathOf("uav");
  } else if (*type == "add_target") {
    event.kind = ThreatEvent::Kind::AddTarget;
    if (const Json* target = e.get("target", kRequired, "an object (a target)")) {
      draft.target = readTarget(*target, e.pathOf("target"), problems);
      event.target = draft.target.target;
      draft.idPath = json::childPath(e.pathOf("target"), "id");
    }
  } else {
    event.kind = ThreatEvent::Kind::SetWeight;
    if (auto k = e.number("k", kRequired, Range::closed(0.0, 1.0))) event.k = *k;
  }
  e.finish();
  draft.placed = at.has_value() && type.has_value();
  return draft;
}

// A ceiling on a scenario's events, far above any hand-written or generated timeline (the
// shipped scenarios have at most one, a generated family at most 100 pop-ups): every event can
// replan, and every plan is recorded and written with its path, so a file of a million events
// would make outputs of gigabytes.
constexpr size_t kMaxEvents = 10000;

void readEvents(ObjectReader& root, Draft& draft) {
  const Json* events = root.array("events", kOptional, "an array of events");
  if (events == nullptr) return;
  if (events->size() > kMaxEvents) {
    root.problems().add(root.pathOf("events"),
                        std::to_string(events->size()) + " events, more than the " +
                            std::to_string(kMaxEvents) +
                            " a scenario may hold (docs/scenario-format.md, \"Limits\")");
    return;
  }
  for (size_t i = 0; i < events->size(); ++i) {
    draft.events.push_back(
        readEvent((*events)[i], json::indexPath(root.pathOf("events"), i), root.problems()));
  }
}

void readSim(ObjectReader& root, Draft& draft) {
  auto section = root.object("sim", kOptional);
  if (!section) return;
  SimSpec& sim = draft.scenario.sim;
  if (auto v = section->number("dt_s", kOptional, Range::above(0.0))) sim.dt = *v;
  if (auto v = section->number("time_limit_s", kOptional, Range::above(0.0))) sim.timeLimit = *v;
  constexpr double kMaxSteps = 1.0e7;  // a bound on the run's length, so no file can make it hang
  if (sim.dt > sim.timeLimit) {
    // One step would carry the run past its limit (a hit at t = 1e300 s, reported as in time).
    root.problems().add(section->pathOf("dt_s"), json::formatNumber(sim.dt) +
                                                     " s is longer than time_limit_s (" +
                                                     json::formatNumber(sim.timeLimit) +
                                                     " s); expected a step no longer than the run");
  } else if (sim.timeLimit / sim.dt > kMaxSteps) {
    root.problems().add(
        section->path(),
        "time_limit_s / dt_s = " + json::formatNumber(sim.timeLimit / sim.dt) +
            " steps; at most 1e7 steps are allowed (raise dt_s or lower time_limit_s)");
  }
  if (auto v = section->choice("target_order", kOptional, {"scenario", "least_cost"})) {
    sim.order = *v == "least_cost" ? TargetOrder::LeastCost : TargetOrder::Scenario;
  }
  section->finish();
}

void readRender(ObjectReader& root, Draft& draft) {
  auto section = root.object("render", kOptional);
  if (!section) return;
  RenderSpec& render = draft.scenario.render;
  if (auto v = section->integer("width_px", kOptional, 16, 8192))
    render.width = static_cast<int>(*v);
  if (auto v = section->integer("height_px", kOptional, 16, 8192)) {
    render.height = static_cast<int>(*v);
  }
  if (auto v = section->string("title", kOptional)) render.title = *v;
  section->finish();
}

void readGeo(ObjectReader& root, Draft& draft) {
  auto section = root.object("geo", kOptional);
  if (!section) return;
  if (auto p = section->point("origin_deg", kRequired, "degrees")) {
    const double lat = (*p)[0], lon = (*p)[1];
    if (lat < -90.0 || lat > 90.0 || lon < -180.0 || lon > 180.0) {
      section->problems().add(section->pathOf("origin_deg"),
                              "[" + json::formatNumber(lat) + ", " + json::formatNumber(lon) +
                                  "] is not [latitude, longitude] with latitude in [-90, 90] and "
                                  "longitude in [-180, 180]");
    } else {
      draft.scenario.geo = GeoSpec{lat, lon};
    }
  }
  section->finish();
}

// ---------------------------------------------------------------------------------------------
// Checks across sections

void applyDefaultGains(Draft& draft) {
  for (auto& r : draft.radars) {
    if (!r.gainGiven) r.radar.gain = draft.radarGain;
  }
  for (auto& s : draft.sams) {
    if (!s.gainGiven) s.sam.gain = draft.samGain;
  }
  for (auto& e : draft.events) {
    if (e.event.kind == ThreatEvent::Kind::AddRadar && !e.radar.gainGiven) {
      e.event.radar.gain = draft.radarGain;
    }
    if (e.event.kind == ThreatEvent::Kind::AddSam && !e.sam.gainGiven) {
      e.event.sam.gain = draft.samGain;
    }
  }
}

std::string describeRect(const planner::Rect& r) {
  return "[" + json::formatNumber(r.min.x()) + ", " + json::formatNumber(r.max.x()) + "] x [" +
         json::formatNumber(r.min.y()) + ", " + json::formatNumber(r.max.y()) + "] km";
}

void checkInside(const Draft& draft, Problems& problems, const std::string& path,
                 const std::string& what, const Vec2& p) {
  const planner::Rect& field = draft.scenario.threats.battlefield;
  if (field.contains(p)) return;
  problems.add(path,
               what + formatPoint(p) + " lies outside the battlefield " + describeRect(field));
}

void checkPositions(const Draft& draft, Problems& problems) {
  if (!draft.battlefieldOk) return;
  for (const auto& r : draft.radars) {
    if (r.positionOk) checkInside(draft, problems, r.path + ".position_km", "", r.radar.position);
  }
  for (const auto& s : draft.sams) {
    if (s.positionOk) checkInside(draft, problems, s.path + ".position_km", "", s.sam.position);
  }
  for (const UavDraft& u : draft.uavs) {
    if (u.startOk) checkInside(draft, problems, u.path + ".start_km", "", u.uav.start);
  }
  auto checkTarget = [&](const TargetDraft& t) {
    if (!t.positionOk) return;
    checkInside(draft, problems, t.path + ".position_km", "", t.target.position);
    Vec2 p = t.target.position;
    for (size_t i = 0; i < t.validMovePrefix; ++i) {
      p = t.target.moves[i].destination(p);
      checkInside(draft, problems, t.movePaths[i], "destination ", p);
    }
  };
  for (const auto& t : draft.targets) checkTarget(t);
  for (const auto& e : draft.events) {
    if (e.event.kind == ThreatEvent::Kind::AddTarget) checkTarget(e.target);
    if (e.event.kind == ThreatEvent::Kind::AddRadar && e.radar.positionOk) {
      checkInside(draft, problems, e.radar.path + ".position_km", "", e.event.radar.position);
    }
    if (e.event.kind == ThreatEvent::Kind::AddSam && e.sam.positionOk) {
      checkInside(draft, problems, e.sam.path + ".position_km", "", e.event.sam.position);
    }
  }
}

/// A method's settings must be usable on the battlefield (the grid method's explicit cell_km
/// must give at most 4e6 cells; method_registry.h). Checked only for the scenario's method
/// (another method never reads them; the command line's --method checks its own,
/// cli::applyMethod).
void checkMethodSettings(const Draft& draft, Problems& problems) {
  if (!draft.battlefieldOk) return;
  const Scenario& sc = draft.scenario;
  if (auto p =
          planner::methodSettingsProblem(sc.planner.method, sc.planner, sc.threats.battlefield))
    problems.add(p->key, p->why);
}

}  // namespace

void checkMethodSettings(planner::Method method, const Scenario& sc, const std::string& how) {
  if (auto p = planner::methodSettingsProblem(method, sc.planner, sc.threats.battlefield))
    throw io::InputError({sc.sourcePath + ": " + p->key + ": " + p->why + " (the " +
                          std::string(method.name()) + " method, " + how + ")"});
}

namespace {

/// Radar and SAM ids share one name space; target ids have their own.
void checkIds(const Draft& draft, Problems& problems) {
  // Views of the drafts' own strings (no copies: a field may hold a million threats).
  std::unordered_map<std::string_view, const std::string*> threatIds;  // id -> path of first use
  threatIds.reserve(draft.radars.size() + draft.sams.size());
  auto claim = [&](const std::string& id, const std::string& path) {
    if (id.empty()) return;  // already reported as missing or empty
    const auto [it, fresh] = threatIds.emplace(id, &path);
    if (!fresh) {
      problems.add(path + ".id", inQuotes(id) + " is already the id of " + *it->second +
                                     ", expected ids unique across radars and SAM sites");
    }
  };
  for (const auto& r : draft.radars) claim(r.radar.id, r.path);
  for (const auto& s : draft.sams) claim(s.sam.id, s.path);

  std::map<std::string, std::string> targetIds;
  auto claimTarget = [&](const TargetDraft& t) {
    if (t.target.id.empty()) return;
    const auto [it, fresh] = targetIds.emplace(t.target.id, t.path);
    if (!fresh) {
      problems.add(t.path + ".id", inQuotes(t.target.id) + " is already the id of " + it->second +
                                       ", expected unique target ids");
    }
  };
  for (const auto& t : draft.targets) claimTarget(t);
  for (const auto& e : draft.events)
    if (e.event.kind == ThreatEvent::Kind::AddTarget) claimTarget(e.target);
}

void checkKillZones(const Draft& draft, Problems& problems) {
  auto check = [&](const std::string& path, const std::string& who, const Vec2& p) {
    for (const auto& r : draft.radars) {
      if (!r.positionOk) continue;
      const double d = (p - r.radar.position).norm();
      if (d < r.radar.killRadius) {
        problems.add(path, who + " starts inside the kill zone of radar " + inQuotes(r.radar.id) +
                               " (" + json::formatNumber(d) + " km from it, kill radius " +
                               json::formatNumber(r.radar.killRadius) + " km)");
      }
    }
  };
  for (const UavDraft& u : draft.uavs) {
    if (u.startOk)
      check(u.path + ".start_km", draft.scenario.isTeam ? "UAV " + inQuotes(u.uav.id) : "the UAV",
            u.uav.start);
  }
  for (const auto& t : draft.targets) {
    if (t.positionOk)
      check(t.path + ".position_km", "target " + inQuotes(t.target.id), t.target.position);
  }
  for (const auto& e : draft.events) {
    const TargetDraft& t = e.target;
    if (e.event.kind == ThreatEvent::Kind::AddTarget && t.positionOk)
      check(t.path + ".position_km", "target " + inQuotes(t.target.id), t.target.position);
  }
}

/// A team's checks: UAV ids unique, no target needing more UAVs than the team has, a lost UAV
/// one of the team (lost once), an added target's moves after it appears. Also decides
/// isTeam from the team's keys.
void checkTeam(Draft& draft, Problems& problems) {
  std::map<std::string, std::string> uavIds;  // id -> path
  for (const UavDraft& u : draft.uavs) {
    if (!draft.scenario.isTeam || u.uav.id.empty()) continue;
    const auto [it, fresh] = uavIds.emplace(u.uav.id, u.path);
    if (!fresh)
      problems.add(u.path + ".id", inQuotes(u.uav.id) + " is already the id of " + it->second +
                                       ", expected unique UAV ids");
  }
  // Starts closer than the separation would be a conflict before anything flies.
  const double minSep = draft.scenario.team.minSeparationKm;
  for (size_t i = 0; draft.scenario.isTeam && i < draft.uavs.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      const UavDraft &a = draft.uavs[j], &b = draft.uavs[i];
      const double d = (a.uav.start - b.uav.start).norm();
      if (a.startOk && b.startOk && d < minSep) {
        problems.add(b.path + ".start_km", json::formatNumber(d) + " km from the start of UAV " +
                                               inQuotes(a.uav.id) +
                                               ", closer than team.min_separation_km (" +
                                               json::formatNumber(minSep) + " km)");
        break;
      }
    }
  }
  const size_t team = draft.uavs.size();
  auto checkRequired = [&](const TargetDraft& t) {
    if (t.target.requiredUavs > 1) draft.scenario.isTeam = true;
    if (!t.requiredPath.empty() && !draft.uavs.empty() &&
        static_cast<size_t>(t.target.requiredUavs) > team)
      problems.add(t.requiredPath, std::to_string(t.target.requiredUavs) +
                                       " UAVs at once, but the scenario has " +
                                       std::to_string(team) + (team == 1 ? " UAV" : " UAVs"));
  };
  for (const TargetDraft& t : draft.targets) checkRequired(t);
  std::map<std::string, std::string> lost;  // id -> path of the event
  for (const EventDraft& e : draft.events) {
    if (e.event.kind == ThreatEvent::Kind::AddTarget) {
      draft.scenario.isTeam = true;
      checkRequired(e.target);
      for (size_t i = 0; i < e.target.target.moves.size() && i < e.target.movePaths.size(); ++i) {
        const double at = e.target.target.moves[i].atTime;
        if (e.placed && at < e.event.atTime)
          problems.add(json::childPath(e.target.movePaths[i], "at_s"),
                       json::formatNumber(at) + " is before the target appears (at_s " +
                           json::formatNumber(e.event.atTime) + "), expected its moves after");
      }
    }
    if (e.event.kind != ThreatEvent::Kind::UavLost) continue;
    draft.scenario.isTeam = true;
    const std::string& id = e.event.uavId;
    if (id.empty()) continue;  // reported
    const bool known = std::any_of(draft.uavs.begin(), draft.uavs.end(),
                                   [&](const UavDraft& u) { return u.uav.id == id; });
    if (!known) {
      std::vector<std::string> ids;
      for (const UavDraft& u : draft.uavs) ids.push_back(u.uav.id);
      problems.add(e.idPath, inQuotes(id) + " is not a UAV of the scenario, expected one of " +
                                 json::quotedList(ids));
    } else if (const auto [it, fresh] = lost.emplace(id, e.path); !fresh) {
      problems.add(e.idPath, inQuotes(id) + " is already lost by " + it->second +
                                 ", expected each UAV lost at most once");
    }
  }
}

/// Events sorted stably by time; a remove must name a threat present then, an add a new id.
std::vector<const EventDraft*> checkEventTimeline(const Draft& draft, Problems& problems) {
  std::vector<const EventDraft*> order;
  for (const auto& e : draft.events) order.push_back(&e);
  std::stable_sort(order.begin(), order.end(), [](const EventDraft* a, const EventDraft* b) {
    return a->event.atTime < b->event.atTime;
  });

  if (order.empty()) return order;          // no events: nothing to check against the threats
  std::map<std::string, std::string> live;  // id -> where it was introduced
  for (const auto& r : draft.radars) {
    if (!r.radar.id.empty()) live.emplace(r.radar.id, r.path);
  }
  for (const auto& s : draft.sams) {
    if (!s.sam.id.empty()) live.emplace(s.sam.id, s.path);
  }
  for (const EventDraft* e : order) {
    if (!e->placed) continue;
    const std::string at = json::formatNumber(e->event.atTime) + " s";
    std::string id;
    switch (e->event.kind) {
      case ThreatEvent::Kind::AddRadar:
        id = e->event.radar.id;
        break;
      case ThreatEvent::Kind::AddSam:
        id = e->event.sam.id;
        break;
      case ThreatEvent::Kind::Remove:
        id = e->event.threatId;
        break;
      case ThreatEvent::Kind::SetWeight:
      case ThreatEvent::Kind::UavLost:
      case ThreatEvent::Kind::AddTarget:
        continue;
    }
    if (id.empty()) continue;  // already reported
    if (e->event.kind == ThreatEvent::Kind::Remove) {
      if (live.erase(id) == 0) {
        problems.add(e->idPath, "no threat " + inQuotes(id) + " exists at " + at +
                                    ", expected the id of a radar or SAM site in threats or "
                                    "added by an earlier event (and not yet removed)");
      }
    } else {
      const auto [it, fresh] = live.emplace(id, e->path);
      if (!fresh) {
        problems.add(e->idPath, inQuotes(id) + " is already in use at " + at + " (by " +
                                    it->second + "), expected a new threat id");
      }
    }
  }
  return order;
}

}  // namespace

Scenario parseScenario(const std::string& jsonText, const std::string& sourceName,
                       const ScenarioLimits& limits) {
  Problems problems(sourceName);
  const std::optional<Json> document = json::parseJson(jsonText, problems);
  if (!document) throw io::InputError(problems.list());

  Draft draft;
  draft.scenario.sourcePath = sourceName;
  ObjectReader root(*document, "", problems);
  if (auto name = root.string("name", kRequired, true)) draft.scenario.name = *name;
  if (auto d = root.string("description", kOptional)) draft.scenario.description = *d;
  readBattlefield(root, draft);
  readUavs(root, draft);
  readTeam(root, draft);
  readThreats(root, draft, limits.maxThreats);
  readTargets(root, draft);
  readPlanner(root, draft);
  readEvents(root, draft);
  readSim(root, draft);
  readRender(root, draft);
  readGeo(root, draft);
  root.finish();

  applyDefaultGains(draft);
  checkPositions(draft, problems);
  checkMethodSettings(draft, problems);
  checkIds(draft, problems);
  checkKillZones(draft, problems);
  checkTeam(draft, problems);
  const std::vector<const EventDraft*> timeline = checkEventTimeline(draft, problems);
  if (!problems.empty()) throw io::InputError(problems.list());

  Scenario& scenario = draft.scenario;
  scenario.threats.radars.reserve(draft.radars.size());
  scenario.threats.sams.reserve(draft.sams.size());
  for (auto& r : draft.radars) scenario.threats.radars.push_back(std::move(r.radar));
  for (auto& s : draft.sams) scenario.threats.sams.push_back(std::move(s.sam));
  for (const auto& t : draft.targets) scenario.targets.push_back(t.target);
  for (const UavDraft& u : draft.uavs) scenario.uavs.push_back(u.uav);
  scenario.uav = scenario.uavs.front();
  for (const EventDraft* e : timeline) scenario.events.push_back(e->event);
  return scenario;
}

std::string readScenarioFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw io::InputError({path + ": cannot read the file: it is a directory, expected a "
                                 "scenario file (JSON)"});
  }
  return io::readWholeFile(path);
}

Scenario loadScenario(const std::string& path) {
  return parseScenario(readScenarioFile(path), path);
}

}  // namespace uav::sim
