#pragma once
// Nominal envelopes: the range each feature took over the Normal rows of the training data, and
// the SWRL rules that make a tick outside that range an expert symptom of the fault modes the
// Jackal ontology says show in the feature (jackal:shows_in_feature). The knowledge tier then
// confirms a fault only when a learned suggestion (the ML tier's class, or the tree's) meets a
// symptom of it: a feature doing what no fault-free training run did (docs/diagnosis.md).

#include <string>
#include <vector>

#include "diagnosis/features.h"
#include "kb/store.h"
#include "kb/swrl.h"
#include "ml/dataset.h"
#include "ml/j48.h"

namespace faultbench::diagnosis {

struct NominalEnvelope {
  std::string feature;  // a feature name (diagnosis/features.h)
  double low = 0.0;     // the smallest value on a Normal training row
  double high = 0.0;    // the largest
};

// The envelope of every numeric attribute of `train` that has a finite value on some row of
// class diagnosis::kNormal, in attribute order, widened on each side by `margin` times its width
// (high - low): the largest of a finite sample is exceeded, sooner or later, by the same
// fault-free process. Missing and infinite values are skipped. Throws base::InputError when the
// class has no Normal value, no row is Normal, or the margin is negative or not finite.
std::vector<NominalEnvelope> nominal_envelopes(const ml::Dataset& train, double margin = 0.0);

// The side of its envelope a fault drives a feature to.
enum class SymptomSide { kEither, kAbove, kBelow };

// A fault mode of the ontology, a feature it shows in and on which side.
struct FeatureSymptom {
  std::string fault_mode;  // the fault mode's IRI
  std::string feature;     // the feature name
  SymptomSide side = SymptomSide::kEither;
};

// Every (fault mode, feature) of `graph` in `store`, sorted: jackal:shows_in_feature (either
// side), jackal:shows_above_in_feature and jackal:shows_below_in_feature.
std::vector<FeatureSymptom> feature_symptoms(kb::Store& store, kb::Graph graph);

// The individual standing for the envelope of `feature` in the ontology: jackal:envelope_<feature>.
std::string envelope_iri(const std::string& feature);

// A rule per side of each feature that has an envelope and is the symptom of some fault mode on
// that side (or on either): a tick's value above the envelope's high (below its low) puts the
// tick above (below) the envelope (jackal:above_envelope(?t, envelope_<feature>), a
// sub-property of jackal:outside_envelope). Labels read `envelope_<feature>_above` and
// `..._below`. The expert rules envelope_symptom, envelope_symptom_above and _below
// (kb/ontologies/expert_rules.ttl) make two ticks running outside an envelope a symptom of the
// fault modes it suggests on that side.
std::vector<kb::SwrlRule> envelope_rules(kb::Store& store,
                                         const std::vector<NominalEnvelope>& envelopes,
                                         const std::vector<FeatureSymptom>& symptoms);

// The envelopes of those features as individuals of jackal:NominalEnvelope in `graph`: their
// feature (jackal:of_feature), range (jackal:has_low, jackal:has_high) and the fault modes whose
// symptom they are (jackal:envelope_suggests_fault on either side,
// jackal:envelope_above_suggests_fault, jackal:envelope_below_suggests_fault).
void add_envelope_individuals(kb::Store& store, kb::Graph graph,
                              const std::vector<NominalEnvelope>& envelopes,
                              const std::vector<FeatureSymptom>& symptoms);

// The individuals and rules as Turtle (envelope_rules.ttl of a model directory), the symptoms
// read from the ontology file `jackal_ontology` (kb/ontologies/jackal.ttl). Throws
// base::InputError when it cannot be read or names no symptom of any enveloped feature.
std::string envelope_rules_turtle(const std::vector<NominalEnvelope>& envelopes,
                                  const std::string& jackal_ontology);

// The ontology files of an online model, in load order: jackal.ttl, jackal_features.ttl and
// expert_rules.ttl from `shipped_dir` (kb/ontologies), then the rules learnt from the training
// rows `train`, written into `out_dir`: tree_rules.ttl (the J48 tree) and envelope_rules.ttl
// (their nominal envelopes, widened by `envelope_margin`). Throws base::InputError when a file
// cannot be read or written.
std::vector<std::string> write_learned_ontology(const ml::J48& tree, const ml::Dataset& train,
                                                FeatureSetKind kind, const std::string& shipped_dir,
                                                const std::string& out_dir,
                                                double envelope_margin = 0.0);

}  // namespace faultbench::diagnosis
