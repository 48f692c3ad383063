#include "experiments/glass_ontology.h"

#include <map>
#include <string>
#include <vector>

#include "kb/swrl.h"

namespace faultbench::experiments {

namespace {

const std::string kRdf = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";
const std::string kRdfs = "http://www.w3.org/2000/01/rdf-schema#";
const std::string kOwl = "http://www.w3.org/2002/07/owl#";
const std::string kXsd = "http://www.w3.org/2001/XMLSchema#";

// The glass types of the UCI data set: their long names and whether they are window glass.
struct GlassType {
  const char* label;
  bool window;
};
const std::map<std::string, GlassType>& glass_types() {
  static const std::map<std::string, GlassType> kTypes = {
      {"build wind float", {"building windows float processed", true}},
      {"build wind non-float", {"building windows non-float processed", true}},
      {"vehic wind float", {"vehicle windows float processed", true}},
      {"vehic wind non-float", {"vehicle windows non-float processed", true}},
      {"containers", {"containers", false}},
      {"tableware", {"tableware", false}},
      {"headlamps", {"headlamps", false}},
  };
  return kTypes;
}

// The long names of the attributes (UCI's description of the data set).
const std::map<std::string, const char*>& attribute_labels() {
  static const std::map<std::string, const char*> kLabels = {
      {"RI", "refractive index"}, {"Na", "sodium"},  {"Mg", "magnesium"},
      {"Al", "aluminum"},         {"Si", "silicon"}, {"K", "potassium"},
      {"Ca", "calcium"},          {"Ba", "barium"},  {"Fe", "iron"},
  };
  return kLabels;
}

class Writer {
 public:
  Writer(kb::Store& store, kb::Graph graph) : store_(store), graph_(graph) {}
  void add(const std::string& s, const std::string& p, const std::string& o) {
    store_.add(graph_, kb::Term::iri(s), kb::Term::iri(p), kb::Term::iri(o));
  }
  void label(const std::string& s, const std::string& text) {
    store_.add(graph_, kb::Term::iri(s), kb::Term::iri(kRdfs + "label"), kb::Term::literal(text));
  }
  void cls(const std::string& iri, const std::string& parent, const std::string& text) {
    add(iri, kRdf + "type", kOwl + "Class");
    if (!parent.empty()) add(iri, kRdfs + "subClassOf", parent);
    label(iri, text);
  }

 private:
  kb::Store& store_;
  kb::Graph graph_;
};

}  // namespace

std::string glass_class_iri(const std::string& class_value) {
  return std::string(kGlassNs).append(kb::iri_safe_name(class_value));
}

std::string glass_property_iri(const std::string& attribute) {
  return std::string(kGlassNs).append("has_").append(kb::iri_safe_name(attribute));
}

kb::TreeRuleOptions glass_rule_options() {
  kb::TreeRuleOptions options;
  options.ns = kGlassNs;
  options.property_prefix = "has_";
  options.rule_prefix = "rule_";
  options.datatype = kb::kXsdFloat;
  options.subject_class = std::string(kGlassNs) + "Glass";
  return options;
}

std::vector<kb::Prefix> glass_prefixes() {
  return {{"glass", kGlassNs}, {"rdf", kRdf},       {"rdfs", kRdfs},       {"owl", kOwl},
          {"xsd", kXsd},       {"swrl", kb::kSwrl}, {"swrlb", kb::kSwrlb}, {"swrla", kb::kSwrla}};
}

void add_glass_ontology(kb::Store& store, kb::Graph graph, const ml::Dataset& header) {
  Writer w(store, graph);
  const std::string ns = kGlassNs;
  const std::string ontology = ns.substr(0, ns.size() - 1);
  w.add(ontology, kRdf + "type", kOwl + "Ontology");
  w.label(ontology, "Glass identification (Experiment One)");
  // T: the glass types.
  w.cls(ns + "Glass", "", "glass");
  w.cls(ns + "WindowGlass", ns + "Glass", "window glass");
  w.cls(ns + "NonWindowGlass", ns + "Glass", "non-window glass");
  for (const std::string& value : header.class_attribute().values) {
    const auto known = glass_types().find(value);
    const bool window = known != glass_types().end() && known->second.window;
    const std::string parent = known == glass_types().end() ? ns + "Glass"
                               : window                     ? ns + "WindowGlass"
                                                            : ns + "NonWindowGlass";
    w.cls(glass_class_iri(value), parent,
          known == glass_types().end() ? value : known->second.label);
  }
  // A: the attributes, each a sub-property of has_value with xsd:float values.
  const std::string has_value = ns + "has_value";
  w.add(has_value, kRdf + "type", kOwl + "DatatypeProperty");
  w.add(has_value, kRdfs + "domain", ns + "Glass");
  w.add(has_value, kRdfs + "range", kXsd + "float");
  w.label(has_value, "has value");
  for (std::size_t a = 0; a < header.num_attributes(); ++a) {
    const ml::Attribute& attribute = header.attributes[a];
    if (a == header.class_index || !attribute.is_numeric()) continue;
    const std::string p = glass_property_iri(attribute.name);
    w.add(p, kRdf + "type", kOwl + "DatatypeProperty");
    w.add(p, kRdfs + "subPropertyOf", has_value);
    w.add(p, kRdfs + "range", kXsd + "float");
    const auto known = attribute_labels().find(attribute.name);
    w.label(p, known == attribute_labels().end() ? attribute.name : known->second);
  }
}

std::vector<kb::TermId> populate_glass(kb::Store& store, kb::Graph graph, const ml::Dataset& data) {
  const kb::TermId type = store.intern(kb::Term::iri(kRdf + "type"));
  const kb::TermId glass = store.intern(kb::Term::iri(std::string(kGlassNs) + "Glass"));
  const kb::TermId individual = store.intern(kb::Term::iri(kOwl + "NamedIndividual"));
  std::vector<kb::TermId> properties(data.num_attributes(), kb::kAnyTerm);
  for (std::size_t a = 0; a < data.num_attributes(); ++a) {
    if (a == data.class_index || !data.attributes[a].is_numeric()) continue;
    properties[a] = store.intern(kb::Term::iri(glass_property_iri(data.attributes[a].name)));
  }
  std::vector<kb::TermId> individuals;
  for (std::size_t i = 0; i < data.num_rows(); ++i) {
    const kb::TermId sample = store.intern(
        kb::Term::iri(std::string(kGlassNs).append("glass_").append(std::to_string(i + 1))));
    store.add(graph, {sample, type, individual});
    store.add(graph, {sample, type, glass});
    for (std::size_t a = 0; a < data.num_attributes(); ++a) {
      const double v = data.rows[i][a];
      if (properties[a] == kb::kAnyTerm || ml::is_missing(v)) continue;
      store.add(graph, {sample, properties[a], store.intern(kb::number_literal(v, kb::kXsdFloat))});
    }
    individuals.push_back(sample);
  }
  return individuals;
}

}  // namespace faultbench::experiments
