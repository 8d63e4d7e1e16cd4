#pragma once
// The rich map's files, as `richmap map --out-map` and `richmap serve --out-map` write them:
// PREFIX.{pgm,yaml,png} occupancy, the temperature and object layers, PREFIX.instances.json,
// PREFIX.hot_zones.json (each region at or above kHotZoneCelsius with its mean and peak),
// PREFIX.path.json (the best trajectory's nodes, for `richmap plan`).

#include <string>

#include "mapping/fusion/rich_mapper.h"

namespace richmap::cli {

constexpr float kHotZoneCelsius = 60.0f;  // the console's default alert threshold

Status WriteRichMapFiles(const RichMapper& mapper, const std::string& prefix, const std::string& source);

}  // namespace richmap::cli
