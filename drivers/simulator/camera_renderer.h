#pragma once
// CameraRenderer: draws what a camera on the robot sees of the scene — which surface each
// pixel shows and how far away — then shades it as a visible image or a thermal image.
// Walls and objects are vertical, so each pixel's ray is split into its azimuth (cast in
// 2-D once per quarter-pixel-wide azimuth bin) and its slope (which gives the height at
// which it meets a surface): far cheaper than a 3-D ray per pixel, and within a millimetre.

#include <cstdint>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "drivers/simulator/scene.h"
#include "mapping/calibration/camera_model.h"
#include "mapping/common/rigid3.h"

namespace richmap::sim {

// Per-pixel result of tracing: a surface code and its horizontal distance.
struct SurfaceBuffer {
  static constexpr std::int32_t kNothing = -3;
  static constexpr std::int32_t kCeiling = -2;
  static constexpr std::int32_t kFloor = -1;
  static constexpr std::int32_t kObjectBase = 1 << 20;  // objects: kObjectBase + index

  int width = 0;
  int height = 0;
  std::vector<std::int32_t> surface;      // >= 0 and < kObjectBase: wall index
  std::vector<float> distance_meters;     // horizontal distance to the surface
  std::vector<float> facing;              // |cos| between the ray and the surface normal
  std::vector<float> height_fraction;     // where on a wall/object the pixel is (0 floor, 1 top)
  std::vector<std::uint8_t> through_glass;

  std::int32_t At(int column, int row) const { return surface[static_cast<std::size_t>(row) * width + column]; }
  static bool IsWall(std::int32_t code) { return code >= 0 && code < kObjectBase; }
  static bool IsObject(std::int32_t code) { return code >= kObjectBase; }
};

class CameraRenderer {
 public:
  CameraRenderer(const CameraIntrinsics& intrinsics, const Mounting& robot_from_camera);

  // glass_opaque: true for a thermal camera (glass is opaque in LWIR), false for visible.
  void Trace(const World& world, const SceneGeometry& geometry, const Rigid2& map_from_robot,
             bool glass_opaque, SurfaceBuffer* out);

  cv::Mat ShadeVisible(const World& world, const SurfaceBuffer& buffer, const Rigid2& map_from_robot) const;
  // Temperatures in C (CV_32F); rng adds Gaussian noise of noise_stddev_celsius (nullptr: none).
  cv::Mat ShadeThermal(const World& world, const SceneState& state, const SurfaceBuffer& buffer,
                       double noise_stddev_celsius, std::mt19937_64* rng) const;

  const CameraModel& model() const { return model_; }
  // map-frame point -> pixel, through the same model the renderer inverts.
  std::optional<Eigen::Vector2d> ProjectMapPoint(const Rigid2& map_from_robot,
                                                 const Eigen::Vector3d& point_in_map) const;

 private:
  CameraModel model_;
  Mounting mounting_;
  Eigen::Isometry3d camera_from_robot_;  // to the optical frame
  // Per pixel, the ray in the robot frame: unit azimuth direction and dz per metre of
  // horizontal travel.
  std::vector<float> cos_azimuth_, sin_azimuth_, slope_;
  std::vector<std::uint16_t> bin_of_pixel_;
  std::vector<double> bin_azimuth_radians_;
  struct BinSurface {
    float distance_meters;
    float top_meters;
    float facing;  // |cos| between the bin's ray and the surface normal
    std::int32_t code;
    bool transparent = false;  // glass, for a camera that sees through it
  };
  std::vector<std::vector<BinSurface>> bin_surfaces_;  // scratch, reused across frames
};

}  // namespace richmap::sim
