#include "render/imgui_layer.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <cfloat>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace uav::render {
namespace {

// Latin-1, Greek, general punctuation (dashes, bullets), arrows, mathematical operators.
constexpr ImWchar kGlyphRanges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2010, 0x205E,
                                    0x2190, 0x21FF, 0x2200, 0x22FF, 0};

// Frames advance by this much: fixed, so nothing ImGui animates depends on wall-clock time.
constexpr float kFrameSeconds = 1.0f / 30.0f;

void requireReadable(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  char byte = 0;
  if (!file || !file.read(&byte, 1)) {
    throw std::runtime_error("font not found or unreadable: " + path +
                             " (install Debian package fonts-dejavu-core, or set "
                             "RenderOptions::fontPath to a TTF file)");
  }
}

}  // namespace

ImGuiLayer::ImGuiLayer(const std::string& fontPath, float bodyPx, float titlePx, int widthPx,
                       int heightPx)
    : bodyPx_(bodyPx), titlePx_(titlePx), width_(widthPx), height_(heightPx) {
  requireReadable(fontPath);
  IMGUI_CHECKVERSION();
  ImGuiContext* previous = ImGui::GetCurrentContext();
  context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini read or written
  io.LogFilename = nullptr;
  io.ConfigFlags |= ImGuiConfigFlags_NoMouseCursorChange;

  ImFontConfig config;
  config.OversampleH = 3;
  config.OversampleV = 1;
  body_ = io.Fonts->AddFontFromFileTTF(fontPath.c_str(), bodyPx, &config, kGlyphRanges);
  title_ = io.Fonts->AddFontFromFileTTF(fontPath.c_str(), titlePx, &config, kGlyphRanges);
  if (body_ == nullptr || title_ == nullptr || !io.Fonts->Build()) {
    ImGui::DestroyContext(context_);
    ImGui::SetCurrentContext(previous);
    throw std::runtime_error("Dear ImGui could not load the font " + fontPath);
  }
  io.FontDefault = body_;

  ImGui::StyleColorsLight();
  ImGuiStyle& style = ImGui::GetStyle();
  style.AntiAliasedLines = true;
  style.AntiAliasedFill = true;

  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui::DestroyContext(context_);
    ImGui::SetCurrentContext(previous);
    throw std::runtime_error(
        "Dear ImGui OpenGL3 backend failed to initialise on the OSMesa "
        "context");
  }
  backendReady_ = true;

  // Warm-up: ImGui creates the font texture and settles its window state in the first frame,
  // and draws nothing for new windows in it.
  beginFrame();
  endFrame();
}

ImGuiLayer::~ImGuiLayer() {
  if (context_ == nullptr) return;
  ImGui::SetCurrentContext(context_);
  if (backendReady_) ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(context_);
}

void ImGuiLayer::beginFrame() {
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width_), static_cast<float>(height_));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  io.DeltaTime = kFrameSeconds;
  io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
}

ImDrawList* ImGuiLayer::canvas() const {
  return ImGui::GetBackgroundDrawList();
}

void ImGuiLayer::endFrame() {
  ImGui::Render();
}

void ImGuiLayer::renderCanvas() {
  renderLists(true);
}

void ImGuiLayer::renderWindows() {
  renderLists(false);
}

void ImGuiLayer::renderLists(bool canvasPart) {
  ImDrawData* all = ImGui::GetDrawData();
  if (all == nullptr || !all->Valid) return;
  // ImGui orders the lists: background (our canvas), windows, foreground. Render a prefix or
  // the rest of them, so GL drawing can go in between.
  const ImDrawList* background = ImGui::GetBackgroundDrawList();
  int split = 0;
  for (int i = 0; i < all->CmdListsCount; ++i) {
    if (all->CmdLists[i] == background) {
      split = i + 1;
      break;
    }
  }
  std::vector<ImDrawList*> lists;
  const int begin = canvasPart ? 0 : split;
  const int end = canvasPart ? split : all->CmdListsCount;
  ImDrawData part = *all;
  part.TotalIdxCount = 0;
  part.TotalVtxCount = 0;
  for (int i = begin; i < end; ++i) {
    lists.push_back(all->CmdLists[i]);
    part.TotalIdxCount += all->CmdLists[i]->IdxBuffer.Size;
    part.TotalVtxCount += all->CmdLists[i]->VtxBuffer.Size;
  }
  if (lists.empty()) return;
  part.CmdLists = lists.data();
  part.CmdListsCount = static_cast<int>(lists.size());
  ImGui_ImplOpenGL3_RenderDrawData(&part);
}

}  // namespace uav::render
