#include "render/imgui_layer.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <cfloat>
#include <fstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "render/ui_input.h"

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
  // Nothing held from an interactive frame (these are all false already in a headless-only
  // life, so headless frames are unchanged by this).
  for (bool& b : io.MouseDown) b = false;
  for (bool& k : io.KeysDown) k = false;
  io.MouseWheel = 0.0f;
  io.MouseWheelH = 0.0f;
  io.KeyCtrl = io.KeyShift = io.KeyAlt = io.KeySuper = false;
  io.InputQueueCharacters.resize(0);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
}

void ImGuiLayer::beginFrame(const UiInput& input) {
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  // ImGui 1.86 reads keys from io.KeysDown[io.KeyMap[key]]: our indices are UiKey's.
  static constexpr std::pair<ImGuiKey_, UiKey> kKeyMap[] = {
      {ImGuiKey_Tab, UiKey::Tab},
      {ImGuiKey_LeftArrow, UiKey::LeftArrow},
      {ImGuiKey_RightArrow, UiKey::RightArrow},
      {ImGuiKey_UpArrow, UiKey::UpArrow},
      {ImGuiKey_DownArrow, UiKey::DownArrow},
      {ImGuiKey_PageUp, UiKey::PageUp},
      {ImGuiKey_PageDown, UiKey::PageDown},
      {ImGuiKey_Home, UiKey::Home},
      {ImGuiKey_End, UiKey::End},
      {ImGuiKey_Insert, UiKey::Insert},
      {ImGuiKey_Delete, UiKey::Delete},
      {ImGuiKey_Backspace, UiKey::Backspace},
      {ImGuiKey_Space, UiKey::Space},
      {ImGuiKey_Enter, UiKey::Enter},
      {ImGuiKey_Escape, UiKey::Escape},
      {ImGuiKey_KeyPadEnter, UiKey::KeypadEnter},
      {ImGuiKey_A, UiKey::A},
      {ImGuiKey_C, UiKey::C},
      {ImGuiKey_V, UiKey::V},
      {ImGuiKey_X, UiKey::X},
      {ImGuiKey_Y, UiKey::Y},
      {ImGuiKey_Z, UiKey::Z},
  };
  for (const auto& [imguiKey, key] : kKeyMap) io.KeyMap[imguiKey] = static_cast<int>(key);
  for (bool& k : io.KeysDown) k = false;
  for (std::size_t i = 0; i < kUiKeyCount; ++i) io.KeysDown[i] = input.keysDown[i];
  io.KeyCtrl = input.ctrl;
  io.KeyShift = input.shift;
  io.KeyAlt = input.alt;
  io.KeySuper = input.super;

  io.DisplaySize = ImVec2(static_cast<float>(width_), static_cast<float>(height_));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  io.DeltaTime = input.deltaSeconds > 0.0 ? static_cast<float>(input.deltaSeconds) : 1.0f / 60.0f;
  io.MousePos =
      input.mouseInside ? ImVec2(input.mouseXPx, input.mouseYPx) : ImVec2(-FLT_MAX, -FLT_MAX);
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = input.mouseDown[static_cast<std::size_t>(b)];
  io.MouseWheel = input.wheel;
  io.MouseWheelH = 0.0f;
  io.InputQueueCharacters.resize(0);
  if (!input.text.empty()) io.AddInputCharactersUTF8(input.text.c_str());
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
