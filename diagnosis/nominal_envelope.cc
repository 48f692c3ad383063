#include "diagnosis/nominal_envelope.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <tuple>

#include "base/error.h"
#include "base/file_bytes.h"
#include "diagnosis/diagnosis_event.h"
#include "diagnosis/fault_rules.h"
#include "kb/rdf_io.h"
#include "kb/tree_rules.h"

namespace faultbench::diagnosis {

namespace {

std::string jackal(const char* local) { return std::string(kJackalNs).append(local); }

}  // namespace

std::vector<NominalEnvelope> nominal_envelopes(const ml::Dataset& train, double margin) {
  if (!(margin >= 0.0) || !std::isfinite(margin))
    throw base::InputError("nominal envelopes: the margin must be a number >= 0");
  const auto normal = train.class_attribute().index_of(kNormal);
  if (!normal) throw base::InputError("nominal envelopes: the class has no Normal value");
  std::vector<NominalEnvelope> out;
  bool any_normal = false;
  for (std::size_t a = 0; a < train.num_attributes(); ++a) {
    if (a == train.class_index || !train.attributes[a].is_numeric()) continue;
    double low = std::numeric_limits<double>::infinity();
    double high = -low;
    for (std::size_t r = 0; r < train.num_rows(); ++r) {
      if (train.class_of(r) != static_cast<int>(*normal)) continue;
      any_normal = true;
      const double v = train.rows[r][a];
      if (!std::isfinite(v)) continue;
      low = std::min(low, v);
      high = std::max(high, v);
    }
    const double widen = margin * (high - low);
    if (low <= high) out.push_back({train.attributes[a].name, low - widen, high + widen});
  }
  if (!any_normal) throw base::InputError("nominal envelopes: no training row is Normal");
  return out;
}

std::vector<FeatureSymptom> feature_symptoms(kb::Store& store, kb::Graph graph) {
  std::vector<FeatureSymptom> out;
  for (const auto& [property, side] : {std::pair{"shows_in_feature", SymptomSide::kEither},
                                       std::pair{"shows_above_in_feature", SymptomSide::kAbove},
                                       std::pair{"shows_below_in_feature", SymptomSide::kBelow}}) {
    const kb::TermId shows = store.intern(kb::Term::iri(jackal(property)));
    for (const kb::Triple& t : store.match(graph, {kb::kAnyTerm, shows, kb::kAnyTerm})) {
      const kb::Term& mode = store.dictionary().term(t.s);
      const kb::Term& feature = store.dictionary().term(t.o);
      if (mode.is_literal() || !feature.is_literal()) continue;
      out.push_back({mode.value, feature.value, side});
    }
  }
  std::sort(out.begin(), out.end(), [](const FeatureSymptom& a, const FeatureSymptom& b) {
    return std::tie(a.feature, a.fault_mode, a.side) < std::tie(b.feature, b.fault_mode, b.side);
  });
  return out;
}

namespace {

// Whether some fault mode shows in the feature on this side of its envelope (or on either).
bool shows_on_side(const std::vector<FeatureSymptom>& symptoms, const std::string& feature,
                   SymptomSide side) {
  return std::any_of(symptoms.begin(), symptoms.end(), [&](const FeatureSymptom& s) {
    return s.feature == feature && (s.side == side || s.side == SymptomSide::kEither);
  });
}

}  // namespace

std::string envelope_iri(const std::string& feature) {
  return jackal("envelope_").append(kb::iri_safe_name(feature));
}

std::vector<std::string> enveloped_symptom_features(const std::vector<NominalEnvelope>& envelopes,
                                                    const std::vector<FeatureSymptom>& symptoms) {
  std::vector<std::string> out;
  for (const FeatureSymptom& s : symptoms) {
    const bool enveloped =
        std::any_of(envelopes.begin(), envelopes.end(),
                    [&s](const NominalEnvelope& n) { return n.feature == s.feature; });
    if (enveloped && (out.empty() || out.back() != s.feature)) out.push_back(s.feature);
  }
  return out;  // sorted and unique: `symptoms` is sorted by feature
}

std::vector<kb::SwrlRule> envelope_rules(kb::Store& store,
                                         const std::vector<NominalEnvelope>& envelopes,
                                         const std::vector<FeatureSymptom>& symptoms) {
  const kb::TermId above_of = store.intern(kb::Term::iri(jackal("above_envelope")));
  const kb::TermId below_of = store.intern(kb::Term::iri(jackal("below_envelope")));
  std::vector<kb::SwrlRule> rules;
  for (const std::string& feature : enveloped_symptom_features(envelopes, symptoms)) {
    const NominalEnvelope& e =
        *std::find_if(envelopes.begin(), envelopes.end(),
                      [&feature](const NominalEnvelope& n) { return n.feature == feature; });
    const kb::TermId property = store.intern(kb::Term::iri(feature_property_iri(feature)));
    const kb::TermId envelope = store.intern(kb::Term::iri(envelope_iri(feature)));
    for (const bool above : {true, false}) {
      if (!shows_on_side(symptoms, feature, above ? SymptomSide::kAbove : SymptomSide::kBelow)) {
        continue;
      }
      kb::SwrlRule out;
      out.label = std::string("envelope_")
                      .append(kb::iri_safe_name(feature))
                      .append(above ? "_above" : "_below");
      out.comment = std::string(feature)
                        .append(above ? " above " : " below ")
                        .append(kb::number_literal(above ? e.high : e.low, kb::kXsdDouble).value)
                        .append(", where no Normal training row went");
      kb::DatalogRule& rule = out.rule;
      rule.name = out.label;
      rule.variable_names = {"t", "v"};
      const kb::TermId limit =
          store.intern(kb::number_literal(above ? e.high : e.low, kb::kXsdDouble));
      rule.body.push_back(
          {kb::RuleTerm::var(0), kb::RuleTerm::term(property), kb::RuleTerm::var(1)});
      rule.builtins.push_back({above ? kb::Builtin::kGreaterThan : kb::Builtin::kLessThan,
                               {kb::RuleTerm::var(1), kb::RuleTerm::term(limit)}});
      rule.head.push_back({kb::RuleTerm::var(0), kb::RuleTerm::term(above ? above_of : below_of),
                           kb::RuleTerm::term(envelope)});
      kb::validate_rule(rule);
      rules.push_back(std::move(out));
    }
  }
  return rules;
}

void add_envelope_individuals(kb::Store& store, kb::Graph graph,
                              const std::vector<NominalEnvelope>& envelopes,
                              const std::vector<FeatureSymptom>& symptoms) {
  const kb::Term type = kb::Term::iri(kb::kRdfType);
  const kb::Term individual = kb::Term::iri(kb::kOwlNamedIndividual);
  const kb::Term envelope_class = kb::Term::iri(jackal("NominalEnvelope"));
  const kb::Term of_feature = kb::Term::iri(jackal("of_feature"));
  const kb::Term low = kb::Term::iri(jackal("has_low"));
  const kb::Term high = kb::Term::iri(jackal("has_high"));
  const kb::Term suggests[] = {kb::Term::iri(jackal("envelope_suggests_fault")),
                               kb::Term::iri(jackal("envelope_above_suggests_fault")),
                               kb::Term::iri(jackal("envelope_below_suggests_fault"))};
  for (const std::string& feature : enveloped_symptom_features(envelopes, symptoms)) {
    const NominalEnvelope& e =
        *std::find_if(envelopes.begin(), envelopes.end(),
                      [&feature](const NominalEnvelope& n) { return n.feature == feature; });
    const kb::Term subject = kb::Term::iri(envelope_iri(feature));
    store.add(graph, subject, type, individual);
    store.add(graph, subject, type, envelope_class);
    store.add(graph, subject, of_feature, kb::Term::literal(feature, kb::kXsdString));
    store.add(graph, subject, low, kb::number_literal(e.low, kb::kXsdDouble));
    store.add(graph, subject, high, kb::number_literal(e.high, kb::kXsdDouble));
    for (const FeatureSymptom& s : symptoms) {
      if (s.feature != feature) continue;
      store.add(graph, subject, suggests[static_cast<int>(s.side)], kb::Term::iri(s.fault_mode));
    }
  }
}

std::string envelope_rules_turtle(const std::vector<NominalEnvelope>& envelopes,
                                  const std::string& jackal_ontology) {
  kb::Store ontology;
  kb::read_rdf_file(ontology, kb::Graph::kAsserted, jackal_ontology);
  const std::vector<FeatureSymptom> symptoms = feature_symptoms(ontology, kb::Graph::kAsserted);
  kb::Store store;
  add_rule_ontology_header(store, "http://faultbench.org/ontology/jackal/envelopes");
  const std::vector<kb::SwrlRule> rules = envelope_rules(store, envelopes, symptoms);
  if (rules.empty()) {
    throw base::InputError(
        jackal_ontology +
        ": no jackal:shows_in_feature (or its sides) names a feature of the envelopes");
  }
  add_envelope_individuals(store, kb::Graph::kAsserted, envelopes, symptoms);
  kb::write_swrl_rules(store, kb::Graph::kAsserted, rules, kTreeRuleVariableNs);
  std::ostringstream out;
  out << "# The nominal envelopes of the training data ("
      << enveloped_symptom_features(envelopes, symptoms).size() << " features of "
      << std::filesystem::path(jackal_ontology).filename().string()
      << "'s jackal:shows_in_feature and its sides):\n"
      << "# the range each feature kept on every Normal training row, and the SWRL rules that "
         "find a\n"
      << "# tick above or below it (jackal:above_envelope, jackal:below_envelope). The expert "
         "rules\n"
      << "# envelope_symptom, envelope_symptom_above and _below (expert_rules.ttl) make two such "
         "ticks\n"
      << "# running a symptom of the fault modes the envelope suggests on that side.\n";
  out << kb::write_rdf_string(store, kb::Graph::kAsserted, kb::RdfSyntax::kTurtle,
                              fault_rule_prefixes());
  return out.str();
}

std::vector<std::string> write_learned_ontology(const ml::J48& tree, const ml::Dataset& train,
                                                FeatureSetKind kind, const std::string& shipped_dir,
                                                const std::string& out_dir,
                                                double envelope_margin) {
  const std::string jackal_ontology = shipped_dir + "/jackal.ttl";
  const std::string tree_rules = out_dir + "/tree_rules.ttl";
  const std::string envelope_file = out_dir + "/envelope_rules.ttl";
  base::write_file_bytes(tree_rules, tree_rules_turtle(tree, kind));
  base::write_file_bytes(
      envelope_file,
      envelope_rules_turtle(nominal_envelopes(train, envelope_margin), jackal_ontology));
  return {jackal_ontology, shipped_dir + "/jackal_features.ttl", shipped_dir + "/expert_rules.ttl",
          tree_rules, envelope_file};
}

}  // namespace faultbench::diagnosis
