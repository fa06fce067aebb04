#pragma once

#include "render/color.h"

/// Every colour and width the figures use, named for what it means, in one place.
/// Paper style: the white-background Matlab figures of the paper (thin grey Voronoi edges,
/// translucent threat discs, green initial track, red replanned track, red diamond targets).
/// Widths are in pixels of a 1024x1024 figure; sizes in pixels.
namespace uav::render::palette {

// Figure frame.
inline constexpr Color background = Color::hex(0xFFFFFF);  ///< figure background
inline constexpr Color axis = Color::hex(0x000000);        ///< axes box, ticks, tick labels
inline constexpr Color text = Color::hex(0x000000);        ///< title, labels, legend text
inline constexpr Color grid = Color::hex(0xE3E3E3);        ///< optional grid lines
inline constexpr Color legendFill = Color::hex(0xFFFFFF);  ///< legend box background
inline constexpr Color legendBorder = Color::hex(0x262626);
inline constexpr Color hudFill = Color::hex(0xFFFFFF, 0.82f);  ///< HUD panel, translucent
inline constexpr Color hudBorder = Color::hex(0x808080);
inline constexpr Color hudText = Color::hex(0x101010);
inline constexpr Color hudKey = Color::hex(0x505050);
inline constexpr Color labelBackground =
    Color::hex(0xFFFFFF, 0.75f);  ///< behind labels of dense fields
inline constexpr float axisWidthPx = 1.0f;
inline constexpr float tickLengthPx = 5.0f;

// Threats.
inline constexpr Color killZoneFill = Color::hex(0xFF7F7F, 0.28f);  ///< light red, translucent
inline constexpr Color killZoneStroke = Color::hex(0xD03C3C, 0.85f);
inline constexpr float killZoneStrokeWidthPx = 1.0f;
inline constexpr Color radarMarkerFill = Color::hex(0x1F4E9A);  ///< radar site triangle
inline constexpr Color radarMarkerStroke = Color::hex(0x0B1F40);
inline constexpr float radarMarkerSizePx = 9.0f;
inline constexpr Color samFill = Color::hex(0xFFAE5C, 0.28f);  ///< SAM disc, light orange
inline constexpr Color samStroke = Color::hex(0xDB7B1F, 0.85f);
inline constexpr Color samAltFill = Color::hex(0xB48CE0, 0.28f);  ///< second SAM kind, purple
inline constexpr Color samAltStroke = Color::hex(0x7D52B5, 0.85f);
inline constexpr Color samMarkerFill = Color::hex(0xDB7B1F);
inline constexpr Color samMarkerStroke = Color::hex(0x5A3008);
inline constexpr float samMarkerSizePx = 9.0f;

// Roadmap.
inline constexpr Color voronoiEdge = Color::hex(0x9C9C9C);  ///< thin grey
inline constexpr float voronoiEdgeWidthPx = 0.9f;
inline constexpr Color lethalVoronoiEdge = Color::hex(0xD9A3A3);  ///< light red-grey, dashed
inline constexpr float lethalVoronoiEdgeWidthPx = 0.9f;

// Tracks.
inline constexpr Color initialTrack = Color::hex(0x00A000);    ///< first plan, green
inline constexpr Color replannedTrack = Color::hex(0xE00000);  ///< after a replan, red
inline constexpr Color flownTrack = Color::hex(0x1A1A1A);      ///< where the UAV has been
/// A team's UAVs, one colour each (docs/teams.md): Okabe and Ito's colour-blind-safe set, in
/// the order that keeps the first ones apart from the red kill zones and orange SAM ranges;
/// past eight they repeat. A UAV's initial tracks are solid, its replanned ones dashed.
inline constexpr Color teamUav[8] = {
    Color::hex(0x0072B2), Color::hex(0x009E73), Color::hex(0xCC79A7), Color::hex(0xD55E00),
    Color::hex(0x56B4E9), Color::hex(0x000000), Color::hex(0xE69F00), Color::hex(0x8C7A00)};
inline constexpr Color teamNeutral = Color::hex(0x505050);  ///< the legend's line styles
inline constexpr float plannedWidthPx = 1.3f;               ///< planned paths: thin
inline constexpr float flownWidthPx = 2.6f;                 ///< flown path: thick

// Targets and UAV.
inline constexpr Color targetFill = Color::hex(0xE00000);  ///< red diamond
inline constexpr Color targetStroke = Color::hex(0x700000);
inline constexpr float targetSizePx = 11.0f;
inline constexpr Color targetMove = Color::hex(0x00A000);  ///< green dotted move line
inline constexpr float targetMoveWidthPx = 1.6f;
inline constexpr Color fadedTargetFill = Color::hex(0xE00000, 0.28f);  ///< where it was
inline constexpr Color fadedTargetStroke = Color::hex(0x700000, 0.35f);
inline constexpr Color uavFill = Color::hex(0x2B2B2B);
inline constexpr Color uavStroke = Color::hex(0x000000);
inline constexpr float uavSizePx = 20.0f;
inline constexpr Color startFill = Color::hex(0x000000);  ///< start point square
inline constexpr float startSizePx = 9.0f;
inline constexpr Color hitMarkFill = Color::hex(0xFFD21F);  ///< yellow star where a hit landed
inline constexpr Color hitMarkStroke = Color::hex(0x000000);
inline constexpr float hitMarkSizePx = 18.0f;
/// Where a pop-up radar destroyed the UAV: a large X, and its label, in dark red.
inline constexpr Color destroyedStroke = Color::hex(0x9A0000);
inline constexpr float destroyedSizePx = 20.0f;
inline constexpr float markerStrokeWidthPx = 1.0f;

}  // namespace uav::render::palette
