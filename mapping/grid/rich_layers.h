#pragma once
// Rich layers — thesis Table 6.2: besides occupancy (hits / visits, occupancy_grid.h), each
// cell keeps a temperature and an object probability as averages of its observations, with
// clamping so the map follows a changing scene: a wall catching fire, or a bottle carried away,
// shows within a bounded number of observations. Layers share the occupancy grid's geometry
// and tiles (copy-on-write), so snapshots and the wire treat them alike.

#include <array>
#include <cstdint>

#include "mapping/common/status.h"
#include "mapping/grid/tiled_grid.h"

namespace richmap {

enum class TemperatureUpdate {
  kRunningAverage,        // the thesis: sum / count, with count clamped
  kLastN,                 // the mean of the last N observations
  kExponentialForgetting, // the thesis's future work: older observations fade with time
};

struct TemperatureLayerOptions {
  TemperatureUpdate mode = TemperatureUpdate::kExponentialForgetting;
  // kRunningAverage: the count stops growing here, so a new observation always weighs at
  // least 1 / clamp (the thesis's clamping).
  int clamp_observations = 10;
  // kLastN: how many observations are averaged (at most kMaxLastN).
  int last_n = 8;
  // kExponentialForgetting: a new observation weighs 1 - exp(-dt / time_constant), dt being
  // the time since the cell's previous one, but never less than min_weight — so a wall seen
  // 40 times a second still follows a change within a bounded number of observations. With
  // 0.4, a jump from 20 to 200 C is within 1.1 C after 10 observations.
  double time_constant_seconds = 5.0;
  double min_weight = 0.4;
  Status Validate() const;
};

struct TemperatureCell {
  static constexpr int kMaxLastN = 8;
  float celsius = 0.0f;  // the layer's estimate; meaningless while count == 0
  std::uint16_t count = 0;  // observations so far (clamped in kRunningAverage)
  std::uint8_t ring_head = 0;
  double last_stamp_seconds = 0.0;
  std::array<float, kMaxLastN> recent{};  // kLastN only

  bool known() const { return count > 0; }
};

using TemperatureGrid = TiledGrid<TemperatureCell>;

// Adds one observation; a non-finite or implausible temperature is refused and the cell left
// as it was.
Status ObserveTemperature(const TemperatureLayerOptions& options, const Eigen::Vector2i& cell, float celsius,
                          double stamp_seconds, TemperatureGrid* grid);

// Object probability: of the observations of a cell with the camera looking — a beam ending
// in it, or passing through it — how many ended in it inside a detection box of a class. The
// history is clamped to `clamp_observations`, so each empty observation multiplies the
// probability by (clamp - 1) / clamp: with the default 10, a removed object's cells fall
// below one half after 7 empty observations (a pass or two of the robot), and its instance
// goes 3 updates later (InstanceTrackerOptions).
struct ObjectLayerOptions {
  int clamp_observations = 10;
  // A beam passing through a cell within this many cells of its endpoint does not count as
  // seeing it empty: at 5 cm the surface it hit is blurred over a cell or two.
  int surface_cells = 2;
  Status Validate() const;
};

struct ObjectCell {
  // Weights rather than integer counts: clamping scales them, and integers would round a
  // fading object to a standstill.
  float observations = 0.0f;
  float hits = 0.0f;
  std::uint8_t object_class = 0;  // the class of the latest hit; 0 = none

  bool known() const { return observations > 0.0f; }
  float probability() const { return observations > 0.0f ? hits / observations : 0.0f; }
};

using ObjectGrid = TiledGrid<ObjectCell>;

// object_class 0: the cell was seen and no detection covered it.
void ObserveObject(const ObjectLayerOptions& options, const Eigen::Vector2i& cell, std::uint8_t object_class,
                   ObjectGrid* grid);

}  // namespace richmap
