// Renders the synthetic figure (with and without HUD) to PNGs, for looking at the output:
//   render_demo OUT_DIR [WIDTH HEIGHT]
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>

#include "render/figure_renderer.h"
#include "render/png_writer.h"
#include "render/synthetic_scene.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR [WIDTH HEIGHT]\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const int width = argc > 3 ? std::atoi(argv[2]) : 1024;
  const int height = argc > 3 ? std::atoi(argv[3]) : 1024;
  try {
    uav::render::FigureRenderer renderer(width, height);
    std::printf("GL: %s\n", renderer.glDescription().c_str());
    for (bool hud : {false, true}) {
      uav::render::SyntheticSceneSpec spec;
      spec.hud = hud;
      const auto image = renderer.render(uav::render::syntheticFigureScene(spec));
      const std::string path = dir + (hud ? "/figure_hud.png" : "/figure.png");
      uav::render::writePng(path, image);  // io::OutputError: reported below
      std::printf("wrote %s\n", path.c_str());
    }
    // Every marker shape, small and large, and aircraft at several headings.
    using namespace uav::render;
    Scene gallery;
    gallery.view = ViewRect{0, 0, 90, 40};
    gallery.title = "Markers";
    const MarkerShape shapes[] = {MarkerShape::Diamond,  MarkerShape::Triangle, MarkerShape::Square,
                                  MarkerShape::Circle,   MarkerShape::Cross,    MarkerShape::X,
                                  MarkerShape::Aircraft, MarkerShape::Star};
    for (int i = 0; i < 8; ++i) {
      for (int big = 0; big < 2; ++big) {
        Marker m;
        m.positionKm = PointKm(6 + 11 * i, big ? 28 : 8);
        m.shape = shapes[i];
        m.sizePx = big ? 60.0f : 12.0f;
        m.strokeWidthPx = big ? 2.0f : 1.0f;
        gallery.markers.push_back(m);
      }
    }
    for (int i = 0; i < 8; ++i) {
      Marker m;
      m.positionKm = PointKm(6 + 11 * i, 18);
      m.shape = MarkerShape::Aircraft;
      m.sizePx = 24.0f;
      m.fill = palette::uavFill;
      m.stroke = palette::uavStroke;
      m.headingRad = i * std::numbers::pi / 4;
      gallery.markers.push_back(m);
    }
    const std::string path = dir + "/markers.png";
    writePng(path, renderer.render(gallery));
    std::printf("wrote %s\n", path.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_demo: %s\n", e.what());
    return 1;
  }
  return 0;
}
