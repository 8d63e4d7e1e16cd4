#include "mapping/grid/rich_layers.h"

#include <algorithm>
#include <cmath>

namespace richmap {

Status TemperatureLayerOptions::Validate() const {
  if (clamp_observations < 1 || clamp_observations > 60000) {
    return Status::Error("temperature.clamp_observations: must be 1..60000");
  }
  if (last_n < 1 || last_n > TemperatureCell::kMaxLastN) return Status::Error("temperature.last_n: must be 1..8");
  if (!(time_constant_seconds > 0.0)) return Status::Error("temperature.time_constant_seconds: must be > 0");
  if (!(min_weight > 0.0 && min_weight <= 1.0)) return Status::Error("temperature.min_weight: must be in (0, 1]");
  return Status::Ok();
}

Status ObserveTemperature(const TemperatureLayerOptions& options, const Eigen::Vector2i& cell, float celsius,
                          double stamp_seconds, TemperatureGrid* grid) {
  if (!std::isfinite(celsius) || celsius < -273.15f || celsius > 5000.0f) {
    return Status::Error("temperature observation " + std::to_string(celsius) + " C is not plausible");
  }
  TemperatureCell& c = grid->Mutable(cell);
  switch (options.mode) {
    case TemperatureUpdate::kRunningAverage: {
      const int n = std::min<int>(c.count + 1, options.clamp_observations);
      c.celsius = c.count == 0 ? celsius : c.celsius + (celsius - c.celsius) / n;
      c.count = static_cast<std::uint16_t>(n);
      break;
    }
    case TemperatureUpdate::kLastN: {
      c.recent[c.ring_head] = celsius;
      c.ring_head = static_cast<std::uint8_t>((c.ring_head + 1) % options.last_n);
      c.count = static_cast<std::uint16_t>(std::min<int>(c.count + 1, options.last_n));
      float sum = 0.0f;
      for (int i = 0; i < c.count; ++i) sum += c.recent[i];
      c.celsius = sum / c.count;
      break;
    }
    case TemperatureUpdate::kExponentialForgetting: {
      if (c.count == 0) {
        c.celsius = celsius;
      } else {
        const double dt = std::max(0.0, stamp_seconds - c.last_stamp_seconds);
        const double weight = std::max(options.min_weight, 1.0 - std::exp(-dt / options.time_constant_seconds));
        c.celsius += static_cast<float>(weight) * (celsius - c.celsius);
      }
      c.count = static_cast<std::uint16_t>(std::min<int>(c.count + 1, 60000));
      break;
    }
  }
  c.last_stamp_seconds = stamp_seconds;
  return Status::Ok();
}

Status ObjectLayerOptions::Validate() const {
  if (clamp_observations < 1 || clamp_observations > 60000) return Status::Error("objects.clamp_observations: must be 1..60000");
  if (surface_cells < 0 || surface_cells > 20) return Status::Error("objects.surface_cells: must be 0..20");
  return Status::Ok();
}

void ObserveObject(const ObjectLayerOptions& options, const Eigen::Vector2i& cell, std::uint8_t object_class,
                   ObjectGrid* grid) {
  ObjectCell& c = grid->Mutable(cell);
  const float clamp = static_cast<float>(options.clamp_observations);
  if (c.observations > clamp - 1.0f) {
    // Clamp: scale the history down so it weighs as clamp - 1 observations against the new one.
    const float scale = (clamp - 1.0f) / c.observations;
    c.hits *= scale;
    c.observations *= scale;
  }
  c.observations += 1.0f;
  if (object_class != 0) {
    c.hits += 1.0f;
    c.object_class = object_class;
  } else if (c.hits < 0.5f) {
    c.object_class = 0;
  }
}

}  // namespace richmap
