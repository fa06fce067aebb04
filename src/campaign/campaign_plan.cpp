#include "campaign/campaign_plan.h"

#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "io/json/json_reader.h"
#include "io/read_file.h"

namespace uav::campaign {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

constexpr size_t kMaxReported = 100;

uint64_t fnv1a(uint64_t h, const std::string& bytes) {
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001B3ull;
  return h;
}

/// A value for messages: 0.3, "refined".
std::string shortValue(const json& v) {
  return v.dump();
}

}  // namespace

std::string setAtPath(ordered_json& doc, const std::string& dottedPath, const json& value) {
  ordered_json* node = &doc;
  std::stringstream parts(dottedPath);
  std::vector<std::string> keys;
  for (std::string part; std::getline(parts, part, '.');) keys.push_back(part);
  std::string walked;
  for (size_t i = 0; i < keys.size(); ++i) {
    const std::string& key = keys[i];
    const bool last = i + 1 == keys.size();
    const bool isIndex = !key.empty() && key.find_first_not_of("0123456789") == std::string::npos;
    if (node->is_array()) {
      if (!isIndex) return walked + " is an array: expected an index, got \"" + key + "\"";
      const size_t index = std::stoul(key);
      if (index >= node->size())
        return walked + " has " + std::to_string(node->size()) + " elements: no index " + key;
      node = &(*node)[index];
    } else {
      if (node->is_null()) *node = ordered_json::object();
      if (!node->is_object())
        return (walked.empty() ? std::string("the document") : walked) +
               " is not an object: cannot set \"" + key + "\" in it";
      node = &(*node)[key];
    }
    walked += (walked.empty() ? "" : ".") + key;
    if (last) *node = ordered_json::parse(value.dump());
  }
  return "";
}

CampaignPlan::CampaignPlan(CampaignSpec spec) : spec_(std::move(spec)) {
  std::vector<std::string> problems;
  auto report = [&](const std::string& p) {
    if (problems.size() < kMaxReported) problems.push_back(p);
  };

  uint64_t hash = fnv1a(0xCBF29CE484222325ull, spec_.document.dump());
  for (const ScenarioFile& f : spec_.scenarioFiles) {
    const std::string text = io::readWholeFile(f.path);
    hash = fnv1a(fnv1a(hash, f.label + '\0'), text + '\0');
    io::json::Problems p(f.path);
    auto doc = io::json::parseJson(text, p);
    for (const std::string& line : p.list()) report(line);
    files_.push_back(doc ? ordered_json::parse(doc->dump()) : ordered_json::object());
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  fingerprint_ = hex;
  if (!problems.empty()) throw io::InputError(problems);

  // The odometer of the varied values: the first parameter slowest.
  combinations_.push_back({});
  for (const VariedParameter& p : spec_.vary) {
    std::vector<std::vector<json>> next;
    for (const auto& prefix : combinations_)
      for (const json& v : p.values) {
        next.push_back(prefix);
        next.back().push_back(v);
      }
    combinations_ = std::move(next);
  }

  // A varied generate.* value is checked as the file's "generate" is (readFamilyValue), and a
  // problem is reported with the runs it makes: once for all the combinations that share the
  // family's values (its runs at every planner.k, say). Such a family makes no runs.
  std::set<std::string> familyProblems;
  for (size_t c = 0; c < combinations_.size(); ++c) {
    int generated = 0;
    if (spec_.family) {
      io::json::Problems p(spec_.sourcePath);
      families_.push_back(buildFamily(c, p));
      std::string values;
      for (size_t k = 0; k < spec_.vary.size(); ++k)
        if (spec_.vary[k].ofFamily())
          values += (values.empty() ? "" : ", ") + spec_.vary[k].key + " = " +
                    shortValue(combinations_[c][k]);
      for (const std::string& line : p.list()) {
        const std::string problem = line + " (in the runs with " + values + ")";
        if (familyProblems.insert(problem).second) report(problem);
      }
      generated = p.empty() ? families_.back().count : 0;
    }
    auto add = [&](int file, int member) {
      for (int r = 0; r < spec_.repetitions; ++r) {
        RunSpec run;
        run.index = runs_.size();
        run.combination = c;
        run.fileIndex = file;
        run.familyIndex = member;
        run.repetition = r;
        runs_.push_back(run);
      }
    };
    for (size_t f = 0; f < spec_.scenarioFiles.size(); ++f) add(int(f), -1);
    for (int g = 0; g < generated; ++g) add(-1, g);
  }
  const size_t width =
      std::max<size_t>(6, std::to_string(runs_.empty() ? 0 : runs_.size() - 1).size());
  for (RunSpec& run : runs_) {
    run.id = std::to_string(run.index);
    run.id.insert(0, width - run.id.size(), '0');
  }

  // Every run's scenario once (the repetitions share it): all problems before any run. A
  // problem that many runs share (a misspelt key varied over 500 runs) is reported for the
  // first of them only.
  std::set<std::string> seen;
  for (const RunSpec& run : runs_) {
    if (run.repetition != 0) continue;
    if (problems.size() >= kMaxReported) break;
    const std::string label = sourceLabel(run);
    auto reportOnce = [&](const std::string& line) {
      const std::string key = line.rfind(label, 0) == 0 ? line.substr(label.size()) : line;
      if (seen.insert(key).second) report(describe(run) + ": " + line);
    };
    try {
      (void)scenario(run);
    } catch (const io::InputError& e) {
      for (const std::string& line : e.problems()) reportOnce(line);
    } catch (const std::exception& e) {
      reportOnce(e.what());
    }
  }
  if (!problems.empty()) {
    if (problems.size() == kMaxReported)
      problems.push_back(spec_.sourcePath + ": (stopped after " + std::to_string(kMaxReported) +
                         " problems)");
    throw io::InputError(problems);
  }
}

FamilySpec CampaignPlan::buildFamily(size_t combination, io::json::Problems& problems) const {
  // The file's "generate" as written (a default such as the kill radius, 3 % to 6 % of the
  // size, then follows a varied size_km) with the varied keys set, read by the file's reader.
  json doc = spec_.document.at("generate");
  for (size_t k = 0; k < spec_.vary.size(); ++k)
    if (spec_.vary[k].ofFamily()) doc[spec_.vary[k].key.substr(9)] = combinations_[combination][k];
  io::json::ObjectReader r(doc, "generate", problems);
  return familyFromJson(r);
}

const std::vector<json>& CampaignPlan::values(const RunSpec& run) const {
  return combinations_[run.combination];
}

std::string CampaignPlan::sourceLabel(const RunSpec& run) const {
  if (run.fileIndex >= 0) return spec_.scenarioFiles[size_t(run.fileIndex)].label;
  return scenarioName(families_[run.combination], run.familyIndex);
}

std::string CampaignPlan::describe(const RunSpec& run) const {
  std::string text = "run " + run.id + " (" + sourceLabel(run);
  for (size_t k = 0; k < spec_.vary.size(); ++k)
    text += ", " + spec_.vary[k].key + " = " + shortValue(values(run)[k]);
  if (spec_.repetitions > 1) text += ", repetition " + std::to_string(run.repetition);
  return text + ")";
}

ordered_json CampaignPlan::scenarioJson(const RunSpec& run) const {
  ordered_json doc = run.fileIndex >= 0
                         ? files_[size_t(run.fileIndex)]
                         : generateScenario(families_[run.combination], run.familyIndex);
  for (size_t k = 0; k < spec_.vary.size(); ++k) {
    if (spec_.vary[k].ofFamily()) continue;
    const std::string why = setAtPath(doc, spec_.vary[k].key, values(run)[k]);
    if (!why.empty())
      throw io::InputError({spec_.sourcePath + ": vary[" + std::to_string(k) + "].key: \"" +
                            spec_.vary[k].key + "\": " + why});
  }
  return doc;
}

sim::Scenario CampaignPlan::scenario(const RunSpec& run) const {
  return sim::parseScenario(scenarioJson(run).dump(), sourceLabel(run));
}

std::vector<RunSpec> CampaignPlan::shard(int shard, int shards) const {
  std::vector<RunSpec> out;
  for (size_t i = size_t(shard); i < runs_.size(); i += size_t(shards)) out.push_back(runs_[i]);
  return out;
}

json CampaignPlan::record() const {
  json parameters = json::array();
  for (const VariedParameter& p : spec_.vary)
    parameters.push_back({{"key", p.key}, {"values", p.values}});
  return json{
      {"name", spec_.name},        {"fingerprint", fingerprint_},
      {"runs", runs_.size()},      {"run_id_width", runs_.empty() ? 6 : runs_.front().id.size()},
      {"parameters", parameters},  {"campaign_file", spec_.sourcePath},
      {"campaign", spec_.document}};
}

}  // namespace uav::campaign
