#include "viewer/control_panel.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "figure/team_scene.h"
#include "sim/formatted.h"

namespace uav::viewer {
namespace {

constexpr const char* kTitle = "Controls";

int replanCount(const sim::World& w) {
  int n = 0;
  for (const sim::Replan& r : w.recording().replans)
    n += (!r.initialOfLeg && r.plan.found()) ? 1 : 0;
  return n;
}

/// A row "key  value" with the values lined up at `column` px.
void statusRow(const char* key, const std::string& value, float column) {
  ImGui::TextDisabled("%s", key);
  ImGui::SameLine(column);
  ImGui::TextUnformatted(value.c_str());
}

void disabledWrapped(const std::string& text) {
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", text.c_str());
  ImGui::PopStyleColor();
}

/// The rows both worlds have: the time against the limit, and the frame's cost once measured.
void timeRow(const Viewer& viewer, double timeS, float column) {
  statusRow("time",
            sim::formatted("%.0f s", timeS) +
                sim::formatted(" of %.0f s", viewer.scenario().sim.timeLimit),
            column);
}
void frameRow(const FrameStats& stats, float column) {
  if (stats.frameMs <= 0.0) return;
  statusRow(
      "frame",
      sim::formatted("%.1f ms", stats.frameMs) + sim::formatted(", render %.1f", stats.renderMs),
      column);
}

/// The status rows of a lone UAV's world.
void loneStatus(const Viewer& viewer, const FrameStats& stats, float column) {
  const sim::World& w = viewer.world();
  timeRow(viewer, w.time(), column);
  statusRow("outcome", std::string(sim::toString(w.outcome())), column);
  std::string replans = std::to_string(replanCount(w));
  if (const sim::Replan* p = w.activePlan()) {
    replans += ", last #" + std::to_string(p->id) + " " + std::string(sim::toString(p->reason));
    statusRow("replans", replans, column);
    statusRow("planning", sim::formatted("%.2f ms", p->planningMs), column);
  } else {
    statusRow("replans", replans, column);
  }
  frameRow(stats, column);
}

/// The status rows of a team's world.
void teamStatus(const Viewer& viewer, const FrameStats& stats, float column) {
  const team::TeamWorld& w = viewer.teamWorld();
  timeRow(viewer, w.time(), column);
  statusRow("outcome", std::string(team::toString(w.outcome())), column);
  int hits = 0;
  for (const team::TeamTarget& t : w.targets()) hits += t.hit ? 1 : 0;
  int replans = 0;
  for (const team::TeamUav& u : w.uavs()) {
    for (const sim::Replan& r : u.recording.replans)
      replans += (!r.initialOfLeg && r.plan.found()) ? 1 : 0;
  }
  statusRow("hits",
            std::to_string(hits) + " of " + std::to_string(w.targets().size()) + ", " +
                std::to_string(w.recording().allocations.size()) + " allocations, " +
                std::to_string(replans) + " replans",
            column);
  frameRow(stats, column);
}

/// One UAV's row of the team's table, as text.
struct UavRow {
  render::Color color;
  std::string id, status, target, speed, flown;
};

/// A UAV's status in a word (the record's name, but `stuck` for unreachable_with_turn_limit).
std::string statusWord(team::UavStatus s) {
  return s == team::UavStatus::Stuck ? "stuck" : std::string(team::toString(s));
}

std::vector<UavRow> rowsOf(const team::TeamWorld& w) {
  std::vector<UavRow> rows;
  for (size_t u = 0; u < w.uavs().size(); ++u) {
    const team::TeamUav& uav = w.uavs()[u];
    const bool flying = uav.status == team::UavStatus::Flying;
    rows.push_back({figure::teamUavColor(u), uav.spec.id, statusWord(uav.status),
                    flying && !uav.route.empty() ? w.targetSpecs()[uav.route.front()].id : "-",
                    flying ? sim::formatted("%.3f", uav.speed) : "-",
                    sim::formatted("%.0f km", uav.distanceFlown)});
  }
  return rows;
}

constexpr int kUavColumns = 7;
constexpr const char* kUavHeaders[kUavColumns] = {"UAV",   "status", "target", "km/s",
                                                  "flown", "follow", "only"};

/// The widths of the table's columns, px: each its header's or its widest text's, and wide
/// enough for what it may come to show (any status, five-digit distances), so that the table
/// does not jump as the mission goes on.
std::array<float, kUavColumns> uavColumnWidths(const std::vector<UavRow>& rows) {
  const float em = ImGui::GetFontSize();
  const ImGuiStyle& style = ImGui::GetStyle();
  const auto text = [](const std::string& t) { return ImGui::CalcTextSize(t.c_str()).x; };
  std::array<float, kUavColumns> w{};
  for (int c = 0; c < kUavColumns; ++c) w[c] = ImGui::CalcTextSize(kUavHeaders[c]).x;
  for (const char* status : {"flying", "lost", "destroyed", "stuck", "done"})
    w[1] = std::max(w[1], ImGui::CalcTextSize(status).x);
  w[2] = std::max(w[2], text("T00"));
  w[3] = std::max(w[3], text("0.000"));
  w[4] = std::max(w[4], text("00000 km"));
  for (const UavRow& r : rows) {
    w[0] = std::max(w[0], std::round(0.7f * em) + style.ItemInnerSpacing.x + text(r.id));
    w[2] = std::max(w[2], text(r.target));
    w[3] = std::max(w[3], text(r.speed));
    w[4] = std::max(w[4], text(r.flown));
  }
  w[5] = std::max(w[5], ImGui::GetFrameHeight());
  w[6] = std::max(w[6], ImGui::GetFrameHeight());
  for (float& x : w) x = std::ceil(x);
  return w;
}

/// The table's width, px, with its cells' padding.
float uavTableWidth(const std::array<float, kUavColumns>& widths) {
  float sum = 0.0f;
  for (float x : widths) sum += x;
  return sum + 2.0f * kUavColumns * ImGui::GetStyle().CellPadding.x;
}

/// A check box that picks UAV `u` for `chosen` (one of the team, or none): checked when it is
/// the one; checking it picks it, unchecking picks none. Returns the choice after the click.
std::optional<size_t> oneOf(const char* id, size_t u, std::optional<size_t> chosen) {
  bool on = chosen == u;
  ImGui::PushID(static_cast<int>(u));
  const bool clicked = ImGui::Checkbox(id, &on);
  ImGui::PopID();
  if (!clicked) return chosen;
  return on ? std::optional<size_t>(u) : std::nullopt;
}

PanelRect lastItemRect() {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  return {a.x, a.y, b.x - a.x, b.y - a.y, true};
}

/// The team's section: a row per UAV (its id in its colour, status, target, speed, distance
/// flown, "follow" and "only" choices), then the zoom while following. Where each row was
/// drawn goes to `drawn`.
void teamUavs(Viewer& viewer, const std::vector<UavRow>& rows,
              const std::array<float, kUavColumns>& widths, float labelRoom,
              std::vector<UavRowRect>& drawn) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const float em = ImGui::GetFontSize();
  constexpr ImGuiTableFlags flags = ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_BordersInnerH;
  std::optional<size_t> follow = viewer.follow(), only = viewer.onlyUav();
  if (ImGui::BeginTable("uavs", kUavColumns, flags)) {
    for (int c = 0; c < kUavColumns; ++c)
      ImGui::TableSetupColumn(kUavHeaders[c], ImGuiTableColumnFlags_WidthFixed, widths[c]);
    ImGui::TableHeadersRow();
    for (size_t u = 0; u < rows.size(); ++u) {
      const UavRow& r = rows[u];
      const ImVec4 colour(r.color.r, r.color.g, r.color.b, 1.0f);
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      // A swatch of its colour, then its id in it.
      const ImVec2 at = ImGui::GetCursorScreenPos();
      const float side = std::round(0.7f * em);
      const float top = at.y + std::round(0.5f * (ImGui::GetTextLineHeight() - side));
      ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(at.x, top), ImVec2(at.x + side, top + side),
                                                ImGui::GetColorU32(colour));
      ImGui::Dummy(ImVec2(side, ImGui::GetTextLineHeight()));
      ImGui::SameLine(0.0f, style.ItemInnerSpacing.x);
      ImGui::TextColored(colour, "%s", r.id.c_str());
      for (const std::string* cell : {&r.status, &r.target, &r.speed, &r.flown}) {
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(cell->c_str());
      }
      // The check boxes framed, so that they stand out of the panel's grey.
      ImGui::PushStyleVar(ImGuiStyleVar_FrameBorderSize, 1.0f);
      ImGui::TableNextColumn();
      follow = oneOf("##follow", u, follow);
      const PanelRect followRect = lastItemRect();
      ImGui::TableNextColumn();
      only = oneOf("##only", u, only);
      ImGui::PopStyleVar();
      UavRowRect where;
      where.follow = followRect;
      where.only = lastItemRect();
      where.row = {
          at.x, at.y, where.only.x + where.only.width - at.x,
          std::max(where.only.y + where.only.height, at.y + ImGui::GetTextLineHeight()) - at.y,
          true};
      drawn.push_back(where);
    }
    ImGui::EndTable();
  }
  if (follow != viewer.follow()) viewer.setFollow(follow);
  if (only != viewer.onlyUav()) viewer.setOnlyUav(only);
  ImGui::PushItemWidth(-labelRoom);
  float zoom = static_cast<float>(viewer.followZoom());
  if (ImGui::SliderFloat("zoom", &zoom, static_cast<float>(kMinFollowZoom),
                         static_cast<float>(kMaxFollowZoom), "%.1fx (follow)",
                         ImGuiSliderFlags_Logarithmic)) {
    viewer.setFollowZoom(zoom);
  }
  ImGui::PopItemWidth();
}

}  // namespace

std::vector<Command> ControlPanel::takeCommands() {
  std::vector<Command> out;
  out.swap(commands_);
  return out;
}

void ControlPanel::draw(Viewer& viewer, const FrameStats& stats) {
  const ImGuiIO& io = ImGui::GetIO();
  wantsTextInput_ = io.WantTextInput;
  const float em = ImGui::GetFontSize();
  const float margin = std::round(0.3f * em);

  ImGui::PushStyleVar(ImGuiStyleVar_FramePadding,
                      ImVec2(std::round(0.35f * em), std::round(0.15f * em)));
  ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing,
                      ImVec2(std::round(0.45f * em), std::round(0.25f * em)));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding,
                      ImVec2(std::round(0.3f * em), std::round(0.3f * em)));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize,
                      ImVec2(1.0f, 1.0f));  // the tab is shorter than 32 px
  const ImGuiStyle& style = ImGui::GetStyle();
  // Pinned to the image's top-right corner, where the figure has only the end of its title
  // margin. Collapsed it is a small tab as wide as its header; open it is 17 em wide and as
  // tall as its contents (0 = auto-fit that axis). The header is a collapsing header rather
  // than ImGui's title bar, so one click anywhere on the tab opens or closes it.
  const float collapsedWidth =
      std::ceil(ImGui::CalcTextSize(kTitle).x + em + 2.0f * style.FramePadding.x +
                style.ItemInnerSpacing.x + 2.0f * style.WindowPadding.x + 0.5f * em);
  // A team's panel is as wide as its table of UAVs needs, at least the lone UAV's 17 em.
  std::vector<UavRow> rows;
  std::array<float, kUavColumns> columns{};
  float width = std::round(17.0f * em);
  if (viewer.isTeam()) {
    rows = rowsOf(viewer.teamWorld());
    columns = uavColumnWidths(rows);
    width = std::max(width, std::ceil(uavTableWidth(columns) + 2.0f * style.WindowPadding.x));
  }
  if (collapsed_) width = collapsedWidth;
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - margin, margin), ImGuiCond_Always,
                          ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowSize(ImVec2(width, 0.0f), ImGuiCond_Always);
  constexpr ImGuiWindowFlags flags = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize |
                                     ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                                     ImGuiWindowFlags_NoFocusOnAppearing |
                                     ImGuiWindowFlags_NoScrollbar;
  ImGui::Begin("##uavsim_controls", nullptr, flags);
  ImGui::SetNextItemOpen(!collapsed_, ImGuiCond_Once);
  collapsed_ = !ImGui::CollapsingHeader(kTitle);
  uavRows_.clear();
  rect_ = {ImGui::GetWindowPos().x, ImGui::GetWindowPos().y, ImGui::GetWindowSize().x,
           ImGui::GetWindowSize().y, true};
  if (collapsed_) {
    ImGui::End();
    ImGui::PopStyleVar(4);
    return;
  }

  const float column = std::round(4.6f * em);
  const float labelRoom = std::round(2.8f * em);  // slider labels sit right of the sliders

  // --- status (a jump below replaces the world: no reference to it outlives these calls) -----
  if (viewer.isTeam()) {
    teamStatus(viewer, stats, column);
  } else {
    loneStatus(viewer, stats, column);
  }
  ImGui::Separator();

  // --- playback ----------------------------------------------------------------------------
  if (ImGui::Button(viewer.playing() ? "Pause" : "Play", ImVec2(std::round(3.6f * em), 0.0f))) {
    commands_.push_back(Command::TogglePlay);
  }
  ImGui::SameLine();
  if (ImGui::Button("Step")) commands_.push_back(Command::Step);
  ImGui::SameLine();
  if (ImGui::Button("Restart")) commands_.push_back(Command::Restart);

  ImGui::PushItemWidth(-labelRoom);
  float speed = static_cast<float>(viewer.speed());
  if (ImGui::SliderFloat("speed", &speed, static_cast<float>(kMinSpeed),
                         static_cast<float>(kMaxSpeed), "%.0f s/s", ImGuiSliderFlags_Logarithmic)) {
    viewer.setSpeed(speed);
  }
  // Time: drag and release to jump there (a jump replays the run from t = 0).
  const float limit = static_cast<float>(viewer.scenario().sim.timeLimit);
  // (Released: apply the dragged value first; otherwise show the world's.)
  ImGui::SliderFloat("time", &scrubTime_, 0.0f, limit, "%.0f s");
  if (ImGui::IsItemDeactivatedAfterEdit()) viewer.jumpTo(scrubTime_);
  if (!ImGui::IsItemActive()) scrubTime_ = static_cast<float>(viewer.time());
  // k: applied on release, so one change is one weight_changed replan (a team's world takes
  // no k changes: no slider).
  if (!viewer.isTeam()) {
    ImGui::SliderFloat("k", &editK_, 0.0f, 1.0f, "%.2f");
    if (ImGui::IsItemDeactivatedAfterEdit()) viewer.setWeight(editK_);
    if (!ImGui::IsItemActive()) editK_ = static_cast<float>(viewer.world().k());
  }
  ImGui::PopItemWidth();
  const char* jumpLabel = "jump to";
  const float jumpButton = ImGui::CalcTextSize(jumpLabel).x + 2.0f * style.FramePadding.x;
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - jumpButton - style.ItemSpacing.x);
  ImGui::InputDouble("##jump", &jumpTarget_, 0.0, 0.0, "%.0f s");
  ImGui::SameLine();
  if (ImGui::Button(jumpLabel)) viewer.jumpTo(jumpTarget_);

  // --- a team's UAVs ----------------------------------------------------------------------
  if (viewer.isTeam()) {
    ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    if (ImGui::CollapsingHeader("UAVs")) teamUavs(viewer, rows, columns, labelRoom, uavRows_);
  }

  // --- layers ------------------------------------------------------------------------------
  if (ImGui::CollapsingHeader("Layers")) {
    if (ImGui::BeginTable("layers", 3)) {
      for (const auto& [layer, name] : figure::layerNames()) {
        ImGui::TableNextColumn();
        bool shown = viewer.layerShown(layer);
        if (ImGui::Checkbox(name.c_str(), &shown)) viewer.setLayerShown(layer, shown);
      }
      ImGui::TableNextColumn();
      bool hud = viewer.hud();
      if (ImGui::Checkbox("HUD", &hud)) viewer.setHud(hud);
      ImGui::EndTable();
    }
  }

  // --- output ------------------------------------------------------------------------------
  if (ImGui::Button("Save PNG")) commands_.push_back(Command::SavePng);
  disabledWrapped(viewer.lastMessage().empty() ? "to " + viewer.pngName() : viewer.lastMessage());
  ImGui::Separator();
  disabledWrapped("space play/pause, \xe2\x86\x92 step, r restart, s save, p panel, q quit");
  ImGui::End();
  ImGui::PopStyleVar(4);
}

}  // namespace uav::viewer
