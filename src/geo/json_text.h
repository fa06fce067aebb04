#pragma once
/// JSON text for the exports: nlohmann's layout, with every floating-point number in the
/// shortest form that reads back as the same double ("20.12864787", where nlohmann's dump
/// writes "20.128647870000002"), so that printed degrees show their 8 decimals and no more.
#include <nlohmann/json.hpp>
#include <string>

namespace uav::geo {

/// value as value.dump(indent) lays it out (compact for indent < 0); floats as std::to_chars
/// writes them, with ".0" kept on whole numbers; NaN and infinities as null, as dump does.
std::string jsonText(const nlohmann::ordered_json& value, int indent = -1);

}  // namespace uav::geo
