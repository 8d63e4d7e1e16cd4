#pragma once
// EstimateRecorder: pairs the simulator's true pose with the SLAM estimate at every scan fed,
// and scores the estimate as the final best trajectory has it (a scan's pose is its node's
// final pose composed with the motion since), aligned to the truth.

#include <algorithm>
#include <cmath>
#include <vector>

#include "mapping/evaluation/trajectory_metrics.h"
#include "mapping/slam/rbpf_slam.h"

namespace richmap::testing {

class EstimateRecorder {
 public:
  // Call right after slam.AddScan(scan).
  // `Slam`: RbpfSlam or GraphSlam.
  template <typename Slam>
  void Record(double stamp_seconds, const Rigid2& true_pose, const Slam& slam) {
    truth_.push_back({stamp_seconds, true_pose});
    estimates_.push_back({slam.latest_node_index(), slam.latest_node_from_robot()});
  }

  template <typename Slam>
  std::vector<StampedPose> Estimate(const Slam& slam) const {
    const std::vector<Rigid2> nodes = slam.BestTrajectory();
    std::vector<StampedPose> estimate;
    for (std::size_t i = 0; i < truth_.size(); ++i) {
      estimate.push_back({truth_[i].stamp_seconds, nodes[estimates_[i].first] * estimates_[i].second});
    }
    return estimate;
  }

  template <typename Slam>
  AbsoluteResult Absolute(const Slam& slam) const { return EvaluateAbsolute(Estimate(slam), truth_, 1e-6); }

  // The estimate against the truth in the frame of the first pose, where both start at the
  // origin, without alignment: the error along each axis of that frame, as the robot
  // started out (for a corridor it drives along, x is its length and y its width).
  struct AxisErrors {
    double max_along_meters = 0.0;
    double max_across_meters = 0.0;
    double max_heading_degrees = 0.0;
  };
  template <typename Slam>
  AxisErrors FromStart(const Slam& slam) const {
    AxisErrors errors;
    const std::vector<StampedPose> estimate = Estimate(slam);
    if (estimate.empty()) return errors;
    const Rigid2 start_truth = truth_.front().pose.inverse(), start_estimate = estimate.front().pose.inverse();
    for (std::size_t i = 0; i < estimate.size(); ++i) {
      const Rigid2 t = start_truth * truth_[i].pose, e = start_estimate * estimate[i].pose;
      errors.max_along_meters = std::max(errors.max_along_meters, std::abs(e.x_meters - t.x_meters));
      errors.max_across_meters = std::max(errors.max_across_meters, std::abs(e.y_meters - t.y_meters));
      errors.max_heading_degrees = std::max(
          errors.max_heading_degrees, std::abs(RadiansToDegrees(NormalizeAngleRadians(e.theta_radians - t.theta_radians))));
    }
    return errors;
  }

 private:
  std::vector<StampedPose> truth_;
  std::vector<std::pair<int, Rigid2>> estimates_;
};

}  // namespace richmap::testing
