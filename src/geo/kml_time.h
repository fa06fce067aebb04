#pragma once
/// Mission times in KML: a scenario has no date, so its clock starts at the Unix epoch, and
/// t seconds into the mission is 1970-01-01T00:00:00Z plus t (docs/export.md, "KML").
#include <string>

namespace uav::geo {

/// t (s from the mission's start, >= 0) as an xsd:dateTime in UTC: "1970-01-01T00:50:00Z",
/// with milliseconds when t has a fraction ("...T00:00:01.5Z"). Times past the year 9999
/// (which xsd:dateTime readers may refuse) are written as 9999-12-31T23:59:59Z; negative or
/// non-finite times as the epoch.
std::string kmlTime(double seconds);

}  // namespace uav::geo
