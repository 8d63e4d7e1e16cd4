#include "mapping/grid/rich_layers.h"

#include <cmath>
#include <limits>
#include <random>

#include <catch2/catch.hpp>

namespace richmap {
namespace {

// Observations of one wall cell at 40 Hz: n at `before` C, then n at `after` C; returns the
// estimate after each of the later ones.
std::vector<float> Follow(const TemperatureLayerOptions& options, float before, float after, int n) {
  TemperatureGrid grid(0.05);
  const Eigen::Vector2i cell(3, 4);
  double t = 0.0;
  for (int i = 0; i < n; ++i, t += 0.025) REQUIRE(ObserveTemperature(options, cell, before, t, &grid).ok());
  std::vector<float> estimates;
  for (int i = 0; i < n; ++i, t += 0.025) {
    REQUIRE(ObserveTemperature(options, cell, after, t, &grid).ok());
    estimates.push_back(grid.Get(cell).celsius);
  }
  return estimates;
}

TEST_CASE("The default temperature layer follows a wall heating from 20 to 200 C within 10 observations",
          "[mapping][grid][rich]") {
  const TemperatureLayerOptions defaults;
  REQUIRE(defaults.Validate().ok());
  const auto estimates = Follow(defaults, 20.0f, 200.0f, 100);
  CHECK(estimates[9] == Approx(200.0f).margin(2.0f));
  // The thesis's running average with a clamp of 10 follows only slowly; last-8 exactly.
  TemperatureLayerOptions thesis;
  thesis.mode = TemperatureUpdate::kRunningAverage;
  CHECK(Follow(thesis, 20.0f, 200.0f, 100)[9] < 190.0f);
  TemperatureLayerOptions last;
  last.mode = TemperatureUpdate::kLastN;
  CHECK(Follow(last, 20.0f, 200.0f, 100)[7] == Approx(200.0f));
  // Without clamping (a huge clamp) the thesis's average barely moves.
  thesis.clamp_observations = 60000;
  CHECK(Follow(thesis, 20.0f, 200.0f, 100)[9] < 40.0f);
}

TEST_CASE("Each temperature mode averages sensor noise on a steady wall", "[mapping][grid][rich]") {
  for (TemperatureUpdate mode : {TemperatureUpdate::kRunningAverage, TemperatureUpdate::kLastN,
                                 TemperatureUpdate::kExponentialForgetting}) {
    TemperatureLayerOptions options;
    options.mode = mode;
    TemperatureGrid grid(0.05);
    std::mt19937 rng(1);
    std::normal_distribution<float> noise(0.0f, 0.5f);
    double error = 0.0;
    for (int i = 0; i < 400; ++i) {
      REQUIRE(ObserveTemperature(options, {0, 0}, 80.0f + noise(rng), i * 0.025, &grid).ok());
      if (i >= 100) error += std::abs(grid.Get({0, 0}).celsius - 80.0f);
    }
    CHECK(error / 300 < 0.35);  // one observation's noise is 0.4 C mean absolute
  }
}

TEST_CASE("Temperature layer: bad observations are refused, dirty tiles show, old snapshots stay",
          "[mapping][grid][rich]") {
  const TemperatureLayerOptions options;
  TemperatureGrid grid(0.05);
  CHECK_FALSE(ObserveTemperature(options, {1, 1}, std::numeric_limits<float>::quiet_NaN(), 0.0, &grid).ok());
  CHECK_FALSE(ObserveTemperature(options, {1, 1}, -400.0f, 0.0, &grid).ok());
  CHECK_FALSE(grid.Get({1, 1}).known());
  REQUIRE(ObserveTemperature(options, {1, 1}, 25.0f, 0.0, &grid).ok());
  const TemperatureGrid snapshot = grid;
  const void* before = grid.TileIdentity(0, 0);
  REQUIRE(ObserveTemperature(options, {1, 1}, 500.0f, 1.0, &grid).ok());
  CHECK(grid.TileIdentity(0, 0) != before);          // the write shows as a changed tile
  CHECK(grid.TileIdentity(5, 5) == nullptr);
  CHECK(snapshot.Get({1, 1}).celsius == 25.0f);      // the earlier snapshot is untouched
  CHECK(grid.Get({1, 1}).celsius > 25.0f);
  TemperatureLayerOptions bad;
  bad.min_weight = 0.0;
  CHECK_THAT(bad.Validate().message(), Catch::Contains("min_weight"));
}

TEST_CASE("Object layer: a removed bottle fades below one half within the clamp", "[mapping][grid][rich]") {
  const ObjectLayerOptions options;
  ObjectGrid grid(0.05);
  const Eigen::Vector2i cell(7, 7);
  for (int i = 0; i < 200; ++i) ObserveObject(options, cell, /*gas cylinder=*/1, &grid);
  CHECK(grid.Get(cell).probability() == Approx(1.0f));
  CHECK(grid.Get(cell).object_class == 1);
  const ObjectGrid snapshot = grid;
  int empty = 0;
  while (grid.Get(cell).probability() >= 0.5f) {
    ObserveObject(options, cell, 0, &grid);
    ++empty;
    REQUIRE(empty <= options.clamp_observations);
  }
  CHECK(empty == 7);  // 0.9^7 = 0.48: the documented bound for a clamp of 10
  CHECK(snapshot.Get(cell).probability() == Approx(1.0f));
}

}  // namespace
}  // namespace richmap
