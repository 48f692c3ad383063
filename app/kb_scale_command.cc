#include "app/kb_scale_command.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/data_files.h"
#include "app/number_options.h"
#include "experiments/kb_scale.h"

namespace faultbench::app {

namespace {

struct ScaleArguments {
  experiments::KbScaleOptions options;
  bool json = false;
};

void print_header() {
  std::printf("%10s %10s %8s %10s %10s %14s %16s %10s\n", "target_MB", "onto_MB", "raw_MB", "ratio",
              "triples", "materialise_s", "incremental_s", "B/triple");
}

void print_row(const experiments::KbScaleRow& row) {
  std::printf("%10.3f %10.3f %8.3f %9.1fx %10zu %14.4f %16.6f %10.1f\n", row.target_mb,
              row.ontology_mb, row.raw_mb, row.ontology_mb / row.raw_mb, row.triples,
              row.materialise_seconds, row.incremental_sample_seconds, row.index_bytes_per_triple);
  std::fflush(stdout);
}

nlohmann::json to_json(const experiments::KbScaleRow& row) {
  return {{"target_mb", row.target_mb},
          {"ontology_mb", row.ontology_mb},
          {"raw_mb", row.raw_mb},
          {"samples", row.samples},
          {"triples", row.triples},
          {"inferred", row.inferred},
          {"materialise_seconds", row.materialise_seconds},
          {"incremental_sample_seconds", row.incremental_sample_seconds},
          {"index_bytes_per_triple", row.index_bytes_per_triple}};
}

int run_scale(const ScaleArguments& args) {
  if (!args.json) print_header();
  // Progress goes to stderr under --json, so stdout stays one JSON document.
  const auto rows =
      experiments::run_kb_scale(args.options, [&args](const experiments::KbScaleRow& row) {
        if (args.json) {
          std::fprintf(stderr, "kb scale: %.3f MB done (%.4f s to materialise)\n", row.ontology_mb,
                       row.materialise_seconds);
        } else {
          print_row(row);
        }
      });
  if (args.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& row : rows) out.push_back(to_json(row));
    std::cout << out.dump(2) << '\n';
  }
  return 0;
}

}  // namespace

Command add_kb_scale_command(CLI::App& kb) {
  auto args = std::make_shared<ScaleArguments>();
  args->options.ontology_path = data_dir() + "/kb/ontologies/jackal.ttl";
  CLI::App* scale = kb.add_subcommand(
      "scale", "Populate the Jackal ontology with telemetry to each size; time reasoning on it");
  scale->add_option("--sizes", args->options.sizes_mb, "Turtle sizes to reach, in MB")
      ->delimiter(',')
      ->capture_default_str();
  scale->add_option("--ontology", args->options.ontology_path, "The ontology to populate (Turtle)")
      ->capture_default_str();
  scale->add_option("--seed", args->options.seed, "Seed of the synthetic telemetry")
      ->capture_default_str()
      ->check(seed_number());
  scale
      ->add_option("--timed-samples", args->options.timed_samples,
                   "Incremental additions timed per size (the median is reported)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  scale->add_flag("--json", args->json, "Print the rows as JSON");
  return {scale, [args] { return run_scale(*args); }};
}

}  // namespace faultbench::app
