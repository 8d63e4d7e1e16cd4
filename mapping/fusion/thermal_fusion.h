#pragma once
// Thermal fusion: the temperatures a scan's beams take from the thermal frame nearest in time
// (thesis Table 6.1), kept on the trajectory node as points in the robot frame so the
// temperature layer can be rebuilt from any particle's poses (rich_map.h).

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "mapping/fusion/beam_projector.h"
#include "mapping/sensor/laser_scan.h"
#include "mapping/sensor/thermal_frame.h"

namespace richmap {

struct ThermalObservation {
  Eigen::Vector2f point_in_robot;  // the beam's endpoint
  float celsius;
};
using ThermalObservations = std::vector<ThermalObservation>;

// Beams that the thermal camera sees (visible, inside the image) with their median-sampled
// temperature; beams without one are left out.
ThermalObservations FuseThermal(const LaserScan& scan, const ThermalFrame& frame, const BeamProjector& projector);

// Keeps the last few thermal frames and finds the one nearest a scan's stamp: scans, thermal
// frames and camera frames come at different rates (40, 25, 30 Hz) and may arrive out of order.
class ThermalFrameBuffer {
 public:
  explicit ThermalFrameBuffer(double tolerance_seconds = 0.03, std::size_t capacity = 8)
      : tolerance_seconds_(tolerance_seconds), capacity_(capacity) {}
  void Add(std::shared_ptr<const ThermalFrame> frame);
  // nullptr when no frame lies within the tolerance of the stamp.
  std::shared_ptr<const ThermalFrame> Nearest(double stamp_seconds) const;

 private:
  double tolerance_seconds_;
  std::size_t capacity_;
  std::vector<std::shared_ptr<const ThermalFrame>> frames_;
};

}  // namespace richmap
