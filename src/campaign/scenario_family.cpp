#include "campaign/scenario_family.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "campaign/portable_random.h"
#include "planner/method.h"

namespace uav::campaign {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

constexpr int kMaxCount = 1000000;
constexpr int kMaxThreats = 100000;  // a generated family is for campaigns, not scale tests
constexpr int kMaxTargets = 5;
constexpr int kMaxMoves = 10;
constexpr int kMaxPopups = 100;
constexpr double kClearanceKm = 2.0;  // free points keep this far outside every kill zone
constexpr int kPlacementTries = 10000;
constexpr double kSpeedKmS = 0.25;  // the paper's UAV

struct Circle {
  double x, y, r;
};
struct Point {
  double x, y;
};

/// Metres: the files are readable, and the rounding hides last-bit libm differences.
double metres(double km) {
  return std::round(km * 1000.0) / 1000.0;
}

double killRadiusMin(const FamilySpec& s) {
  return s.killRadiusMinKm > 0 ? s.killRadiusMinKm : 0.03 * s.sizeKm;
}
double killRadiusMax(const FamilySpec& s) {
  return s.killRadiusMaxKm > 0 ? s.killRadiusMaxKm : 0.06 * s.sizeKm;
}

bool isFree(const Point& p, const std::vector<Circle>& zones) {
  for (const Circle& c : zones)
    if (std::hypot(p.x - c.x, p.y - c.y) < c.r + kClearanceKm) return false;
  return true;
}

/// The generator of one scenario: the family's random stream and what has been placed.
class Generator {
 public:
  Generator(const FamilySpec& spec, int index)
      : spec_(spec), index_(index), rng_(scenarioSeed(spec.seed, static_cast<uint64_t>(index))) {}

  ordered_json generate() {
    const double S = spec_.sizeKm;
    placeThreats();
    const Point start = freePoint("the start", [&] {
      return Point{rng_.uniform(0.01 * S, 0.08 * S), rng_.uniform(0.1 * S, 0.9 * S)};
    });
    std::vector<Point> targets;
    const int nTargets = rng_.integer(spec_.targetsMin, spec_.targetsMax);
    for (int t = 0; t < nTargets; ++t) {
      targets.push_back(freePoint("target " + std::to_string(t + 1), [&] {
        return Point{rng_.uniform(0.35 * S, 0.97 * S), rng_.uniform(0.05 * S, 0.95 * S)};
      }));
    }
    // The straight tour start -> T1 -> T2 ...: the scale of the mission's time.
    double tour = 0.0;
    Point at = start;
    for (const Point& t : targets) {
      tour += std::hypot(t.x - at.x, t.y - at.y);
      at = t;
    }
    const double missionS = tour / kSpeedKmS;

    ordered_json out;
    out["name"] = scenarioName(spec_, index_);
    out["description"] = describe(nTargets);
    out["battlefield"] = {{"min_km", {0, 0}}, {"max_km", {S, S}}};
    out["uav"] = {{"start_km", {start.x, start.y}},
                  {"speed_km_s", kSpeedKmS},
                  {"max_turn_deg_per_km", 60},
                  {"hit_radius_km", 2}};
    // The paper's balance of threat against fuel (a gain of 1e10 km^4 in its 4000 km field),
    // kept at this size: radar cost goes as gain / d^4 along a length.
    ordered_json planner = {{"k", 0.5},
                            {"radar_gain_km4", metres(1.0e10 * std::pow(S / 4000.0, 4))}};
    if (!spec_.method.empty()) planner["method"] = spec_.method;
    out["planner"] = planner;
    // Generous: detours around threats and replans after moves can triple the straight tour.
    const double limit = std::ceil(4.0 * (tour + S) / kSpeedKmS / 100.0) * 100.0;
    out["sim"] = {{"dt_s", 4}, {"time_limit_s", limit}};
    out["threats"] = threatsJson();
    out["targets"] = targetsJson(targets, missionS);
    ordered_json events = popupsJson(start, targets, missionS);
    if (!events.empty()) out["events"] = events;
    return out;
  }

 private:
  /// A position of a threat: uniform over the field, or around one of a few cluster centres.
  Point threatPosition() {
    const double S = spec_.sizeKm;
    if (spec_.family == "uniform" || centres_.empty())
      return Point{rng_.uniform(0.0, S), rng_.uniform(0.0, S)};
    const Point& c = centres_[rng_.integer(0, static_cast<int>(centres_.size()) - 1)];
    const double spread = 0.07 * S;
    return Point{std::clamp(c.x + spread * rng_.normal(), 0.0, S),
                 std::clamp(c.y + spread * rng_.normal(), 0.0, S)};
  }

  void placeThreats() {
    const double S = spec_.sizeKm;
    if (spec_.family == "clustered") {
      const int n = std::max(1, (spec_.radars + spec_.sams + 5) / 6);
      for (int i = 0; i < n; ++i)
        centres_.push_back({rng_.uniform(0.2 * S, 0.85 * S), rng_.uniform(0.15 * S, 0.85 * S)});
    }
    for (int i = 0; i < spec_.radars; ++i) {
      const Point p = threatPosition();
      radars_.push_back({metres(p.x), metres(p.y),
                         metres(rng_.uniform(killRadiusMin(spec_), killRadiusMax(spec_)))});
    }
    for (int i = 0; i < spec_.sams; ++i) {
      const Point p = threatPosition();
      sams_.push_back({metres(p.x), metres(p.y), metres(rng_.uniform(0.04 * S, 0.08 * S))});
    }
  }

  template <class Draw>
  Point freePoint(const std::string& what, Draw draw) {
    for (int i = 0; i < kPlacementTries; ++i) {
      Point p = draw();
      p = {metres(p.x), metres(p.y)};
      if (isFree(p, radars_)) return p;
    }
    char msg[400];
    std::snprintf(msg, sizeof msg,
                  "scenario %s: could not place %s outside the kill zones in %d tries (%d radars "
                  "of kill radius %g-%g km in a %g km field): use fewer or smaller radars",
                  scenarioName(spec_, index_).c_str(), what.c_str(), kPlacementTries, spec_.radars,
                  killRadiusMin(spec_), killRadiusMax(spec_), spec_.sizeKm);
    throw std::runtime_error(msg);
  }

  ordered_json threatsJson() const {
    ordered_json radars = ordered_json::array(), sams = ordered_json::array();
    for (size_t i = 0; i < radars_.size(); ++i)
      radars.push_back({{"id", "R" + std::to_string(i + 1)},
                        {"position_km", {radars_[i].x, radars_[i].y}},
                        {"kill_radius_km", radars_[i].r}});
    for (size_t i = 0; i < sams_.size(); ++i)
      sams.push_back({{"id", "S" + std::to_string(i + 1)},
                      {"position_km", {sams_[i].x, sams_[i].y}},
                      {"relative_height_km", 5},
                      {"range_km", sams_[i].r}});
    return {{"radars", radars}, {"sams", sams}};
  }

  /// Targets and their moves: each moves up to spec.moves times, at sorted times within the
  /// first 80 % of the straight tour's time, to a free point 5-25 % of the size away (a move
  /// with no free point in 200 tries is left out).
  ordered_json targetsJson(std::vector<Point>& targets, double missionS) {
    const double S = spec_.sizeKm;
    ordered_json out = ordered_json::array();
    for (size_t t = 0; t < targets.size(); ++t) {
      ordered_json target = {{"id", "T" + std::to_string(t + 1)},
                             {"position_km", {targets[t].x, targets[t].y}}};
      const int n = rng_.integer(0, spec_.moves);
      std::vector<double> times;
      for (int m = 0; m < n; ++m) times.push_back(std::round(rng_.uniform(0.05, 0.8) * missionS));
      std::sort(times.begin(), times.end());
      ordered_json moves = ordered_json::array();
      Point at = targets[t];
      for (double time : times) {
        for (int i = 0; i < 200; ++i) {
          const double a = rng_.uniform(0.0, 2.0 * std::numbers::pi),
                       d = rng_.uniform(0.05 * S, 0.25 * S);
          const Point p{metres(at.x + d * std::cos(a)), metres(at.y + d * std::sin(a))};
          if (p.x < 0.02 * S || p.x > 0.98 * S || p.y < 0.02 * S || p.y > 0.98 * S) continue;
          if (!isFree(p, radars_)) continue;
          moves.push_back({{"at_s", time}, {"to_km", {p.x, p.y}}});
          at = p;
          destinations_.push_back(p);
          break;
        }
      }
      if (!moves.empty()) target["moves"] = moves;
      out.push_back(target);
    }
    return out;
  }

  /// Pop-up radars during the first 60 % of the tour's time, kept 5 % of the size away from the
  /// start and every place a target stands, so that they threaten routes, not the goals.
  ordered_json popupsJson(const Point& start, const std::vector<Point>& targets, double missionS) {
    const double S = spec_.sizeKm;
    std::vector<Point> keepClear = destinations_;
    keepClear.push_back(start);
    keepClear.insert(keepClear.end(), targets.begin(), targets.end());
    std::vector<double> times;
    for (int i = 0; i < spec_.popups; ++i)
      times.push_back(std::round(rng_.uniform(0.05, 0.6) * missionS));
    std::sort(times.begin(), times.end());
    ordered_json events = ordered_json::array();
    int id = 0;
    for (double time : times) {
      const double r = metres(rng_.uniform(killRadiusMin(spec_), killRadiusMax(spec_)));
      for (int i = 0; i < 200; ++i) {
        const Point p{metres(rng_.uniform(0.1 * S, 0.9 * S)), metres(rng_.uniform(0.0, S))};
        bool clear = true;
        for (const Point& q : keepClear)
          clear = clear && std::hypot(p.x - q.x, p.y - q.y) >= r + 0.05 * S;
        if (!clear) continue;
        events.push_back({{"at_s", time},
                          {"type", "add_radar"},
                          {"radar",
                           {{"id", "P" + std::to_string(++id)},
                            {"position_km", {p.x, p.y}},
                            {"kill_radius_km", r}}}});
        break;
      }
    }
    return events;
  }

  std::string describe(int nTargets) const {
    char text[400];
    std::snprintf(text, sizeof text,
                  "Generated: %s family, seed %llu, scenario %d of %d: %d radars (kill radius "
                  "%g-%g km) and %d SAM sites in a %g km field, %d targets moving up to %d "
                  "times, %d pop-up radars.",
                  spec_.family.c_str(), static_cast<unsigned long long>(spec_.seed), index_,
                  spec_.count, spec_.radars, killRadiusMin(spec_), killRadiusMax(spec_), spec_.sams,
                  spec_.sizeKm, nTargets, spec_.moves, spec_.popups);
    return text;
  }

  const FamilySpec& spec_;
  int index_;
  PortableRandom rng_;
  std::vector<Point> centres_;
  std::vector<Circle> radars_, sams_;
  std::vector<Point> destinations_;
};

}  // namespace

const std::vector<std::string>& familyNames() {
  static const std::vector<std::string> names{"uniform", "clustered"};
  return names;
}

const std::vector<std::string>& familyKeys() {
  static const std::vector<std::string> keys{"family", "seed",   "count",          "size_km",
                                             "radars", "sams",   "kill_radius_km", "targets",
                                             "moves",  "popups", "method"};
  return keys;
}

FamilyKeyNames FamilyKeyNames::inFile(std::string path) {
  FamilyKeyNames names;
  names.path_ = std::move(path);
  return names;
}

FamilyKeyNames FamilyKeyNames::asOptions() {
  FamilyKeyNames names;
  names.options_ = true;
  return names;
}

std::string FamilyKeyNames::operator()(const std::string& key) const {
  if (!options_) return io::json::childPath(path_, key);
  if (key == "family") return "FAMILY";
  std::string option = "--" + key;
  std::replace(option.begin(), option.end(), '_', '-');
  return option;
}

void checkFamily(const FamilySpec& s, const FamilyKeyNames& names, io::json::Problems& problems) {
  auto bad = [&](const char* key, const std::string& what) { problems.add(names(key), what); };
  const auto& familyList = familyNames();
  if (std::find(familyList.begin(), familyList.end(), s.family) == familyList.end())
    bad("family",
        "expected one of " + io::json::quotedList(familyList) + ", got \"" + s.family + "\"");
  if (s.seed > uint64_t(kMaxSeed))
    bad("seed", "expected 0 .. " + std::to_string(kMaxSeed) + ", got " + std::to_string(s.seed));
  if (s.count < 1 || s.count > kMaxCount)
    bad("count", "expected 1 .. " + std::to_string(kMaxCount) + ", got " + std::to_string(s.count));
  if (!(s.sizeKm >= 1.0 && s.sizeKm <= 1.0e6))
    bad("size_km", "expected 1 .. 1e6 km, got " + io::json::formatNumber(s.sizeKm));
  if (s.radars < 0 || s.sams < 0 || s.radars + s.sams > kMaxThreats)
    bad("radars", "expected radars >= 0, sams >= 0 and at most " + std::to_string(kMaxThreats) +
                      " together, got " + std::to_string(s.radars) + " and " +
                      std::to_string(s.sams));
  const double rMin = killRadiusMin(s), rMax = killRadiusMax(s);
  if (!(rMin > 0 && rMin <= rMax && rMax <= 0.25 * s.sizeKm))
    bad("kill_radius_km", "expected 0 < MIN <= MAX <= a quarter of " + names("size_km") + ", got " +
                              io::json::formatPoint(rMin, rMax));
  if (s.targetsMin < 1 || s.targetsMin > s.targetsMax || s.targetsMax > kMaxTargets)
    bad("targets", "expected 1 <= MIN <= MAX <= " + std::to_string(kMaxTargets) + ", got " +
                       io::json::formatPoint(s.targetsMin, s.targetsMax));
  if (s.moves < 0 || s.moves > kMaxMoves)
    bad("moves", "expected 0 .. " + std::to_string(kMaxMoves) + ", got " + std::to_string(s.moves));
  if (s.popups < 0 || s.popups > kMaxPopups)
    bad("popups",
        "expected 0 .. " + std::to_string(kMaxPopups) + ", got " + std::to_string(s.popups));
  if (!s.method.empty()) {
    const auto& methods = planner::methodNames();
    if (std::find(methods.begin(), methods.end(), s.method) == methods.end())
      bad("method",
          "expected one of " + io::json::quotedList(methods) + ", got \"" + s.method + "\"");
  }
}

namespace {

/// A name among `options`, in the words of the loader's ObjectReader::choice.
bool readChoice(const json& v, const std::string& name, io::json::Problems& problems,
                const std::vector<std::string>& options, std::string& out) {
  const std::string expected = "one of " + io::json::quotedList(options);
  if (!v.is_string()) {
    problems.add(name, "expected " + expected + ", got " + io::json::describeValue(v));
    return false;
  }
  const std::string s = v.get<std::string>();
  if (std::find(options.begin(), options.end(), s) == options.end()) {
    std::string what = "\"" + s + "\" is not allowed, expected " + expected;
    const std::string suggestion = io::json::closestMatch(s, options);
    if (!suggestion.empty()) what += " (did you mean \"" + suggestion + "\"?)";
    problems.add(name, what);
    return false;
  }
  out = s;
  return true;
}

/// A whole number in [lo, hi] into an int.
bool readCount(const json& v, const std::string& name, io::json::Problems& problems, int64_t lo,
               int64_t hi, int& out) {
  const auto n = io::json::readInteger(v, name, problems, lo, hi);
  if (n) out = int(*n);
  return bool(n);
}

/// "kill_radius_km": a number > 0 or [MIN, MAX]; "targets": a whole number in [1, 5] or
/// [MIN, MAX]. One number means both. MIN <= MAX is checked by checkFamily.
bool readRange(const json& v, const std::string& name, io::json::Problems& problems, bool whole,
               double& lo, double& hi) {
  auto one = [&](const json& x, const std::string& path) -> std::optional<double> {
    if (whole) {
      const auto n = io::json::readInteger(x, path, problems, 1, kMaxTargets);
      return n ? std::optional<double>(double(*n)) : std::nullopt;
    }
    return io::json::readNumber(x, path, problems, io::json::Range::above(0));
  };
  if (v.is_number()) {
    const auto x = one(v, name);
    if (x) lo = hi = *x;
    return bool(x);
  }
  if (v.is_array() && v.size() == 2) {
    const auto a = one(v[0], io::json::indexPath(name, 0));
    const auto b = one(v[1], io::json::indexPath(name, 1));
    if (a && b) {
      lo = *a;
      hi = *b;
    }
    return a && b;
  }
  problems.add(name, std::string("expected ") + (whole ? "a whole number" : "a number") +
                         " or [MIN, MAX], got " + io::json::describeValue(v));
  return false;
}

}  // namespace

bool readFamilyValue(const std::string& key, const json& v, const std::string& name,
                     io::json::Problems& problems, FamilySpec& s) {
  if (key == "family") return readChoice(v, name, problems, familyNames(), s.family);
  if (key == "method") return readChoice(v, name, problems, planner::methodNames(), s.method);
  if (key == "seed") {
    const auto n = io::json::readInteger(v, name, problems, 0, kMaxSeed);
    if (n) s.seed = uint64_t(*n);
    return bool(n);
  }
  if (key == "count") return readCount(v, name, problems, 1, kMaxCount, s.count);
  if (key == "radars") return readCount(v, name, problems, 0, kMaxThreats, s.radars);
  if (key == "sams") return readCount(v, name, problems, 0, kMaxThreats, s.sams);
  if (key == "moves") return readCount(v, name, problems, 0, kMaxMoves, s.moves);
  if (key == "popups") return readCount(v, name, problems, 0, kMaxPopups, s.popups);
  if (key == "size_km") {
    const auto x = io::json::readNumber(v, name, problems, io::json::Range::closed(1, 1e6));
    if (x) s.sizeKm = *x;
    return bool(x);
  }
  if (key == "kill_radius_km")
    return readRange(v, name, problems, false, s.killRadiusMinKm, s.killRadiusMaxKm);
  if (key == "targets") {
    double lo = 0, hi = 0;
    if (!readRange(v, name, problems, true, lo, hi)) return false;
    s.targetsMin = int(lo);
    s.targetsMax = int(hi);
    return true;
  }
  problems.add(name,
               "is not a key of a family, expected one of " + io::json::quotedList(familyKeys()));
  return false;
}

FamilySpec familyFromJson(io::json::ObjectReader& r) {
  using io::json::Presence;
  FamilySpec s;
  const size_t before = r.problems().size();
  for (const std::string& key : familyKeys()) {
    const bool required = key == "family";
    const std::string expected = required ? "one of " + io::json::quotedList(familyNames()) : "";
    if (const json* v = r.get(key, required ? Presence::Required : Presence::Optional, expected))
      readFamilyValue(key, *v, r.pathOf(key), r.problems(), s);
  }
  r.finish();
  // The checks across keys, once the keys themselves are valid.
  if (r.problems().size() == before) checkFamily(s, FamilyKeyNames::inFile(r.path()), r.problems());
  return s;
}

json familyToJson(const FamilySpec& s) {
  json j{{"family", s.family},
         {"seed", s.seed},
         {"count", s.count},
         {"size_km", s.sizeKm},
         {"radars", s.radars},
         {"sams", s.sams},
         {"kill_radius_km", {killRadiusMin(s), killRadiusMax(s)}},
         {"targets", {s.targetsMin, s.targetsMax}},
         {"moves", s.moves},
         {"popups", s.popups}};
  if (!s.method.empty()) j["method"] = s.method;
  return j;
}

std::string scenarioName(const FamilySpec& spec, int index) {
  char name[64];
  std::snprintf(name, sizeof name, "-s%llu-%05d", static_cast<unsigned long long>(spec.seed),
                index);
  return spec.family + name;
}

namespace {

void writeValue(const ordered_json& v, int indent, std::string& out) {
  const std::string pad(size_t(indent + 2), ' '), closing(size_t(indent), ' ');
  if (v.is_number_float()) {
    out += io::json::formatNumber(v.get<double>());
  } else if (v.is_object() && !v.empty()) {
    out += "{\n";
    size_t i = 0;
    for (const auto& [key, value] : v.items()) {
      out += pad + json(key).dump() + ": ";
      writeValue(value, indent + 2, out);
      out += ++i < v.size() ? ",\n" : "\n";
    }
    out += closing + "}";
  } else if (v.is_array() && !v.empty()) {
    bool numbers = true;
    for (const auto& e : v) numbers = numbers && e.is_number();
    if (numbers) {
      out += "[";
      for (size_t i = 0; i < v.size(); ++i) {
        out += i ? ", " : "";
        writeValue(v[i], indent, out);
      }
      out += "]";
      return;
    }
    out += "[\n";
    for (size_t i = 0; i < v.size(); ++i) {
      out += pad;
      writeValue(v[i], indent + 2, out);
      out += i + 1 < v.size() ? ",\n" : "\n";
    }
    out += closing + "]";
  } else {
    out += v.dump();
  }
}

}  // namespace

std::string scenarioText(const ordered_json& doc) {
  std::string out;
  writeValue(doc, 0, out);
  return out + "\n";
}

ordered_json generateScenario(const FamilySpec& spec, int index) {
  return Generator(spec, index).generate();
}

}  // namespace uav::campaign
