#pragma once
/// `uavsim report DIR`: a campaign's run summaries gathered into DIR/results.csv (one row per
/// run, docs/campaigns.md lists the columns) and DIR/report.md (tables by method and by each
/// varied parameter). The figure, DIR/report.png, is drawn by scripts/campaign_report.py.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace uav::campaign {

struct ReportTotals {
  std::string campaign;              ///< its name
  size_t runs = 0;                   ///< in the campaign
  size_t present = 0;                ///< with a finished summary
  std::vector<std::string> missing;  ///< run ids without one
};

/// One row of results.csv per summary, the columns in `header`.
struct ResultsTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  ///< cells as written (numbers as JSON writes them)
  std::string csv() const;
};

/// The table of a campaign folder's finished runs, in run order. Throws io::OutputError
/// naming DIR when it holds no campaign.json (not a campaign folder) or an unreadable one.
ResultsTable gatherResults(const std::string& dir, ReportTotals& totals);

/// report.md's text for a table.
std::string reportMarkdown(const std::string& campaignName, const ResultsTable& table,
                           const ReportTotals& totals);

/// Gathers DIR, writes DIR/results.csv and DIR/report.md (each whole or not at all).
ReportTotals writeReport(const std::string& dir);

}  // namespace uav::campaign
