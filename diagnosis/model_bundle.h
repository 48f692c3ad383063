#pragma once
// What a trained model directory holds: everything the online diagnoser needs, as
// `faultbench train` saves it —
// the feature set (kind, parameters, fingerprint), the ML tier's classifiers, and the
// knowledge tier's ontology files (the Jackal ontology, the expert rules, the SWRL rules
// generated from the J48 tree), with a manifest.json listing them.
//
// MODELDIR/
//   manifest.json      format version, feature set name + fingerprint + parameters, class
//                      names, the chosen ML model, the files below with their SHA-256
//   models/ALGO.model  one per trained algorithm (ml::Classifier::save)
//   ontology/*.ttl     jackal.ttl, expert_rules.ttl, tree_rules.ttl (loaded in that order)

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "diagnosis/features.h"
#include "diagnosis/parsed_ontology.h"
#include "ml/classifier.h"

namespace faultbench::diagnosis {

struct ModelBundle {
  FeatureSetKind feature_set = FeatureSetKind::kExtended;
  FeatureParams feature_params;
  std::string fingerprint;               // feature_fingerprint(feature_set, feature_params)
  std::vector<std::string> class_names;  // the classifiers' class values, in order
  std::string chosen_algorithm = "j48";  // the ML tier's model online (a key of classifiers)
  std::map<std::string, std::unique_ptr<ml::Classifier>> classifiers;  // by algorithm name
  std::vector<std::string> ontology_files;  // absolute paths, in load order
  // ontology_files parsed once for every diagnoser built from this bundle.
  std::shared_ptr<ParsedOntology> parsed_ontology = std::make_shared<ParsedOntology>();
};

}  // namespace faultbench::diagnosis
