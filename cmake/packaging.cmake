# The Debian package uavsim_VERSION_ARCH.deb (CPack's DEB generator; scripts/package.sh builds
# it with the prefix /usr, scripts/test-package.sh installs it into a fresh Debian 12 root).
# The version is the project's VERSION, like `uavsim --version` and uavsim.__version__.
set(UAVSIM_PACKAGE_MAINTAINER "uavsim maintainers <maintainers@users.noreply.uavsim.example>"
    CACHE STRING "The Maintainer field of the Debian package")
set(UAVSIM_PACKAGE_HOMEPAGE "" CACHE STRING
    "The Homepage field of the Debian package (left out when empty: the project has no public page yet)")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME uavsim)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT ${UAVSIM_PACKAGE_MAINTAINER})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "UAV path planning simulator: Voronoi/Dijkstra/APF planning against radars and SAM sites")
# Debian's extended description: lines after the summary, each indented by CPack.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION_SUMMARY}
Plans and flies a UAV attacking several moving targets through a field of radars and SAM
sites (Chen, Chen and Xu): a Voronoi roadmap with the paper's weighted fuel/threat cost,
Dijkstra and an improved artificial potential field, and a refined least-cost method beside
grid A* and RRT*. A time-stepped world replans as targets move; runs are recorded as JSON/CSV
and drawn headlessly (OSMesa) as figures, frames and videos.
.
Ships the uavsim program, the uavsim Python module (python3), the example scenarios in
/usr/share/uavsim/scenarios and the documentation.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # uavsim_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
if(UAVSIM_PACKAGE_HOMEPAGE)
  set(CPACK_DEBIAN_PACKAGE_HOMEPAGE ${UAVSIM_PACKAGE_HOMEPAGE})
endif()
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)

# The shared libraries of the program and the module, by dpkg-shlibdeps (dpkg-dev); below, what
# it cannot see: the interpreter the module was built for (its ABI suffix names one minor
# version), NumPy (the module's arrays), and the font the renderer reads at run time
# (render::kDefaultFontPath).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(uavsim_depends fonts-dejavu-core)
if(UAVSIM_PYTHON)
  math(EXPR uavsim_python_next_minor "${Python_VERSION_MINOR} + 1")
  list(APPEND uavsim_depends
       "python3 (>= ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}~)"
       "python3 (<< ${Python_VERSION_MAJOR}.${uavsim_python_next_minor})"
       python3-numpy)
endif()
list(JOIN uavsim_depends ", " CPACK_DEBIAN_PACKAGE_DEPENDS)
# Videos (--video, mission.mp4) are encoded by an ffmpeg child; report.png is drawn by
# share/uavsim/scripts/campaign_report.py with matplotlib. GDAL's ogr2ogr converts GIS layers
# for `import-threats` (docs/export.md).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg, python3-matplotlib")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "gdal-bin")

include(CPack)
