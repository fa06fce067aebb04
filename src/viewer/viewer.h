#pragma once
/// The interactive viewer's state machine: a live world stepped in real time (a sim::World, or a
/// team::TeamWorld for a team's scenario), what the figure shows, and the operator's commands
/// (play/pause, speed, step, restart, jump to a time, k, layers, HUD, save PNG; for a team,
/// follow one UAV and show one UAV). No window system and no GL here: a window feeds it real
/// time and commands, a renderer draws scene().
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "figure/layers.h"
#include "figure/mission_scene.h"
#include "figure/team_scene.h"
#include "render/figure_renderer.h"
#include "render/scene.h"
#include "render/ui_input.h"
#include "scenario/scenario.h"
#include "sim/world.h"
#include "team/team_world.h"

namespace uav::viewer {

/// Playback speed limits, simulated seconds per real second.
inline constexpr double kMinSpeed = 10.0;
inline constexpr double kMaxSpeed = 5000.0;
/// Default speed: the paper's mission (about 38,000 s) plays in about 38 s.
inline constexpr double kDefaultSpeed = 1000.0;
/// Real time one tick may advance at most, s: after a stall (a slow frame, a jump) the world
/// does not race to catch up.
inline constexpr double kMaxTickSeconds = 0.25;
/// How far "follow" zooms in: the view is the battlefield's shape, 1 / zoom of its size.
inline constexpr double kMinFollowZoom = 1.0;
inline constexpr double kMaxFollowZoom = 8.0;
inline constexpr double kDefaultFollowZoom = 2.0;

struct ViewerOptions {
  double speed = kDefaultSpeed;  ///< simulated s per real s, clamped to [kMinSpeed, kMaxSpeed]
  bool playing = true;           ///< start playing (false: paused)
  figure::FigureOptions figure;  ///< layers, HUD, title, image size of the figure
  std::string saveDir = ".";     ///< where savePng() writes
  /// A team's scenario: the UAV (index into the team) to follow, to show alone, and the zoom
  /// while following (Viewer::setFollow, setOnlyUav, setFollowZoom).
  std::optional<size_t> follow;
  std::optional<size_t> onlyUav;
  double followZoom = kDefaultFollowZoom;
};

/// What the operator can ask for by key (see shortcutsFor()).
enum class Command { TogglePlay, Step, Restart, SavePng, Quit, TogglePanel };

/// The commands the keys pressed in `input` ask for: space = play/pause, right arrow = one step,
/// r = restart, s = save PNG, q or Escape = quit, p = show/hide the control panel. Letters come
/// from the typed text, so they follow the keyboard layout; with Ctrl or Alt held none apply.
std::vector<Command> shortcutsFor(const render::UiInput& input);

class Viewer {
 public:
  /// Starts a world from `scenario` at t = 0: a team::TeamWorld for a team's scenario
  /// (scenario.isTeam), else a sim::World. Throws what they throw.
  Viewer(sim::Scenario scenario, ViewerOptions options = {});

  /// A team's scenario: teamWorld() is live, world() is not.
  bool isTeam() const { return team_ != nullptr; }
  /// The world's time, s, and whether its run has ended (either kind of world).
  double time() const;
  bool done() const;

  // --- time -----------------------------------------------------------------------------
  /// Advances real time by `realSeconds` (s; clamped to [0, kMaxTickSeconds]): when playing,
  /// the world is stepped (its fixed dt) while the simulated time owed, speed * realSeconds
  /// accumulated over ticks, is at least one step. Pauses by itself when the run ends.
  /// Returns the number of steps taken.
  int tick(double realSeconds);
  /// Plays; at the end of the run, from the start again.
  void play();
  void pause();
  void togglePlay();
  bool playing() const { return playing_; }
  /// Sets the speed, simulated s per real s, clamped to [kMinSpeed, kMaxSpeed].
  void setSpeed(double simSecondsPerSecond);
  double speed() const { return speed_; }
  /// One world step (the scenario's dt), and pause.
  void stepOnce();
  /// A new world from the scenario, at t = 0 (operator k changes are gone: the scenario's k
  /// and its set_k events apply again). Play/pause, speed, layers and HUD are kept.
  void restart();
  /// Restarts and steps until the world's time reaches `timeSeconds` (s) or the run ends, as
  /// `uavsim render --at` does: the same T always gives the same world. Returns the time
  /// reached, s.
  double jumpTo(double timeSeconds);

  // --- planning ------------------------------------------------------------------------
  /// The operator's k (combat intention, [0, 1]): World::requestWeight, so the UAV replans at
  /// the next step with reason weight_changed. Ignored once the run has ended, and for a team
  /// (its world takes no k changes).
  void setWeight(double k);

  // --- what is shown -------------------------------------------------------------------
  void setLayerShown(figure::Layer layer, bool shown);
  bool layerShown(figure::Layer layer) const;
  void setHud(bool shown);
  bool hud() const { return options_.figure.hud; }
  /// Size of the figure in px (the renderer's): the legend's corner depends on it.
  void setFigureSize(int widthPx, int heightPx);
  const figure::FigureOptions& figureOptions() const { return options_.figure; }
  /// The mission figure of the world now: figure::missionScene(world(), figureOptions()), or
  /// for a team figure::teamScene(teamWorld(), figureOptions(), teamSceneOptions()): the same
  /// Scene `uavsim render` draws (for a team, when it follows none and shows all).
  render::Scene scene() const;

  // --- a team's UAVs (ignored for a lone UAV's world) ------------------------------------------
  /// Keeps the view centred on UAV `index` (into the team; its position now, or where it was
  /// lost), at followZoom(); empty: the whole battlefield. An index past the team is ignored.
  void setFollow(std::optional<size_t> index);
  std::optional<size_t> follow() const { return follow_; }
  /// How far the view zooms in while following, clamped to [kMinFollowZoom, kMaxFollowZoom].
  void setFollowZoom(double zoom);
  double followZoom() const { return followZoom_; }
  /// Draws UAV `index` only (TeamSceneOptions::onlyUav); empty: every UAV. An index past the
  /// team is ignored.
  void setOnlyUav(std::optional<size_t> index);
  std::optional<size_t> onlyUav() const { return onlyUav_; }
  /// What teamScene() is given: follow() as a view about the UAV, onlyUav().
  figure::TeamSceneOptions teamSceneOptions() const;

  /// Renders scene() headlessly with `renderer` (no panel: the pixels of `uavsim render`) and
  /// writes it to saveDir/NAME-tTTTTTT.png. Returns the path written; on failure returns
  /// nothing, and lastMessage() says why. Either way lastMessage() describes the result.
  std::optional<std::string> savePng(render::FigureRenderer& renderer);
  /// The last result worth showing the operator (a saved file name, an error), or empty.
  const std::string& lastMessage() const { return message_; }

  /// Runs a key command (Quit sets quitRequested(); TogglePanel is the window's business and is
  /// ignored here). SavePng needs the renderer; may be null for the other commands.
  void apply(Command command, render::FigureRenderer* renderer);
  bool quitRequested() const { return quit_; }
  void requestQuit() { quit_ = true; }

  /// The lone UAV's world; throws std::logic_error for a team's (see teamWorld()).
  const sim::World& world() const;
  /// The team's world; throws std::logic_error for a lone UAV's (see world()).
  const team::TeamWorld& teamWorld() const;
  const sim::Scenario& scenario() const { return scenario_; }
  /// The file name savePng() would write now (without the directory).
  std::string pngName() const;

 private:
  sim::Scenario scenario_;
  ViewerOptions options_;
  /// A new world from the scenario, of its kind.
  void startWorld();
  void stepWorld();

  std::unique_ptr<sim::World> world_;      ///< a lone UAV's scenario
  std::unique_ptr<team::TeamWorld> team_;  ///< a team's
  std::optional<size_t> follow_;
  std::optional<size_t> onlyUav_;
  double followZoom_ = kDefaultFollowZoom;
  bool playing_ = true;
  double speed_ = kDefaultSpeed;
  double owedSeconds_ = 0.0;  ///< simulated time owed by real time but not stepped yet, s
  std::string message_;
  bool quit_ = false;
};

}  // namespace uav::viewer
