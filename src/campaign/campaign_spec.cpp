#include "campaign/campaign_spec.h"

#include <glob.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "io/json/json_reader.h"
#include "io/read_file.h"
#include "scenario/scenario.h"

namespace uav::campaign {

namespace fs = std::filesystem;
using io::json::ObjectReader;
using io::json::Presence;
using io::json::Problems;
using io::json::Range;
using nlohmann::json;

namespace {

constexpr int64_t kMaxValuesPerKey = 1000000;

bool hasGlobCharacters(const std::string& s) {
  return s.find_first_of("*?[") != std::string::npos;
}

/// "scenarios": files and globs, relative to the campaign file's folder.
void readScenarioFiles(ObjectReader& r, const fs::path& base, CampaignSpec& spec) {
  const json* list = r.array("scenarios", Presence::Optional, "an array of files or globs");
  if (!list) return;
  for (size_t i = 0; i < list->size(); ++i) {
    const std::string path = io::json::indexPath(r.pathOf("scenarios"), i);
    auto pattern = io::json::readString((*list)[i], path, r.problems(), true);
    if (!pattern) continue;
    const fs::path full = fs::path(*pattern).is_absolute() ? fs::path(*pattern) : base / *pattern;
    if (!hasGlobCharacters(*pattern)) {
      std::error_code ec;
      if (!fs::is_regular_file(full, ec))
        r.problems().add(path, "\"" + *pattern + "\": no such file (looked for " +
                                   full.lexically_normal().string() + ")");
      else
        spec.scenarioFiles.push_back(
            {fs::path(*pattern).lexically_normal().string(), full.lexically_normal().string()});
      continue;
    }
    glob_t matches{};
    const int rc = ::glob(full.c_str(), GLOB_NOSORT, nullptr, &matches);
    std::vector<std::string> found;
    if (rc == 0)
      for (size_t m = 0; m < matches.gl_pathc; ++m) found.emplace_back(matches.gl_pathv[m]);
    ::globfree(&matches);
    std::sort(found.begin(), found.end());  // byte order, not the locale's: the same everywhere
    if (found.empty()) {
      r.problems().add(path, "\"" + *pattern + "\" matches no file (looked in " +
                                 full.parent_path().lexically_normal().string() + ")");
      continue;
    }
    for (const std::string& f : found) {
      // The label: the match relative to the campaign file's folder, as the pattern was.
      const std::string label =
          fs::path(*pattern).is_absolute()
              ? fs::path(f).lexically_normal().string()
              : fs::path(f).lexically_relative(base).lexically_normal().string();
      spec.scenarioFiles.push_back({label, fs::path(f).lexically_normal().string()});
    }
  }
}

/// A number with 12 significant digits: 0.1 * 3 is 0.3, not 0.30000000000000004.
double tidy(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", x);
  return std::stod(text);
}

/// One element of "vary": {"key", "values"} or {"key", "from", "to", "count" | "step"}.
void readVariedParameter(const json& value, const std::string& path, Problems& problems,
                         CampaignSpec& spec) {
  ObjectReader r(value, path, problems);
  if (!r.valid()) return;
  VariedParameter p;
  const size_t before = problems.size();
  if (auto key = r.string("key", Presence::Required, true)) p.key = *key;
  const bool listed = r.has("values");
  const bool ranged = r.has("from") || r.has("to") || r.has("count") || r.has("step");
  if (listed && ranged) {
    problems.add(path,
                 "give either \"values\" or \"from\", \"to\" and \"count\" or \"step\", not both");
  } else if (listed) {
    const json* values = r.array("values", Presence::Required, "a non-empty array");
    if (values && values->empty()) problems.add(r.pathOf("values"), "expected a non-empty array");
    if (values)
      for (const json& v : *values) p.values.push_back(v);
  } else {
    auto from = r.number("from", Presence::Required);
    auto to = r.number("to", Presence::Required);
    const bool hasCount = r.has("count"), hasStep = r.has("step");
    if (hasCount == hasStep) {
      problems.add(path,
                   "expected \"values\", or \"from\" and \"to\" with one of \"count\" or \"step\"");
    } else if (hasCount) {
      auto count = r.integer("count", Presence::Required, 1, kMaxValuesPerKey);
      if (from && to && count)
        for (int64_t i = 0; i < *count; ++i)
          p.values.push_back(
              *count == 1 ? *from : tidy(*from + (*to - *from) * double(i) / double(*count - 1)));
    } else {
      auto step = r.number("step", Presence::Required, Range::above(0));
      if (from && to && step) {
        const double n = std::floor((*to - *from) / *step * (1 + 1e-12) + 1e-9);
        if (n < 0)
          problems.add(r.pathOf("to"), "expected \"to\" >= \"from\" with a positive step");
        else if (n + 1 > double(kMaxValuesPerKey))
          problems.add(r.pathOf("step"), "gives " + io::json::formatNumber(n + 1) +
                                             " values, more than " +
                                             std::to_string(kMaxValuesPerKey));
        else
          for (int64_t i = 0; i <= int64_t(n); ++i)
            p.values.push_back(tidy(*from + double(i) * *step));
      }
    }
  }
  r.finish();
  if (problems.size() != before) return;
  // The key itself: non-empty components; generate.KEY only with a "generate" source.
  std::stringstream parts(p.key);
  for (std::string part; std::getline(parts, part, '.');)
    if (part.empty()) problems.add(r.pathOf("key"), "\"" + p.key + "\" has an empty component");
  if (!p.key.empty() && p.key.back() == '.')
    problems.add(r.pathOf("key"), "\"" + p.key + "\" has an empty component");
  if (p.ofFamily()) {
    const std::string familyKey = p.key.substr(9);
    const auto& keys = familyKeys();
    if (std::find(keys.begin(), keys.end(), familyKey) == keys.end())
      problems.add(r.pathOf("key"), "\"" + familyKey +
                                        "\" is not a key of \"generate\", expected one of " +
                                        io::json::quotedList(keys));
    else if (!spec.family)
      problems.add(
          r.pathOf("key"),
          "\"" + p.key + "\" varies the generated family, but the campaign has no \"generate\"");
  }
  for (const VariedParameter& q : spec.vary)
    if (q.key == p.key) problems.add(r.pathOf("key"), "\"" + p.key + "\" is varied twice");
  spec.vary.push_back(std::move(p));
}

void readKept(ObjectReader& parent, KeptOutputs& keep) {
  auto r = parent.object("keep", Presence::Optional);
  if (!r) return;
  if (auto v = r->boolean("track", Presence::Optional)) keep.track = *v;
  if (auto v = r->boolean("plans", Presence::Optional)) keep.plans = *v;
  if (auto v = r->integer("figures_first", Presence::Optional, 0))
    keep.figuresFirst = int(std::min<int64_t>(*v, 1 << 30));
  if (auto v = r->boolean("figures_of_failures", Presence::Optional)) keep.figuresOfFailures = *v;
  r->finish();
}

}  // namespace

CampaignSpec parseCampaign(const std::string& text, const std::string& sourcePath) {
  CampaignSpec spec;
  spec.sourcePath = sourcePath;
  Problems problems(sourcePath);
  const std::optional<json> doc = io::json::parseJson(text, problems);
  if (!doc) throw io::InputError(problems.list());
  spec.document = *doc;
  ObjectReader r(*doc, "", problems);
  if (r.valid()) {
    const fs::path base = fs::path(sourcePath).parent_path();
    if (auto v = r.string("name", Presence::Required, true)) spec.name = *v;
    if (auto v = r.string("description", Presence::Optional)) spec.description = *v;
    readScenarioFiles(r, base, spec);
    if (auto g = r.object("generate", Presence::Optional)) spec.family = familyFromJson(*g);
    if (const json* vary = r.array("vary", Presence::Optional, "an array of parameters"))
      for (size_t i = 0; i < vary->size(); ++i)
        readVariedParameter((*vary)[i], io::json::indexPath("vary", i), problems, spec);
    if (auto v = r.integer("repetitions", Presence::Optional, 1, 1000000))
      spec.repetitions = int(*v);
    readKept(r, spec.keep);
    r.finish();
    if (spec.scenarioFiles.empty() && !spec.family && !r.has("scenarios"))
      problems.add(
          "",
          "no scenarios: expected \"scenarios\" (files or globs), \"generate\" (a family) or both");
    // The size of the expansion, before anyone waits for it (the family's count may vary).
    double runs = double(spec.repetitions);
    double perCombination =
        double(spec.scenarioFiles.size()) + (spec.family ? spec.family->count : 0);
    for (const VariedParameter& p : spec.vary) {
      if (p.key == "generate.count") {
        double most = 0;
        for (const json& v : p.values) most = std::max(most, v.is_number() ? v.get<double>() : 0.0);
        perCombination = double(spec.scenarioFiles.size()) + most;
      }
      runs *= double(std::max<size_t>(1, p.values.size()));
    }
    runs *= perCombination;
    if (runs > double(kMaxRuns))
      problems.add("", "expands to " + io::json::formatNumber(runs) + " runs, more than " +
                           std::to_string(kMaxRuns) + ": fewer values or scenarios");
  }
  if (!problems.empty()) throw io::InputError(problems.list());
  return spec;
}

CampaignSpec loadCampaign(const std::string& path) {
  return parseCampaign(io::readWholeFile(path), path);
}

}  // namespace uav::campaign
