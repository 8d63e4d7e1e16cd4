#pragma once
// Writes the rich layers as files, over the same cells as the occupancy image so every layer
// of one map lines up pixel for pixel (PREFIX.yaml gives origin and resolution for all):
//   PREFIX.temperature.png   RGB for people: blue cold .. red hot over 0..150 C (the console's
//                            and thermal feed's palette), black where no temperature was seen
//   PREFIX.temperature.pfm   float32 C, NaN where none — lossless, for tools (PFM)
//   PREFIX.objects.png       RGB: gas cylinders red, extinguishers orange, brighter the surer
//   PREFIX.objects.pfm       float32 object probability, NaN where never observed
//   PREFIX.object_class.png  8-bit class of each cell's latest hit (0 none, 1 gas cylinder,
//                            2 fire extinguisher)

#include <string>

#include "mapping/common/status.h"
#include "mapping/grid/grid_geometry.h"
#include "mapping/grid/rich_layers.h"

namespace richmap::server {

Status WriteRichLayers(const GridGeometry& geometry, const TemperatureGrid& temperature, const ObjectGrid& objects,
                       const std::string& prefix);

}  // namespace richmap::server
