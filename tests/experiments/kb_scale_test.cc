#include "experiments/kb_scale.h"

#include <gtest/gtest.h>

#include <string>

#include "base/error.h"

namespace faultbench::experiments {
namespace {

KbScaleOptions small(double mb) {
  KbScaleOptions options;
  options.sizes_mb = {mb};
  options.ontology_path = std::string(FAULTBENCH_SOURCE_DIR) + "/kb/ontologies/jackal.ttl";
  options.timed_samples = 5;
  return options;
}

TEST(KbScale, ReachesTheRequestedTurtleSize) {
  const auto rows = run_kb_scale(small(0.343));
  ASSERT_EQ(rows.size(), 1u);
  const KbScaleRow& row = rows.front();
  // The size is reached by extrapolating from a first batch: within 2 % of the target.
  EXPECT_NEAR(row.ontology_mb, 0.343, 0.343 * 0.02);
  // The Jackal ontology takes most of 0.343 MB; the rest holds about a hundred samples.
  EXPECT_GE(row.samples, 50u);
  // Turtle repeats each sample's IRI and property names; CSV holds only the numbers.
  EXPECT_GT(row.ontology_mb / row.raw_mb, 3.0);
  EXPECT_GT(row.triples, row.samples * 15);
  EXPECT_GT(row.inferred, 0u);
  EXPECT_GT(row.materialise_seconds, 0.0);
  EXPECT_GT(row.incremental_sample_seconds, 0.0);
  // Small stores pay for the heads arrays of every term, so the figure grows with the Jackal
  // ontology's vocabulary (60.07 since its envelope sides and tilt features); the 40-byte bound
  // is for big ones (kb.Store.IndexesTelemetryInAtMostFortyBytesATriple). A per-triple
  // regression would add tens of bytes.
  EXPECT_LE(row.index_bytes_per_triple, 64.0);
}

TEST(KbScale, GrowsWithTheTarget) {
  auto options = small(0.2);
  options.sizes_mb = {0.2, 0.8};
  const auto rows = run_kb_scale(options);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_NEAR(rows[0].ontology_mb, 0.2, 0.2 * 0.02);
  EXPECT_NEAR(rows[1].ontology_mb, 0.8, 0.8 * 0.02);
  // The ontology alone is about 0.13 MB, so 4x the size takes many more than 4x the rows.
  EXPECT_GT(rows[1].samples, 4 * rows[0].samples);
  EXPECT_GT(rows[1].raw_mb, 4 * rows[0].raw_mb);
}

TEST(KbScale, SameSeedSameData) {
  const auto a = run_kb_scale(small(0.1));
  const auto b = run_kb_scale(small(0.1));
  EXPECT_EQ(a.front().samples, b.front().samples);
  EXPECT_EQ(a.front().triples, b.front().triples);
  EXPECT_EQ(a.front().inferred, b.front().inferred);
  EXPECT_DOUBLE_EQ(a.front().ontology_mb, b.front().ontology_mb);
}

TEST(KbScale, RejectsSizesThatAreNotPositive) {
  auto options = small(0.1);
  options.sizes_mb = {0.1, -4.0};
  EXPECT_THROW(run_kb_scale(options), base::InputError);
}

TEST(KbScale, NamesAMissingOntology) {
  auto options = small(0.1);
  options.ontology_path = "/nonexistent/jackal.ttl";
  try {
    run_kb_scale(options);
    FAIL() << "no error";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/jackal.ttl"), std::string::npos);
  }
}

}  // namespace
}  // namespace faultbench::experiments
