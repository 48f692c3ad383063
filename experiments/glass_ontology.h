#pragma once
// Experiment One's glass ontology, as the reference's Tables 4 and 5 describe it: T the glass
// types as classes in a subClassOf hierarchy, A the attributes as data properties under
// has_value (xsd:float), I one individual per glass sample with its attribute values.

#include <string>
#include <vector>

#include "kb/rdf_io.h"
#include "kb/store.h"
#include "kb/tree_rules.h"
#include "ml/dataset.h"

namespace faultbench::experiments {

// The glass ontology's namespace (classes, properties, individuals, rules, rule variables).
inline constexpr const char* kGlassNs = "http://faultbench.org/ontologies/glass#";

// The class IRI of a value of the data set's class attribute ("build wind float" ->
// glass:build_wind_float).
std::string glass_class_iri(const std::string& class_value);

// The data property IRI of an attribute ("Ba" -> glass:has_Ba).
std::string glass_property_iri(const std::string& attribute);

// How rules from the glass tree are named: glass namespace, has_<attribute>, xsd:float.
kb::TreeRuleOptions glass_rule_options();

// Prefixes for writing the ontology (glass, rdf, rdfs, owl, xsd, swrl, swrlb, swrla).
std::vector<kb::Prefix> glass_prefixes();

// Adds T and A for `header` to `graph`: the ontology, the classes Glass > WindowGlass (the four
// window types) and Glass > NonWindowGlass (containers, tableware, headlamps), each class value
// of the header a class (labelled with its long name); has_value, an owl:DatatypeProperty with
// range xsd:float, and under it has_<attribute> for each numeric attribute.
void add_glass_ontology(kb::Store& store, kb::Graph graph, const ml::Dataset& header);

// Adds I to `graph`: individual glass_<row number from 1> of type Glass per row, with one
// has_<attribute> xsd:float value per numeric attribute (missing values left out), written
// as kb::number_literal does (the value's shortest exact decimal). Returns the individuals'
// ids in row order. The recorded class is not asserted.
std::vector<kb::TermId> populate_glass(kb::Store& store, kb::Graph graph, const ml::Dataset& data);

}  // namespace faultbench::experiments
