#include "viewer/control_panel.h"

#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <string>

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
  const float width = collapsed_ ? collapsedWidth : std::round(17.0f * em);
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
  rect_ = {ImGui::GetWindowPos().x, ImGui::GetWindowPos().y, ImGui::GetWindowSize().x,
           ImGui::GetWindowSize().y, true};
  if (collapsed_) {
    ImGui::End();
    ImGui::PopStyleVar(4);
    return;
  }

  const float column = std::round(4.6f * em);
  const float labelRoom = std::round(2.8f * em);  // slider labels sit right of the sliders

  {  // (a jump below replaces the world: no reference to it outlives this block)
    const sim::World& w = viewer.world();
    // --- status ----------------------------------------------------------------------------
    statusRow("time",
              sim::formatted("%.0f s", w.time()) +
                  sim::formatted(" of %.0f s", viewer.scenario().sim.timeLimit),
              column);
    statusRow("outcome", std::string(sim::toString(w.outcome())), column);
    std::string replans = std::to_string(replanCount(w));
    if (const sim::Replan* p = w.activePlan()) {
      replans += ", last #" + std::to_string(p->id) + " " + std::string(sim::toString(p->reason));
      statusRow("replans", replans, column);
      statusRow("planning", sim::formatted("%.2f ms", p->planningMs), column);
    } else {
      statusRow("replans", replans, column);
    }
    if (stats.frameMs > 0.0) {
      statusRow("frame",
                sim::formatted("%.1f ms", stats.frameMs) +
                    sim::formatted(", render %.1f", stats.renderMs),
                column);
    }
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
  if (!ImGui::IsItemActive()) scrubTime_ = static_cast<float>(viewer.world().time());
  // k: applied on release, so one change is one weight_changed replan.
  ImGui::SliderFloat("k", &editK_, 0.0f, 1.0f, "%.2f");
  if (ImGui::IsItemDeactivatedAfterEdit()) viewer.setWeight(editK_);
  if (!ImGui::IsItemActive()) editK_ = static_cast<float>(viewer.world().k());
  ImGui::PopItemWidth();
  const char* jumpLabel = "jump to";
  const float jumpButton = ImGui::CalcTextSize(jumpLabel).x + 2.0f * style.FramePadding.x;
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - jumpButton - style.ItemSpacing.x);
  ImGui::InputDouble("##jump", &jumpTarget_, 0.0, 0.0, "%.0f s");
  ImGui::SameLine();
  if (ImGui::Button(jumpLabel)) viewer.jumpTo(jumpTarget_);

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
