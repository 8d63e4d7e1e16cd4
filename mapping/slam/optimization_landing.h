#pragma once
// Where one of the graph's optimisations was taken in, by the ordinals of the scans its
// AddScan took (from 1; a resumed map counts on from its saved count). A live optimisation runs
// on a thread of its own and lands at the first scan after it is done, which depends on the
// machine. The live run's landings, given back to a replay of what it mapped
// (GraphSlam::SetLandingPlan), have the replay take each in at the same scan, so the replay is
// the live map to the bit without fixing in advance when they land.

namespace richmap {

struct OptimizationLanding {
  int started_at_scan = 0;  // the scan whose closure started it
  int landed_at_scan = 0;   // the scan it was taken in before; the same scan when it ran in place
  bool operator==(const OptimizationLanding&) const = default;
};

}  // namespace richmap
