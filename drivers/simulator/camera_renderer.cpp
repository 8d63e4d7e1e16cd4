#include "drivers/simulator/camera_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace richmap::sim {
namespace {

constexpr double kMaxDistanceMeters = 100.0;

}  // namespace

CameraRenderer::CameraRenderer(const CameraIntrinsics& intrinsics, const Mounting& robot_from_camera)
    : model_(intrinsics), mounting_(robot_from_camera) {
  Eigen::Isometry3d robot_from_optical = robot_from_camera.RobotFromSensor();
  robot_from_optical.linear() = robot_from_optical.linear() * OpticalFromBody().transpose();
  camera_from_robot_ = robot_from_optical.inverse();

  const int w = intrinsics.width, h = intrinsics.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  cos_azimuth_.resize(n);
  sin_azimuth_.resize(n);
  slope_.resize(n);
  bin_of_pixel_.resize(n);
  std::vector<double> azimuth(n);
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const Eigen::Vector2d xy = model_.Unproject(Eigen::Vector2d(c, r));
      const Eigen::Vector3d ray = robot_from_optical.linear() * Eigen::Vector3d(xy.x(), xy.y(), 1.0);
      const double horizontal = std::max(std::hypot(ray.x(), ray.y()), 1e-9);
      const std::size_t i = static_cast<std::size_t>(r) * w + c;
      azimuth[i] = std::atan2(ray.y(), ray.x());
      cos_azimuth_[i] = static_cast<float>(ray.x() / horizontal);
      sin_azimuth_[i] = static_cast<float>(ray.y() / horizontal);
      slope_[i] = static_cast<float>(ray.z() / horizontal);
      lo = std::min(lo, azimuth[i]);
      hi = std::max(hi, azimuth[i]);
    }
  }
  // Four bins per image column keep the per-bin hit lists faithful at wall corners.
  const int bins = std::clamp(4 * w, 16, 65535);
  bin_azimuth_radians_.resize(bins);
  for (int b = 0; b < bins; ++b) bin_azimuth_radians_[b] = lo + (hi - lo) * (b + 0.5) / bins;
  for (std::size_t i = 0; i < n; ++i) {
    const int b = static_cast<int>((azimuth[i] - lo) / std::max(hi - lo, 1e-12) * bins);
    bin_of_pixel_[i] = static_cast<std::uint16_t>(std::clamp(b, 0, bins - 1));
  }
  bin_surfaces_.resize(bins);
}

void CameraRenderer::Trace(const World& world, const SceneGeometry& geometry,
                           const Rigid2& map_from_robot, bool glass_opaque, SurfaceBuffer* out) {
  const int w = model_.intrinsics().width, h = model_.intrinsics().height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  out->width = w;
  out->height = h;
  out->surface.resize(n);
  out->distance_meters.resize(n);
  out->facing.resize(n);
  out->height_fraction.resize(n);
  out->through_glass.resize(n);

  const Eigen::Vector2d origin =
      map_from_robot * Eigen::Vector2d(mounting_.x_meters, mounting_.y_meters);
  const double cz = mounting_.z_meters;
  const double ceiling = world.ceiling_height_meters;
  // Per bin: the surfaces its ray crosses, reduced to what the per-pixel loop needs.
  std::vector<RayHit> hits;
  for (std::size_t b = 0; b < bin_surfaces_.size(); ++b) {
    const double a = map_from_robot.theta_radians + bin_azimuth_radians_[b];
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    geometry.CastAll(origin, dir, kMaxDistanceMeters, &hits);
    auto& surfaces = bin_surfaces_[b];
    surfaces.clear();
    for (const RayHit& hit : hits) {
      BinSurface s;
      s.distance_meters = static_cast<float>(hit.distance_meters);
      s.facing = static_cast<float>(std::abs(hit.normal.dot(dir)));
      if (hit.object >= 0) {
        s.top_meters = static_cast<float>(world.objects[hit.object].height_meters);
        s.code = SurfaceBuffer::kObjectBase + hit.object;
      } else {
        s.top_meters = static_cast<float>(world.walls[hit.wall].height_meters);
        s.code = hit.wall;
        s.transparent = world.walls[hit.wall].material == Material::kGlass && !glass_opaque;
      }
      surfaces.push_back(s);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const float slope = slope_[i];
    const float floor_d = slope < 0.0f ? static_cast<float>(cz) / -slope : std::numeric_limits<float>::infinity();
    const float ceiling_d =
        slope > 0.0f ? static_cast<float>(ceiling - cz) / slope : std::numeric_limits<float>::infinity();
    const float plane_d = std::min(floor_d, ceiling_d);
    std::int32_t code = SurfaceBuffer::kNothing;
    float distance = plane_d, facing = 1.0f, fraction = 0.0f;
    std::uint8_t through_glass = 0;
    // The bin's distance stands for the pixel's: bins are a quarter pixel wide, so the
    // error is about a millimetre at 10 m, and the per-pixel work stays a few multiplies.
    for (const BinSurface& s : bin_surfaces_[bin_of_pixel_[i]]) {
      if (s.distance_meters >= plane_d) break;
      const float z = static_cast<float>(cz) + slope * s.distance_meters;
      if (z < 0.0f || z > s.top_meters) continue;
      if (s.transparent) {
        through_glass = 1;
        continue;
      }
      code = s.code;
      distance = s.distance_meters;
      facing = s.facing;
      fraction = z / s.top_meters;
      break;
    }
    if (code == SurfaceBuffer::kNothing && std::isfinite(plane_d)) {
      code = floor_d < ceiling_d ? SurfaceBuffer::kFloor : SurfaceBuffer::kCeiling;
    }
    out->surface[i] = code;
    out->distance_meters[i] = std::isfinite(distance) ? distance : 0.0f;
    out->facing[i] = facing;
    out->height_fraction[i] = fraction;
    out->through_glass[i] = through_glass;
  }
}

cv::Mat CameraRenderer::ShadeVisible(const World& world, const SurfaceBuffer& buffer,
                                     const Rigid2& map_from_robot) const {
  cv::Mat image(buffer.height, buffer.width, CV_8UC3);
  const Eigen::Vector2d origin =
      map_from_robot * Eigen::Vector2d(mounting_.x_meters, mounting_.y_meters);
  const double c = std::cos(map_from_robot.theta_radians), s = std::sin(map_from_robot.theta_radians);
  const Rgb glass_tint = {170, 205, 215};
  for (int r = 0; r < buffer.height; ++r) {
    auto* row = image.ptr<cv::Vec3b>(r);
    for (int col = 0; col < buffer.width; ++col) {
      const std::size_t i = static_cast<std::size_t>(r) * buffer.width + col;
      const std::int32_t code = buffer.surface[i];
      const double d = buffer.distance_meters[i];
      Rgb base = {0, 0, 0};
      double shade = 1.0;
      if (SurfaceBuffer::IsWall(code)) {
        base = world.walls[code].colour;
        shade = 0.35 + 0.65 * buffer.facing[i];
      } else if (SurfaceBuffer::IsObject(code)) {
        const WorldObject& o = world.objects[code - SurfaceBuffer::kObjectBase];
        base = o.colour;
        shade = 0.25 + 0.75 * buffer.facing[i];
        // A dark valve cap on cylinders, a black hose band on extinguishers: the cues a
        // detector keys on in real images.
        const double f = buffer.height_fraction[i];
        if (o.kind == ObjectKind::kGasCylinder && f > 0.88) shade *= 0.35;
        if (o.kind == ObjectKind::kFireExtinguisher && f > 0.78 && f < 0.86) shade *= 0.15;
      } else if (code == SurfaceBuffer::kFloor) {
        const Eigen::Vector2d dir(c * cos_azimuth_[i] - s * sin_azimuth_[i],
                                  s * cos_azimuth_[i] + c * sin_azimuth_[i]);
        const Eigen::Vector2d p = origin + d * dir;
        base = world.floor_colour;
        shade = ((static_cast<long>(std::floor(p.x())) + static_cast<long>(std::floor(p.y()))) & 1) ? 1.0 : 0.85;
      } else if (code == SurfaceBuffer::kCeiling) {
        base = world.ceiling_colour;
      }
      shade /= 1.0 + 0.03 * d;  // dimmer with distance, as under ceiling lights
      double rgb[3] = {base[0] * shade, base[1] * shade, base[2] * shade};
      if (buffer.through_glass[i]) {
        for (int k = 0; k < 3; ++k) rgb[k] = 0.7 * rgb[k] + 0.3 * glass_tint[k];
      }
      row[col] = cv::Vec3b(static_cast<std::uint8_t>(std::min(255.0, rgb[2])),
                           static_cast<std::uint8_t>(std::min(255.0, rgb[1])),
                           static_cast<std::uint8_t>(std::min(255.0, rgb[0])));
    }
  }
  return image;
}

cv::Mat CameraRenderer::ShadeThermal(const World& world, const SceneState& state,
                                     const SurfaceBuffer& buffer, double noise_stddev_celsius,
                                     std::mt19937_64* rng) const {
  cv::Mat image(buffer.height, buffer.width, CV_32F);
  std::normal_distribution<float> noise(0.0f, static_cast<float>(noise_stddev_celsius));
  const bool noisy = rng != nullptr && noise_stddev_celsius > 0.0;
  for (int r = 0; r < buffer.height; ++r) {
    auto* row = image.ptr<float>(r);
    for (int col = 0; col < buffer.width; ++col) {
      const std::int32_t code = buffer.surface[static_cast<std::size_t>(r) * buffer.width + col];
      double t = world.ambient_temperature_celsius;
      if (SurfaceBuffer::IsWall(code)) {
        t = state.wall_temperature_celsius[code];
      } else if (SurfaceBuffer::IsObject(code)) {
        t = world.objects[code - SurfaceBuffer::kObjectBase].temperature_celsius;
      }
      row[col] = static_cast<float>(t) + (noisy ? noise(*rng) : 0.0f);
    }
  }
  return image;
}

std::optional<Eigen::Vector2d> CameraRenderer::ProjectMapPoint(const Rigid2& map_from_robot,
                                                               const Eigen::Vector3d& point_in_map) const {
  const Eigen::Vector2d in_robot_xy = map_from_robot.inverse() * point_in_map.head<2>();
  const Eigen::Vector3d in_robot(in_robot_xy.x(), in_robot_xy.y(), point_in_map.z());
  return model_.ProjectInside(camera_from_robot_ * in_robot);
}

}  // namespace richmap::sim
