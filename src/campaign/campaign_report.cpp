#include "campaign/campaign_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "io/atomic_file.h"
#include "io/read_file.h"

namespace uav::campaign {

using nlohmann::json;

namespace {

json readJson(const std::string& path) {
  const std::optional<std::string> text = io::readFileIfPresent(path);
  if (!text) return nullptr;                  // a run not finished: its row says so
  return json::parse(*text, nullptr, false);  // discarded (is_discarded) when malformed
}

/// A cell: strings as they are, numbers as JSON writes them (the shortest text that reads
/// back the same double), null and missing as empty.
std::string cell(const json& v) {
  if (v.is_null() || v.is_discarded()) return "";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

const json& at(const json& j, std::initializer_list<const char*> path) {
  static const json null = nullptr;
  const json* node = &j;
  for (const char* key : path) {
    if (!node->is_object() || !node->contains(key)) return null;
    node = &(*node)[key];
  }
  return *node;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string runId(size_t index, size_t width) {
  std::string id = std::to_string(index);
  return std::string(width > id.size() ? width - id.size() : 0, '0') + id;
}

std::string fixed(double x, int decimals) {
  if (!std::isfinite(x)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, x);
  return text;
}

/// Means and rates of a group of rows, for report.md.
struct GroupStats {
  size_t runs = 0, successes = 0;
  double length = 0, threat = 0, cost = 0;
  size_t costed = 0;
  std::vector<double> planningMs;
  void add(const std::vector<std::string>& row, const std::map<std::string, size_t>& col) {
    ++runs;
    planningMs.push_back(std::atof(row[col.at("planning_ms")].c_str()));
    if (row[col.at("success")] != "1") return;
    ++successes;
    length += std::atof(row[col.at("length_km")].c_str());
    threat += std::atof(row[col.at("threat_cost")].c_str());
    if (!row[col.at("cost_fine_J")].empty()) {
      cost += std::atof(row[col.at("cost_fine_J")].c_str());
      ++costed;
    }
  }
  std::string cells() const {
    std::vector<double> ms = planningMs;
    std::sort(ms.begin(), ms.end());
    const double median = ms.empty() ? NAN : ms[ms.size() / 2];
    const double n = double(successes);
    return std::to_string(runs) + " | " + fixed(100.0 * double(successes) / double(runs), 1) +
           " % | " + fixed(successes ? length / n : NAN, 1) + " | " +
           fixed(successes ? threat / n : NAN, 2) + " | " +
           fixed(costed ? cost / double(costed) : NAN, 2) + " | " + fixed(median, 2) + " |";
  }
};

constexpr const char* kStatsHeader =
    "runs | success | mean length km | mean threat cost | mean J_fine | median planning ms |";
constexpr const char* kStatsRule = "---:|---:|---:|---:|---:|---:|";

}  // namespace

std::string ResultsTable::csv() const {
  std::string out;
  for (size_t i = 0; i < header.size(); ++i) out += (i ? "," : "") + csvField(header[i]);
  out += "\n";
  for (const auto& row : rows) {
    for (size_t i = 0; i < row.size(); ++i) out += (i ? "," : "") + csvField(row[i]);
    out += "\n";
  }
  return out;
}

ResultsTable gatherResults(const std::string& dir, ReportTotals& totals) {
  const json record = readJson(dir + "/campaign.json");
  if (record.is_null())
    throw io::OutputError(dir + ": no campaign.json: not a folder `uavsim campaign` wrote");
  if (record.is_discarded() || !record.is_object() || !record.contains("runs") ||
      !record["runs"].is_number_unsigned() || !record.contains("fingerprint") ||
      !record.contains("parameters") || !record["parameters"].is_array())
    throw io::OutputError(dir + "/campaign.json: unreadable or not written by `uavsim campaign`");
  const std::string fingerprint = cell(record["fingerprint"]);
  const size_t width = record.value("run_id_width", size_t(6));
  std::vector<std::string> keys;
  for (const json& p : record["parameters"]) keys.push_back(cell(at(p, {"key"})));

  ResultsTable table;
  table.header = {"run", "scenario", "source", "repetition"};
  for (const std::string& k : keys) table.header.push_back("param:" + k);
  for (const char* c : {"method", "k", "threats", "radars", "sams", "targets", "outcome", "success",
                        "hits", "length_km", "cost_fine_J", "threat_cost", "min_radar_margin_km",
                        "replans", "planning_ms", "sim_time_s"})
    table.header.push_back(c);

  // A team's runs (their summary has a "team" section) add the team's columns; a campaign of
  // one-UAV runs keeps its columns as they were.
  const std::vector<std::string> teamColumns = {"uavs",
                                                "uavs_lost",
                                                "makespan_s",
                                                "team_total_J",
                                                "min_separation_km",
                                                "min_separation_wanted_km",
                                                "arrival_spread_s",
                                                "attacks_outside_window"};
  std::vector<std::vector<std::string>> teamCells;
  bool anyTeam = false;
  totals.campaign = cell(record.value("name", json(nullptr)));
  totals.runs = record["runs"].get<size_t>();
  for (size_t i = 0; i < totals.runs; ++i) {
    const std::string id = runId(i, width);
    const json s = readJson(dir + "/runs/" + id + "/summary.json");
    if (s.is_discarded() || !s.is_object() ||
        cell(at(s, {"campaign", "fingerprint"})) != fingerprint ||
        cell(at(s, {"campaign", "run"})) != id) {
      totals.missing.push_back(id);
      continue;
    }
    ++totals.present;
    const json& c = s["campaign"];
    std::vector<std::string> row{id, cell(at(s, {"scenario"})), cell(at(c, {"source"})),
                                 cell(at(c, {"repetition"}))};
    for (const std::string& k : keys)
      row.push_back(
          c.contains("parameters") && c["parameters"].contains(k) ? cell(c["parameters"][k]) : "");
    int hits = 0;
    if (s.contains("targets") && s["targets"].is_array())
      for (const json& t : s["targets"]) hits += t.value("hit", false) ? 1 : 0;
    double planningMs = 0.0;
    size_t replans = 0;
    if (s.contains("replans") && s["replans"].is_array()) {
      replans = s["replans"].size();
      for (const json& r : s["replans"]) planningMs += r.value("planning_ms", 0.0);
    }
    const size_t radars = at(c, {"radars"}).is_number() ? c["radars"].get<size_t>() : 0;
    const size_t sams = at(c, {"sams"}).is_number() ? c["sams"].get<size_t>() : 0;
    const std::string outcome = cell(at(s, {"outcome"}));
    for (const std::string& v :
         {cell(at(s, {"method"})), cell(at(c, {"k"})), std::to_string(radars + sams),
          std::to_string(radars), std::to_string(sams), cell(at(c, {"targets"})), outcome,
          std::string(outcome == "all_targets_hit" ? "1" : "0"), std::to_string(hits),
          cell(at(s, {"track", "length_km"})), cell(at(s, {"track", "cost_fine", "total"})),
          cell(at(s, {"track", "threat_cost"})), cell(at(s, {"track", "min_radar_margin_km"})),
          std::to_string(replans), cell(json(planningMs)), cell(at(s, {"sim_time_s"}))})
      row.push_back(v);
    table.rows.push_back(std::move(row));
    std::vector<std::string> team;
    const bool isTeam = s.contains("team") && s["team"].is_object();
    anyTeam = anyTeam || isTeam;
    for (const char* key :
         {"uavs", "uavs_lost", "makespan_s", "total_cost", "min_separation_km",
          "min_separation_wanted_km", "arrival_spread_s", "attacks_outside_window"})
      team.push_back(isTeam ? cell(at(s, {"team", key})) : "");
    teamCells.push_back(std::move(team));
  }
  if (anyTeam) {
    for (const std::string& c : teamColumns) table.header.push_back(c);
    for (size_t r = 0; r < table.rows.size(); ++r)
      for (const std::string& v : teamCells[r]) table.rows[r].push_back(v);
  }
  return table;
}

/// The team's table of report.md: by team size, the share of runs that hit every target and
/// the means of the team's measures over them, the least separation and the largest arrival
/// spread over all runs.
void teamPanel(std::ostringstream& md, const ResultsTable& table,
               std::map<std::string, size_t>& col) {
  struct Size {
    size_t runs = 0, successes = 0;
    double makespan = 0.0, cost = 0.0, minSeparation = INFINITY, spread = 0.0;
  };
  std::map<int, Size> sizes;
  for (const auto& row : table.rows) {
    if (row[col["uavs"]].empty()) continue;
    Size& s = sizes[std::atoi(row[col["uavs"]].c_str())];
    ++s.runs;
    if (!row[col["min_separation_km"]].empty())
      s.minSeparation = std::min(s.minSeparation, std::atof(row[col["min_separation_km"]].c_str()));
    s.spread = std::max(s.spread, std::atof(row[col["arrival_spread_s"]].c_str()));
    if (row[col["success"]] != "1") continue;
    ++s.successes;
    s.makespan += std::atof(row[col["makespan_s"]].c_str());
    s.cost += std::atof(row[col["team_total_J"]].c_str());
  }
  md << "\n## By team size\n\n| UAVs | runs | success | mean makespan s | mean team J | least "
        "separation km | largest arrival spread s |\n|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& [uavs, s] : sizes) {
    const double n = double(std::max<size_t>(1, s.successes));
    md << "| " << uavs << " | " << s.runs << " | "
       << fixed(100.0 * double(s.successes) / double(s.runs), 1) << " % | "
       << fixed(s.successes ? s.makespan / n : NAN, 0) << " | "
       << fixed(s.successes ? s.cost / n : NAN, 1) << " | " << fixed(s.minSeparation, 2) << " | "
       << fixed(s.spread, 1) << " |\n";
  }
}

std::string reportMarkdown(const std::string& name, const ResultsTable& table,
                           const ReportTotals& totals) {
  std::map<std::string, size_t> col;
  for (size_t i = 0; i < table.header.size(); ++i) col[table.header[i]] = i;
  std::ostringstream md;
  md << "# Campaign " << name << "\n\n"
     << totals.present << " of " << totals.runs << " runs finished";
  if (!totals.missing.empty())
    md << " (" << totals.missing.size() << " missing, the first " << totals.missing.front() << ")";
  md << ". Means are over the runs that hit every target; planning times are wall-clock and "
        "differ between machines and runs.\n\n";

  std::map<std::string, size_t> outcomes;
  for (const auto& row : table.rows) ++outcomes[row[col["outcome"]]];
  md << "## Outcomes\n\n| outcome | runs | share |\n|---|---:|---:|\n";
  for (const auto& [outcome, n] : outcomes)
    md << "| " << outcome << " | " << n << " | "
       << fixed(100.0 * double(n) / double(std::max<size_t>(1, table.rows.size())), 1) << " % |\n";

  // Groups keep the order of first appearance, which is the campaign's (run) order.
  auto grouped = [&](const std::vector<std::string>& columns, const std::string& title) {
    std::vector<std::string> order;
    std::map<std::string, GroupStats> stats;
    std::map<std::string, std::vector<std::string>> labels;
    for (const auto& row : table.rows) {
      std::string key;
      std::vector<std::string> parts;
      for (const std::string& c : columns) {
        key += row[col[c]] + '\x1f';
        parts.push_back(row[col[c]]);
      }
      if (!stats.count(key)) order.push_back(key), labels[key] = parts;
      stats[key].add(row, col);
    }
    md << "\n## " << title << "\n\n|";
    for (const std::string& c : columns) md << " " << c << " |";
    md << " " << kStatsHeader << "\n|";
    for (size_t i = 0; i < columns.size(); ++i) md << "---|";
    md << kStatsRule << "\n";
    for (const std::string& key : order) {
      md << "|";
      for (const std::string& part : labels[key]) md << " " << part << " |";
      md << " " << stats[key].cells() << "\n";
    }
  };
  grouped({"method"}, "By method");
  if (col.count("uavs")) teamPanel(md, table, col);
  for (const std::string& h : table.header) {
    if (h.rfind("param:", 0) != 0) continue;
    if (h == "param:planner.method") continue;  // the table by method is that one
    // A parameter whose values are arrays or objects (a team's "uavs") is no table's label:
    // the team's table is by team size.
    const size_t c = col[h];
    if (!table.rows.empty() && !table.rows[0][c].empty() &&
        (table.rows[0][c][0] == '[' || table.rows[0][c][0] == '{'))
      continue;
    grouped({h, "method"}, "By " + h.substr(6) + " and method");
  }
  return md.str();
}

ReportTotals writeReport(const std::string& dir) {
  ReportTotals totals;
  const ResultsTable table = gatherResults(dir, totals);
  io::writeFileAtomically(dir + "/results.csv", table.csv());
  io::writeFileAtomically(dir + "/report.md", reportMarkdown(totals.campaign, table, totals));
  return totals;
}

}  // namespace uav::campaign
