#pragma once
// The knowledge tier at scale, as the reference experiment's Section 4 tested Pellet: the Jackal
// ontology populated with telemetry samples until its Turtle text reaches a given size, then
// materialised in full, then one more sample added incrementally.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace faultbench::experiments {

// What `faultbench kb scale` measures.
struct KbScaleOptions {
  std::vector<double> sizes_mb = {0.343, 4.0, 40.0, 400.0};  // Turtle sizes to reach, in MB
  std::string ontology_path;                                 // the Jackal ontology (Turtle)
  std::uint64_t seed = 1;                                    // the synthetic telemetry's
  std::size_t timed_samples = 25;  // incremental additions timed per size (the median is kept)
};

// One size's figures. MB are 10^6 bytes, as the reference's.
struct KbScaleRow {
  double target_mb = 0.0;
  double ontology_mb = 0.0;  // the populated ontology written as Turtle
  double raw_mb = 0.0;       // the same samples as rosbag-style CSV rows
  std::size_t samples = 0;   // telemetry rows populated (cmd_drive, feedback, odometry/filtered
                             // and move_base/status observations, one row per 0.1 s)
  std::size_t triples = 0;   // asserted and live triples before reasoning
  std::size_t inferred = 0;  // triples the full materialisation added
  double materialise_seconds = 0.0;
  double incremental_sample_seconds = 0.0;  // median time to add one sample and reason on it
  double index_bytes_per_triple = 0.0;      // the store's index bytes over all its triples
};

// Runs every size in `options.sizes_mb` in order, calling `on_row` as each finishes. Throws
// base::InputError when the ontology cannot be read or a size is not positive.
std::vector<KbScaleRow> run_kb_scale(const KbScaleOptions& options,
                                     const std::function<void(const KbScaleRow&)>& on_row = {});

}  // namespace faultbench::experiments
