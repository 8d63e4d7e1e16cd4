#pragma once
// The odometry motion model of GMapping (Grisetti et al. 2007): the robot-frame increment
// (dx, dy, dtheta) reported by odometry is perturbed with zero-mean Gaussian noise whose
// standard deviation grows with the motion — srr (translation from translation), srt
// (translation from rotation), str (rotation from translation), stt (rotation from rotation).

#include <random>

#include "mapping/common/rigid2.h"
#include "mapping/common/status.h"

namespace richmap {

struct MotionModelOptions {
  double srr = 0.1;  // m of translation noise per m travelled
  double srt = 0.2;  // rad of rotation noise per m travelled
  double str = 0.1;  // m of translation noise per rad turned
  double stt = 0.2;  // rad of rotation noise per rad turned
  Status Validate() const;
};

class MotionModel {
 public:
  explicit MotionModel(const MotionModelOptions& options) : options_(options) {}

  // A pose drawn from p(x_t | x_{t-1}, u) with u the robot-frame increment.
  Rigid2 Sample(const Rigid2& previous, const Rigid2& increment, std::mt19937_64& rng) const;

  // log p(x | x_{t-1}, u) up to a constant, for the improved proposal.
  double LogLikelihood(const Rigid2& previous, const Rigid2& increment, const Rigid2& pose) const;

  // Standard deviations (x, y, theta) of the noise on this increment.
  Eigen::Vector3d Sigmas(const Rigid2& increment) const;

 private:
  MotionModelOptions options_;
};

}  // namespace richmap
