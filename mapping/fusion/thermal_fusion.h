#pragma once
// Thermal fusion: the temperatures a scan's beams take from the thermal frame nearest in time
// (thesis Table 6.1), kept on the trajectory node as points in the robot frame so the
// temperature layer can be rebuilt from any particle's poses (rich_map.h).

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "mapping/fusion/beam_projector.h"
#include "mapping/fusion/nearest_in_time.h"
#include "mapping/sensor/laser_scan.h"
#include "mapping/sensor/thermal_frame.h"

namespace richmap {

struct ThermalObservation {
  Eigen::Vector2f point_in_robot;  // the beam's endpoint
  float celsius;
};
using ThermalObservations = std::vector<ThermalObservation>;

// Beams that the thermal camera sees (visible, inside the image) with their median-sampled
// temperature; beams without one are left out. So are beams at a silhouette — next to a jump
// in range, or to a beam with no echo: their pixels mix the near surface with what lies
// behind it (a 120 C boiler's edge beams read the 20 C wall behind and pulled its cells down
// by 9 C), and a calibration error of a pixel moves them across the edge.
ThermalObservations FuseThermal(const LaserScan& scan, const ThermalFrame& frame, const BeamProjector& projector);

using ThermalFrameBuffer = NearestInTime<ThermalFrame>;

}  // namespace richmap
