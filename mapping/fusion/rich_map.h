#pragma once
// The rich layers of one trajectory: built from the readings kept on its nodes at that
// trajectory's poses, so when the best particle changes the temperature and object maps move
// with it instead of keeping observations placed by a particle that lost.

#include <functional>
#include <memory>

#include "mapping/fusion/thermal_fusion.h"
#include "mapping/grid/rich_layers.h"
#include "mapping/slam/rbpf_slam.h"

namespace richmap {

// Follows one trajectory as it grows. When the new newest node descends from the one followed
// last, only the readings since are inserted; any other change of trajectory (the best particle changed,
// resampling) replays the nodes since the checkpoint, oldest first, onto the checkpoint's
// layers. The checkpoint holds every node up to an ancestor all particles share (Advance),
// so a replay costs the nodes since the particles last agreed — tens — not the whole mission.
// All give the same layers: insertion is a deterministic replay in node order.
class TrajectoryLayers {
 public:
  TrajectoryLayers(double resolution_meters, const TemperatureLayerOptions& temperature,
                   const ObjectLayerOptions& objects);

  void Follow(const std::shared_ptr<const TrajectoryNode>& newest);

  // The layers of a trajectory drawn elsewhere: Drawer() returns a function that draws the
  // chain ending at a node as Follow would, from this checkpoint on, touching nothing of this
  // object (the graph's optimisation thread calls it; the checkpoint must not move meanwhile,
  // and for the graph it never does). Adopt takes its drawing in as the layers followed up to
  // its node, so a Follow after it inserts only the nodes since.
  struct Drawing {
    TemperatureGrid temperature;
    ObjectGrid objects;
    std::shared_ptr<const TrajectoryNode> newest;
  };
  std::function<Drawing(const std::shared_ptr<const TrajectoryNode>& newest)> Drawer() const;
  void Adopt(Drawing drawing);
  // Moves the checkpoint forward to `ancestor`, an ancestor of every trajectory that will be
  // followed from now on (RbpfSlam::CommonAncestor()); after it, readings older than
  // `ancestor` are never read again.
  void Advance(const std::shared_ptr<const TrajectoryNode>& ancestor);

  // Crash recovery: the saved layers become the checkpoint at `node` (the resumed trajectory's
  // newest node, an ancestor of every particle), and what is followed from there adds to them.
  void Resume(const TemperatureGrid& temperature, const ObjectGrid& objects,
              const std::shared_ptr<const TrajectoryNode>& node);

  const TemperatureGrid& temperature() const { return temperature_; }
  const ObjectGrid& objects() const { return objects_; }
  int rebuilds() const { return rebuilds_; }
  int adopted() const { return adopted_; }

 private:
  void Insert(const TrajectoryNode& node);

  TemperatureLayerOptions temperature_options_;
  ObjectLayerOptions object_options_;
  TemperatureGrid temperature_;
  ObjectGrid objects_;
  std::shared_ptr<const TrajectoryNode> followed_;
  // The layers of every node up to and including checkpoint_ (none when it is null).
  TemperatureGrid checkpoint_temperature_;
  ObjectGrid checkpoint_objects_;
  std::shared_ptr<const TrajectoryNode> checkpoint_;
  int rebuilds_ = 0;
  int adopted_ = 0;
};

// One-off builds of a trajectory's layers (tests, offline tools).
TemperatureGrid BuildTemperatureLayer(const TrajectoryNode* newest, double resolution_meters,
                                      const TemperatureLayerOptions& options);
ObjectGrid BuildObjectLayer(const TrajectoryNode* newest, double resolution_meters, const ObjectLayerOptions& options);

}  // namespace richmap
