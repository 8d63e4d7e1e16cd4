#pragma once
// EstimateRecorder: pairs the simulator's true pose with the SLAM estimate at every scan fed,
// and scores the estimate as the final best trajectory has it (a scan's pose is its node's
// final pose composed with the motion since), aligned to the truth.

#include <vector>

#include "mapping/evaluation/trajectory_metrics.h"
#include "mapping/slam/rbpf_slam.h"

namespace richmap::testing {

class EstimateRecorder {
 public:
  // Call right after slam.AddScan(scan).
  void Record(double stamp_seconds, const Rigid2& true_pose, const RbpfSlam& slam) {
    truth_.push_back({stamp_seconds, true_pose});
    estimates_.push_back({slam.latest_node_index(), slam.latest_node_from_robot()});
  }

  std::vector<StampedPose> Estimate(const RbpfSlam& slam) const {
    const std::vector<Rigid2> nodes = slam.BestTrajectory();
    std::vector<StampedPose> estimate;
    for (std::size_t i = 0; i < truth_.size(); ++i) {
      estimate.push_back({truth_[i].stamp_seconds, nodes[estimates_[i].first] * estimates_[i].second});
    }
    return estimate;
  }

  AbsoluteResult Absolute(const RbpfSlam& slam) const { return EvaluateAbsolute(Estimate(slam), truth_, 1e-6); }

 private:
  std::vector<StampedPose> truth_;
  std::vector<std::pair<int, Rigid2>> estimates_;
};

}  // namespace richmap::testing
