#include "render/golden.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string_view>

#include "io/errors.h"
#include "render/png_reader.h"
#include "render/png_writer.h"

namespace uav::testing {
namespace {

bool envSet(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0';
}

bool updateRequested() {
  const char* value = std::getenv("UAVSIM_UPDATE_GOLDEN");
  return value != nullptr && std::string_view(value) == "1";
}

// "render/figure_512.png" -> "render_figure_512"
std::string flatStem(const std::string& name) {
  std::string stem = std::filesystem::path(name).replace_extension().string();
  for (char& c : stem) {
    if (c == '/' || c == '\\') c = '_';
  }
  return stem;
}

}  // namespace

std::string goldenPath(const std::string& name) {
  return (std::filesystem::path(UAVSIM_GOLDEN_DIR) / name).string();
}

std::string goldenFailureDir() {
  return UAVSIM_GOLDEN_FAILURE_DIR;
}

render::ImageComparison compareWithGolden(const render::Image& actual, const std::string& name,
                                          const GoldenTolerance& tolerance) {
  try {
    return render::compareImages(actual, render::readPng(goldenPath(name)), tolerance.channel);
  } catch (const io::InputError&) {
    return render::ImageComparison{};  // no golden: nothing compared, which fails within()
  }
}

void expectMatchesGolden(const render::Image& actual, const std::string& name,
                         const GoldenTolerance& tolerance) {
  const std::string path = goldenPath(name);
  if (updateRequested()) {
    if (envSet("CI")) {
      ADD_FAILURE() << "UAVSIM_UPDATE_GOLDEN=1 is refused under CI (CI is set): goldens are "
                       "updated deliberately, on a developer machine, and committed. Golden: "
                    << path;
      return;
    }
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
    EXPECT_NO_THROW(render::writePng(path, actual)) << path;
    std::cout << "[golden] updated " << path << "\n";
    return;
  }

  std::optional<render::Image> expected;
  try {
    expected = render::readPng(path);
  } catch (const io::InputError& e) {
    ADD_FAILURE() << "golden " << name << " missing or unreadable (" << e.what()
                  << "). Create it deliberately with UAVSIM_UPDATE_GOLDEN=1 (see "
                     "tests/golden/README.md).";
    return;
  }
  const render::ImageComparison result =
      render::compareImages(actual, *expected, tolerance.channel);
  if (result.within(tolerance.maxBadFraction, tolerance.maxRms)) return;

  namespace fs = std::filesystem;
  const fs::path dir = goldenFailureDir();
  std::error_code ec;
  fs::create_directories(dir, ec);
  const std::string stem = flatStem(name);
  const std::string actualPath = (dir / (stem + ".actual.png")).string();
  const std::string expectedPath = (dir / (stem + ".expected.png")).string();
  const std::string diffPath = (dir / (stem + ".diff.png")).string();
  render::writePng(actualPath, actual);
  render::writePng(expectedPath, *expected);
  render::writePng(diffPath, render::diffImage(actual, *expected, tolerance.channel));
  char allowed[128];
  std::snprintf(allowed, sizeof(allowed),
                "allowed: %.3g%% bad pixels (channel difference > %d), RMS %.3g",
                100.0 * tolerance.maxBadFraction, tolerance.channel, tolerance.maxRms);
  ADD_FAILURE() << "image differs from golden " << path << ": " << result.summary() << " ("
                << allowed << ")\n"
                << "  actual:   " << actualPath << "\n"
                << "  expected: " << expectedPath << "\n"
                << "  diff:     " << diffPath << " (red: bad pixels, blue: small differences x10)\n"
                << "  if the change is intended, update with UAVSIM_UPDATE_GOLDEN=1 and commit.";
}

}  // namespace uav::testing
