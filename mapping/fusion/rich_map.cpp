#include "mapping/fusion/rich_map.h"

#include <algorithm>
#include <vector>

#include "mapping/fusion/object_fusion.h"

namespace richmap {
namespace {

// Observations replay in the order they were made, so forgetting and clamping act as live.
template <typename Fn>
void ForEachNodeOldestFirst(const TrajectoryNode* newest, Fn&& fn) {
  std::vector<const TrajectoryNode*> chain;
  for (const TrajectoryNode* n = newest; n != nullptr; n = n->parent.get()) chain.push_back(n);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) fn(**it);
}

void InsertTemperatures(const TrajectoryNode& node, const TemperatureLayerOptions& options, TemperatureGrid* grid) {
  if (!node.readings.thermal) return;
  for (const ThermalObservation& o : *node.readings.thermal) {
    const Eigen::Vector2d point = node.pose * o.point_in_robot.cast<double>();
    (void)ObserveTemperature(options, grid->CellOf(point), o.celsius, node.stamp_seconds, grid);
  }
}

void InsertObjects(const TrajectoryNode& node, const ObjectLayerOptions& options, ObjectGrid* grid) {
  if (!node.readings.objects) return;
  const Eigen::Vector2i laser_cell =
      node.scan ? grid->CellOf((node.pose * RobotFromLaser(*node.scan)).translation()) : Eigen::Vector2i(0, 0);
  for (const ObjectObservation& o : *node.readings.objects) {
    const Eigen::Vector2i end = grid->CellOf(node.pose * o.point_in_robot.cast<double>());
    // A beam the camera watched that passes through an object's cells saw them empty: that is
    // how a bottle carried away fades (its beams now end on the wall behind). The last
    // cells before the endpoint are the surface's own blur and are left alone.
    if (node.scan) {
      ForEachCellBefore(laser_cell, end, [&](const Eigen::Vector2i& cell) {
        if ((cell - end).cwiseAbs().maxCoeff() <= options.surface_cells) return;
        const ObjectCell& c = grid->Get(cell);
        if (c.hits > 0.0f) ObserveObject(options, cell, 0, grid);
      });
    }
    ObserveObject(options, end, static_cast<std::uint8_t>(o.object_class), grid);
  }
}

// One node's readings into both layers: what every follow, replay and checkpoint does.
void InsertNode(const TrajectoryNode& node, const TemperatureLayerOptions& temperature_options,
                const ObjectLayerOptions& object_options, TemperatureGrid* temperature, ObjectGrid* objects) {
  InsertTemperatures(node, temperature_options, temperature);
  InsertObjects(node, object_options, objects);
}

}  // namespace

TrajectoryLayers::TrajectoryLayers(double resolution_meters, const TemperatureLayerOptions& temperature,
                                   const ObjectLayerOptions& objects)
    : temperature_options_(temperature),
      object_options_(objects),
      temperature_(resolution_meters),
      objects_(resolution_meters),
      checkpoint_temperature_(resolution_meters),
      checkpoint_objects_(resolution_meters) {}

void TrajectoryLayers::Insert(const TrajectoryNode& node) {
  InsertNode(node, temperature_options_, object_options_, &temperature_, &objects_);
}

// The nodes after `after` (exclusive; null: from the first) up to `newest`, oldest first.
// Empty when `after` is not an ancestor of `newest`.
static std::vector<const TrajectoryNode*> NodesSince(const TrajectoryNode* after, const TrajectoryNode* newest,
                                                     bool* is_ancestor) {
  std::vector<const TrajectoryNode*> chain;
  const TrajectoryNode* n = newest;
  for (; n != nullptr && n != after && (after == nullptr || n->index > after->index); n = n->parent.get()) {
    chain.push_back(n);
  }
  *is_ancestor = n == after;
  std::reverse(chain.begin(), chain.end());
  return chain;
}

// The layers of every node up to `newest`: the checkpoint's and the nodes since it. Not
// descending from the checkpoint cannot happen while the checkpoint is an ancestor of every
// particle; if it did, an empty map is right rather than layers of another trajectory.
static TrajectoryLayers::Drawing DrawSince(const TrajectoryNode* checkpoint, const TemperatureGrid& checkpoint_temperature,
                                           const ObjectGrid& checkpoint_objects,
                                           const std::shared_ptr<const TrajectoryNode>& newest,
                                           const TemperatureLayerOptions& temperature_options,
                                           const ObjectLayerOptions& object_options) {
  bool from_checkpoint = false;
  const std::vector<const TrajectoryNode*> chain = NodesSince(checkpoint, newest.get(), &from_checkpoint);
  const double resolution_meters = checkpoint_temperature.resolution_meters();
  TrajectoryLayers::Drawing drawing{from_checkpoint ? checkpoint_temperature : TemperatureGrid(resolution_meters),
                                    from_checkpoint ? checkpoint_objects : ObjectGrid(resolution_meters), newest};
  for (const TrajectoryNode* node : chain) {
    InsertNode(*node, temperature_options, object_options, &drawing.temperature, &drawing.objects);
  }
  return drawing;
}

void TrajectoryLayers::Follow(const std::shared_ptr<const TrajectoryNode>& newest) {
  if (newest == followed_) return;
  // Nothing followed yet: the layers are the checkpoint's, empty, and every node is new.
  bool extends = false;
  const std::vector<const TrajectoryNode*> since =
      newest ? NodesSince(followed_.get(), newest.get(), &extends) : std::vector<const TrajectoryNode*>{};
  if (extends) {
    for (const TrajectoryNode* node : since) Insert(*node);
  } else {
    Drawing drawing = DrawSince(checkpoint_.get(), checkpoint_temperature_, checkpoint_objects_, newest,
                                temperature_options_, object_options_);
    temperature_ = std::move(drawing.temperature);
    objects_ = std::move(drawing.objects);
    ++rebuilds_;
  }
  followed_ = newest;
}

std::function<TrajectoryLayers::Drawing(const std::shared_ptr<const TrajectoryNode>&)> TrajectoryLayers::Drawer() const {
  return [checkpoint = checkpoint_, temperature = checkpoint_temperature_, objects = checkpoint_objects_,
          temperature_options = temperature_options_,
          object_options = object_options_](const std::shared_ptr<const TrajectoryNode>& newest) {
    return DrawSince(checkpoint.get(), temperature, objects, newest, temperature_options, object_options);
  };
}

void TrajectoryLayers::Adopt(Drawing drawing) {
  temperature_ = std::move(drawing.temperature);
  objects_ = std::move(drawing.objects);
  followed_ = std::move(drawing.newest);
  ++adopted_;
}

void TrajectoryLayers::Advance(const std::shared_ptr<const TrajectoryNode>& ancestor) {
  if (ancestor == nullptr || ancestor == checkpoint_) return;
  bool is_ancestor = false;
  const std::vector<const TrajectoryNode*> chain = NodesSince(checkpoint_.get(), ancestor.get(), &is_ancestor);
  if (!is_ancestor) return;  // not later than the checkpoint on its line: nothing to fold in
  for (const TrajectoryNode* node : chain) {
    InsertNode(*node, temperature_options_, object_options_, &checkpoint_temperature_, &checkpoint_objects_);
  }
  checkpoint_ = ancestor;
}

void TrajectoryLayers::Resume(const TemperatureGrid& temperature, const ObjectGrid& objects,
                              const std::shared_ptr<const TrajectoryNode>& node) {
  checkpoint_temperature_ = temperature_ = temperature;
  checkpoint_objects_ = objects_ = objects;
  checkpoint_ = followed_ = node;
}

TemperatureGrid BuildTemperatureLayer(const TrajectoryNode* newest, double resolution_meters,
                                      const TemperatureLayerOptions& options) {
  TemperatureGrid grid(resolution_meters);
  ForEachNodeOldestFirst(newest, [&](const TrajectoryNode& node) { InsertTemperatures(node, options, &grid); });
  return grid;
}

ObjectGrid BuildObjectLayer(const TrajectoryNode* newest, double resolution_meters, const ObjectLayerOptions& options) {
  ObjectGrid grid(resolution_meters);
  ForEachNodeOldestFirst(newest, [&](const TrajectoryNode& node) { InsertObjects(node, options, &grid); });
  return grid;
}

}  // namespace richmap
