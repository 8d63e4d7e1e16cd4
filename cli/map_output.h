#pragma once
// The rich map's files, as `richmap map --out-map` and `richmap serve --out-map` write them:
// PREFIX.{pgm,yaml,png} occupancy, the temperature and object layers, PREFIX.instances.json.

#include <string>

#include "mapping/fusion/rich_mapper.h"

namespace richmap::cli {

Status WriteRichMapFiles(const RichMapper& mapper, const std::string& prefix, const std::string& source);

}  // namespace richmap::cli
