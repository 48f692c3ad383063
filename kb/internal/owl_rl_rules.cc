#include "kb/internal/owl_rl_rules.h"

#include <optional>
#include <set>
#include <string>
#include <utility>

#include "kb/internal/rule_text.h"

namespace faultbench::kb::internal {

namespace {

struct RuleText {
  const char* name;
  const char* text;
};

// Body atoms in the order of the W3C tables, so an explanation lists the premises that way.
constexpr RuleText kRules[] = {
    // Table 9: the schema.
    {"scm-sco", "?c1 rdfs:subClassOf ?c2 . ?c2 rdfs:subClassOf ?c3 -> ?c1 rdfs:subClassOf ?c3"},
    {"scm-spo",
     "?p1 rdfs:subPropertyOf ?p2 . ?p2 rdfs:subPropertyOf ?p3 -> ?p1 rdfs:subPropertyOf ?p3"},
    {"scm-dom1", "?p rdfs:domain ?c1 . ?c1 rdfs:subClassOf ?c2 -> ?p rdfs:domain ?c2"},
    {"scm-dom2", "?p2 rdfs:domain ?c . ?p1 rdfs:subPropertyOf ?p2 -> ?p1 rdfs:domain ?c"},
    {"scm-rng1", "?p rdfs:range ?c1 . ?c1 rdfs:subClassOf ?c2 -> ?p rdfs:range ?c2"},
    {"scm-rng2", "?p2 rdfs:range ?c . ?p1 rdfs:subPropertyOf ?p2 -> ?p1 rdfs:range ?c"},
    {"scm-eqc1",
     "?c1 owl:equivalentClass ?c2 -> ?c1 rdfs:subClassOf ?c2 . ?c2 rdfs:subClassOf ?c1"},
    {"scm-eqc2",
     "?c1 rdfs:subClassOf ?c2 . ?c2 rdfs:subClassOf ?c1 -> ?c1 owl:equivalentClass ?c2"},
    {"scm-eqp1",
     "?p1 owl:equivalentProperty ?p2 -> ?p1 rdfs:subPropertyOf ?p2 . ?p2 rdfs:subPropertyOf ?p1"},
    {"scm-eqp2",
     "?p1 rdfs:subPropertyOf ?p2 . ?p2 rdfs:subPropertyOf ?p1 -> ?p1 owl:equivalentProperty ?p2"},
    {"scm-cls",
     "?c rdf:type owl:Class -> ?c rdfs:subClassOf ?c . ?c owl:equivalentClass ?c . "
     "?c rdfs:subClassOf owl:Thing . owl:Nothing rdfs:subClassOf ?c"},
    {"scm-op",
     "?p rdf:type owl:ObjectProperty -> ?p rdfs:subPropertyOf ?p . ?p owl:equivalentProperty ?p"},
    {"scm-dp",
     "?p rdf:type owl:DatatypeProperty -> ?p rdfs:subPropertyOf ?p . "
     "?p owl:equivalentProperty ?p"},
    {"scm-hv",
     "?c1 owl:hasValue ?i . ?c1 owl:onProperty ?p1 . ?c2 owl:hasValue ?i . "
     "?c2 owl:onProperty ?p2 . ?p1 rdfs:subPropertyOf ?p2 -> ?c1 rdfs:subClassOf ?c2"},
    {"scm-svf1",
     "?c1 owl:someValuesFrom ?y1 . ?c1 owl:onProperty ?p . ?c2 owl:someValuesFrom ?y2 . "
     "?c2 owl:onProperty ?p . ?y1 rdfs:subClassOf ?y2 -> ?c1 rdfs:subClassOf ?c2"},
    {"scm-svf2",
     "?c1 owl:someValuesFrom ?y . ?c1 owl:onProperty ?p1 . ?c2 owl:someValuesFrom ?y . "
     "?c2 owl:onProperty ?p2 . ?p1 rdfs:subPropertyOf ?p2 -> ?c1 rdfs:subClassOf ?c2"},
    {"scm-avf1",
     "?c1 owl:allValuesFrom ?y1 . ?c1 owl:onProperty ?p . ?c2 owl:allValuesFrom ?y2 . "
     "?c2 owl:onProperty ?p . ?y1 rdfs:subClassOf ?y2 -> ?c1 rdfs:subClassOf ?c2"},
    {"scm-avf2",
     "?c1 owl:allValuesFrom ?y . ?c1 owl:onProperty ?p1 . ?c2 owl:allValuesFrom ?y . "
     "?c2 owl:onProperty ?p2 . ?p1 rdfs:subPropertyOf ?p2 -> ?c2 rdfs:subClassOf ?c1"},
    // Table 7: classes.
    {"cax-sco", "?c1 rdfs:subClassOf ?c2 . ?x rdf:type ?c1 -> ?x rdf:type ?c2"},
    {"cax-eqc1", "?c1 owl:equivalentClass ?c2 . ?x rdf:type ?c1 -> ?x rdf:type ?c2"},
    {"cax-eqc2", "?c1 owl:equivalentClass ?c2 . ?x rdf:type ?c2 -> ?x rdf:type ?c1"},
    // Table 5: properties.
    {"prp-dom", "?p rdfs:domain ?c . ?x ?p ?y -> ?x rdf:type ?c"},
    {"prp-rng", "?p rdfs:range ?c . ?x ?p ?y -> ?y rdf:type ?c"},
    {"prp-spo1", "?p1 rdfs:subPropertyOf ?p2 . ?x ?p1 ?y -> ?x ?p2 ?y"},
    {"prp-inv1", "?p1 owl:inverseOf ?p2 . ?x ?p1 ?y -> ?y ?p2 ?x"},
    {"prp-inv2", "?p1 owl:inverseOf ?p2 . ?x ?p2 ?y -> ?y ?p1 ?x"},
    {"prp-symp", "?p rdf:type owl:SymmetricProperty . ?x ?p ?y -> ?y ?p ?x"},
    {"prp-trp", "?p rdf:type owl:TransitiveProperty . ?x ?p ?y . ?y ?p ?z -> ?x ?p ?z"},
    {"prp-fp", "?p rdf:type owl:FunctionalProperty . ?x ?p ?y1 . ?x ?p ?y2 -> ?y1 owl:sameAs ?y2"},
    {"prp-ifp",
     "?p rdf:type owl:InverseFunctionalProperty . ?x1 ?p ?y . ?x2 ?p ?y -> ?x1 owl:sameAs ?x2"},
    {"prp-eqp1", "?p1 owl:equivalentProperty ?p2 . ?x ?p1 ?y -> ?x ?p2 ?y"},
    {"prp-eqp2", "?p1 owl:equivalentProperty ?p2 . ?x ?p2 ?y -> ?x ?p1 ?y"},
    // The built-in annotation properties.
    {"prp-ap",
     "-> rdfs:label rdf:type owl:AnnotationProperty . rdfs:comment rdf:type owl:AnnotationProperty"
     " . rdfs:seeAlso rdf:type owl:AnnotationProperty . "
     "rdfs:isDefinedBy rdf:type owl:AnnotationProperty . "
     "owl:deprecated rdf:type owl:AnnotationProperty . "
     "owl:versionInfo rdf:type owl:AnnotationProperty . "
     "owl:priorVersion rdf:type owl:AnnotationProperty . "
     "owl:backwardCompatibleWith rdf:type owl:AnnotationProperty . "
     "owl:incompatibleWith rdf:type owl:AnnotationProperty"},
    // Table 4: equality (eq-ref is left implicit: every term is the same as itself).
    {"eq-sym", "?x owl:sameAs ?y -> ?y owl:sameAs ?x"},
    {"eq-trans", "?x owl:sameAs ?y . ?y owl:sameAs ?z -> ?x owl:sameAs ?z"},
    {"eq-rep-s", "?s owl:sameAs ?s2 . ?s ?p ?o -> ?s2 ?p ?o"},
    {"eq-rep-p", "?p owl:sameAs ?p2 . ?s ?p ?o -> ?s ?p2 ?o"},
    {"eq-rep-o", "?o owl:sameAs ?o2 . ?s ?p ?o -> ?s ?p ?o2"},
    // Table 6: class expressions.
    {"cls-thing", "-> owl:Thing rdf:type owl:Class"},
    {"cls-nothing1", "-> owl:Nothing rdf:type owl:Class"},
    {"cls-hv1", "?x owl:hasValue ?y . ?x owl:onProperty ?p . ?u rdf:type ?x -> ?u ?p ?y"},
    {"cls-hv2", "?x owl:hasValue ?y . ?x owl:onProperty ?p . ?u ?p ?y -> ?u rdf:type ?x"},
    {"cls-svf1",
     "?x owl:someValuesFrom ?y . ?x owl:onProperty ?p . ?u ?p ?v . ?v rdf:type ?y -> "
     "?u rdf:type ?x"},
    {"cls-svf2",
     "?x owl:someValuesFrom owl:Thing . ?x owl:onProperty ?p . ?u ?p ?v -> ?u rdf:type ?x"},
    {"cls-avf",
     "?x owl:allValuesFrom ?y . ?x owl:onProperty ?p . ?u rdf:type ?x . ?u ?p ?v -> "
     "?v rdf:type ?y"},
    {"cls-maxc2",
     "?x owl:maxCardinality \"1\"^^xsd:nonNegativeInteger . ?x owl:onProperty ?p . "
     "?u rdf:type ?x . ?u ?p ?y1 . ?u ?p ?y2 -> ?y1 owl:sameAs ?y2"},
    {"cls-maxqc3",
     "?x owl:maxQualifiedCardinality \"1\"^^xsd:nonNegativeInteger . ?x owl:onProperty ?p . "
     "?x owl:onClass ?c . ?u rdf:type ?x . ?u ?p ?y1 . ?y1 rdf:type ?c . ?u ?p ?y2 . "
     "?y2 rdf:type ?c -> ?y1 owl:sameAs ?y2"},
    {"cls-maxqc4",
     "?x owl:maxQualifiedCardinality \"1\"^^xsd:nonNegativeInteger . ?x owl:onProperty ?p . "
     "?x owl:onClass owl:Thing . ?u rdf:type ?x . ?u ?p ?y1 . ?u ?p ?y2 -> ?y1 owl:sameAs ?y2"},
    // The rules that conclude false (tables 4-8): each match is an inconsistency.
    {"eq-diff1", "?x owl:sameAs ?y . ?x owl:differentFrom ?y ->"},
    {"eq-diff1", "?x owl:differentFrom ?x ->"},  // with the implicit (x owl:sameAs x)
    {"prp-irp", "?p rdf:type owl:IrreflexiveProperty . ?x ?p ?x ->"},
    {"prp-asyp", "?p rdf:type owl:AsymmetricProperty . ?x ?p ?y . ?y ?p ?x ->"},
    {"prp-pdw", "?p1 owl:propertyDisjointWith ?p2 . ?x ?p1 ?y . ?x ?p2 ?y ->"},
    {"prp-npa1",
     "?x owl:sourceIndividual ?i1 . ?x owl:assertionProperty ?p . ?x owl:targetIndividual ?i2 . "
     "?i1 ?p ?i2 ->"},
    {"prp-npa2",
     "?x owl:sourceIndividual ?i . ?x owl:assertionProperty ?p . ?x owl:targetValue ?lt . "
     "?i ?p ?lt ->"},
    {"cls-nothing2", "?x rdf:type owl:Nothing ->"},
    {"cax-dw", "?c1 owl:disjointWith ?c2 . ?x rdf:type ?c1 . ?x rdf:type ?c2 ->"},
    {"cls-com", "?c1 owl:complementOf ?c2 . ?x rdf:type ?c1 . ?x rdf:type ?c2 ->"},
    {"cls-maxc1",
     "?x owl:maxCardinality \"0\"^^xsd:nonNegativeInteger . ?x owl:onProperty ?p . "
     "?u rdf:type ?x . ?u ?p ?y ->"},
    {"cls-maxqc1",
     "?x owl:maxQualifiedCardinality \"0\"^^xsd:nonNegativeInteger . ?x owl:onProperty ?p . "
     "?x owl:onClass ?c . ?u rdf:type ?x . ?u ?p ?y . ?y rdf:type ?c ->"},
    {"cls-maxqc2",
     "?x owl:maxQualifiedCardinality \"0\"^^xsd:nonNegativeInteger . ?x owl:onProperty ?p . "
     "?x owl:onClass owl:Thing . ?u rdf:type ?x . ?u ?p ?y ->"},
    // dt-diff, for the literals prp-fp would make the same (never stored: literal subjects).
    {"dt-diff",
     "?p rdf:type owl:FunctionalProperty . ?x ?p ?y1 . ?x ?p ?y2 . "
     "different-literal-values ?y1 ?y2 ->"},
    // dt-not-type, for every literal a fact holds.
    {"dt-not-type", "?x ?p ?lt . ill-typed-literal ?lt ->"},
};

constexpr const char* kRdf = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";
constexpr const char* kOwl = "http://www.w3.org/2002/07/owl#";
constexpr const char* kRdfs = "http://www.w3.org/2000/01/rdf-schema#";
constexpr const char* kXsd = "http://www.w3.org/2001/XMLSchema#";

// The datatypes of OWL 2 RL (Profiles, section 4.2), which dt-type1 declares: rdf:PlainLiteral,
// rdf:XMLLiteral and rdfs:Literal, then these of XML Schema.
constexpr const char* kXsdDatatypes[] = {"decimal",
                                         "integer",
                                         "nonNegativeInteger",
                                         "nonPositiveInteger",
                                         "positiveInteger",
                                         "negativeInteger",
                                         "long",
                                         "int",
                                         "short",
                                         "byte",
                                         "unsignedLong",
                                         "unsignedInt",
                                         "unsignedShort",
                                         "unsignedByte",
                                         "float",
                                         "double",
                                         "string",
                                         "normalizedString",
                                         "token",
                                         "language",
                                         "Name",
                                         "NCName",
                                         "NMTOKEN",
                                         "boolean",
                                         "hexBinary",
                                         "base64Binary",
                                         "anyURI",
                                         "dateTime",
                                         "dateTimeStamp"};

TermId vocabulary(Store& store, const char* ns, const char* local) {
  return store.intern(Term::iri(std::string(ns).append(local)));
}

// The members of the RDF list starting at `head` (asserted or live), or nullopt when it is not a
// well-formed list (a missing rdf:first or rdf:rest, a branch, a cycle).
std::optional<std::vector<TermId>> list_members(const Store& store, TermId head, TermId first,
                                                TermId rest, TermId nil) {
  std::vector<TermId> members;
  std::set<TermId> seen;
  const auto only = [&store](TermId s, TermId p) -> std::optional<TermId> {
    std::set<TermId> found;
    for (Graph g : {Graph::kAsserted, Graph::kLive}) {
      store.for_each_match(g, TriplePattern{s, p, kAnyTerm},
                           [&found](const Triple& t) { found.insert(t.o); });
    }
    if (found.size() != 1) return std::nullopt;
    return *found.begin();
  };
  for (TermId node = head; node != nil;) {
    if (!seen.insert(node).second) return std::nullopt;
    const auto member = only(node, first);
    const auto next = only(node, rest);
    if (!member || !next) return std::nullopt;
    members.push_back(*member);
    node = *next;
  }
  return members;
}

// The subjects x of (x rdf:type `cls`) and (x `property` list), asserted or live, with the list.
std::vector<std::pair<TermId, TermId>> axioms(const Store& store, TermId type, TermId cls,
                                              TermId property) {
  std::set<std::pair<TermId, TermId>> found;
  for (Graph g : {Graph::kAsserted, Graph::kLive}) {
    store.for_each_match(g, TriplePattern{kAnyTerm, type, cls}, [&](const Triple& t) {
      for (Graph h : {Graph::kAsserted, Graph::kLive}) {
        store.for_each_match(h, TriplePattern{t.s, property, kAnyTerm}, [&](const Triple& u) {
          found.insert({t.s, u.o});
        });
      }
    });
  }
  return {found.begin(), found.end()};
}

// Every (x, list) of a triple (x `property` list), asserted or live.
std::vector<std::pair<TermId, TermId>> list_axioms(const Store& store, TermId property) {
  std::set<std::pair<TermId, TermId>> found;
  for (Graph g : {Graph::kAsserted, Graph::kLive}) {
    store.for_each_match(g, TriplePattern{kAnyTerm, property, kAnyTerm}, [&](const Triple& t) {
      found.insert({t.s, t.o});
    });
  }
  return {found.begin(), found.end()};
}

TripleAtom constant_atom(TermId s, TermId p, TermId o) {
  return {RuleTerm::term(s), RuleTerm::term(p), RuleTerm::term(o)};
}

}  // namespace

std::vector<DatalogRule> owl_rl_rules(Store& store) {
  std::vector<DatalogRule> rules;
  for (const RuleText& r : kRules) rules.push_back(internal::parse_rule(store, r.name, r.text));
  // dt-type1: every datatype of OWL 2 RL is an rdfs:Datatype.
  DatalogRule datatypes;
  datatypes.name = "dt-type1";
  const TermId type = vocabulary(store, kRdf, "type");
  const TermId datatype = vocabulary(store, kRdfs, "Datatype");
  for (const TermId dt :
       {vocabulary(store, kRdf, "PlainLiteral"), vocabulary(store, kRdf, "XMLLiteral"),
        vocabulary(store, kRdfs, "Literal")}) {
    datatypes.head.push_back(constant_atom(dt, type, datatype));
  }
  for (const char* local : kXsdDatatypes) {
    datatypes.head.push_back(constant_atom(vocabulary(store, kXsd, local), type, datatype));
  }
  rules.push_back(std::move(datatypes));
  return rules;
}

std::vector<DatalogRule> owl_rl_list_rules(Store& store) {
  const TermId type = vocabulary(store, kRdf, "type"), first = vocabulary(store, kRdf, "first");
  const TermId rest = vocabulary(store, kRdf, "rest"), nil = vocabulary(store, kRdf, "nil");
  const TermId members = vocabulary(store, kOwl, "members");
  const TermId distinct = vocabulary(store, kOwl, "distinctMembers");
  const TermId all_disjoint = vocabulary(store, kOwl, "AllDisjointClasses");
  const TermId all_different = vocabulary(store, kOwl, "AllDifferent");
  const TermId same_as = vocabulary(store, kOwl, "sameAs");
  std::vector<DatalogRule> rules;
  // cax-adc: x AllDisjointClasses with members (c1 ... cn), z a ci and a cj (i != j) -> false.
  for (const auto& [x, list] : axioms(store, type, all_disjoint, members)) {
    const auto classes = list_members(store, list, first, rest, nil);
    if (!classes) continue;
    for (std::size_t i = 0; i < classes->size(); ++i) {
      for (std::size_t j = i + 1; j < classes->size(); ++j) {
        DatalogRule rule;
        rule.name = "cax-adc";
        rule.variable_names = {"z"};
        rule.body = {constant_atom(x, type, all_disjoint),
                     constant_atom(x, members, list),
                     {RuleTerm::var(0), RuleTerm::term(type), RuleTerm::term((*classes)[i])},
                     {RuleTerm::var(0), RuleTerm::term(type), RuleTerm::term((*classes)[j])}};
        rules.push_back(std::move(rule));
      }
    }
  }
  // eq-diff2 / eq-diff3: x AllDifferent with members / distinctMembers (y1 ... yn), yi sameAs
  // yj (i != j; implicit when yi and yj are one term) -> false.
  for (const auto& [property, name] :
       {std::pair{members, "eq-diff2"}, std::pair{distinct, "eq-diff3"}}) {
    for (const auto& [x, list] : axioms(store, type, all_different, property)) {
      const auto individuals = list_members(store, list, first, rest, nil);
      if (!individuals) continue;
      for (std::size_t i = 0; i < individuals->size(); ++i) {
        for (std::size_t j = i + 1; j < individuals->size(); ++j) {
          DatalogRule rule;
          rule.name = name;
          rule.body = {constant_atom(x, type, all_different), constant_atom(x, property, list)};
          const TermId yi = (*individuals)[i], yj = (*individuals)[j];
          if (yi != yj) rule.body.push_back(constant_atom(yi, same_as, yj));
          rules.push_back(std::move(rule));
        }
      }
    }
  }
  const auto rule = [&rules](const char* name, std::vector<std::string> variables,
                             std::vector<TripleAtom> body, std::vector<TripleAtom> head) {
    DatalogRule r;
    r.name = name;
    r.variable_names = std::move(variables);
    r.body = std::move(body);
    r.head = std::move(head);
    rules.push_back(std::move(r));
  };
  const auto var = [](std::uint32_t i) { return RuleTerm::var(i); };
  const auto term = [](TermId t) { return RuleTerm::term(t); };
  const TermId sub_class = vocabulary(store, kRdfs, "subClassOf");
  // Class intersections and unions (table 6: cls-int1, cls-int2, cls-uni; table 9: scm-int,
  // scm-uni), for c owl:intersectionOf / owl:unionOf (c1 ... cn).
  const TermId intersection = vocabulary(store, kOwl, "intersectionOf");
  for (const auto& [c, list] : list_axioms(store, intersection)) {
    const auto classes = list_members(store, list, first, rest, nil);
    if (!classes || classes->empty()) continue;
    const TripleAtom axiom = constant_atom(c, intersection, list);
    std::vector<TripleAtom> every = {axiom};
    for (TermId ci : *classes) every.push_back({var(0), term(type), term(ci)});
    rule("cls-int1", {"y"}, every, {{var(0), term(type), term(c)}});
    for (TermId ci : *classes) {
      rule("cls-int2", {"y"}, {axiom, {var(0), term(type), term(c)}},
           {{var(0), term(type), term(ci)}});
      rule("scm-int", {}, {axiom}, {constant_atom(c, sub_class, ci)});
    }
  }
  const TermId union_of = vocabulary(store, kOwl, "unionOf");
  for (const auto& [c, list] : list_axioms(store, union_of)) {
    const auto classes = list_members(store, list, first, rest, nil);
    if (!classes) continue;
    const TripleAtom axiom = constant_atom(c, union_of, list);
    for (TermId ci : *classes) {
      rule("cls-uni", {"y"}, {axiom, {var(0), term(type), term(ci)}},
           {{var(0), term(type), term(c)}});
      rule("scm-uni", {}, {axiom}, {constant_atom(ci, sub_class, c)});
    }
  }
  // cls-oo: c owl:oneOf (y1 ... yn) -> each yi a c.
  const TermId one_of = vocabulary(store, kOwl, "oneOf");
  for (const auto& [c, list] : list_axioms(store, one_of)) {
    const auto individuals = list_members(store, list, first, rest, nil);
    if (!individuals || individuals->empty()) continue;
    std::vector<TripleAtom> head;
    for (TermId yi : *individuals) head.push_back(constant_atom(yi, type, c));
    rule("cls-oo", {}, {constant_atom(c, one_of, list)}, std::move(head));
  }
  // prp-adp: x AllDisjointProperties with members (p1 ... pn), u pi y and u pj y (i != j) ->
  // false.
  const TermId all_disjoint_properties = vocabulary(store, kOwl, "AllDisjointProperties");
  for (const auto& [x, list] : axioms(store, type, all_disjoint_properties, members)) {
    const auto properties = list_members(store, list, first, rest, nil);
    if (!properties) continue;
    for (std::size_t i = 0; i < properties->size(); ++i) {
      for (std::size_t j = i + 1; j < properties->size(); ++j) {
        rule("prp-adp", {"u", "y"},
             {constant_atom(x, type, all_disjoint_properties),
              constant_atom(x, members, list),
              {var(0), term((*properties)[i]), var(1)},
              {var(0), term((*properties)[j]), var(1)}},
             {});
      }
    }
  }
  // prp-spo2: p owl:propertyChainAxiom (p1 ... pn), u1 p1 u2 ... un pn un+1 -> u1 p un+1.
  const TermId chain = vocabulary(store, kOwl, "propertyChainAxiom");
  for (const auto& [p, list] : list_axioms(store, chain)) {
    const auto links = list_members(store, list, first, rest, nil);
    if (!links || links->empty()) continue;
    std::vector<std::string> names;
    std::vector<TripleAtom> body = {constant_atom(p, chain, list)};
    for (std::uint32_t i = 0; i <= links->size(); ++i) names.push_back("u" + std::to_string(i + 1));
    for (std::uint32_t i = 0; i < links->size(); ++i) {
      body.push_back({var(i), term((*links)[i]), var(i + 1)});
    }
    const auto last = static_cast<std::uint32_t>(links->size());
    rule("prp-spo2", names, body, {{var(0), term(p), var(last)}});
  }
  // prp-key: c owl:hasKey (p1 ... pn), x and y both a c with equal values of every pi -> x
  // owl:sameAs y.
  const TermId has_key = vocabulary(store, kOwl, "hasKey");
  for (const auto& [c, list] : list_axioms(store, has_key)) {
    const auto keys = list_members(store, list, first, rest, nil);
    if (!keys || keys->empty()) continue;
    std::vector<std::string> names = {"x", "y"};
    std::vector<TripleAtom> body = {constant_atom(c, has_key, list), {var(0), term(type), term(c)}};
    for (std::uint32_t i = 0; i < keys->size(); ++i) {
      names.push_back("z" + std::to_string(i + 1));
      body.push_back({var(0), term((*keys)[i]), var(2 + i)});
    }
    body.push_back({var(1), term(type), term(c)});
    for (std::uint32_t i = 0; i < keys->size(); ++i) {
      body.push_back({var(1), term((*keys)[i]), var(2 + i)});
    }
    rule("prp-key", names, body, {{var(0), term(same_as), var(1)}});
  }
  for (const DatalogRule& r : rules) validate_rule(r);
  return rules;
}

ListVocabulary::ListVocabulary(Store& store)
    : type_(vocabulary(store, kRdf, "type")),
      first_(vocabulary(store, kRdf, "first")),
      rest_(vocabulary(store, kRdf, "rest")),
      members_(vocabulary(store, kOwl, "members")),
      distinct_members_(vocabulary(store, kOwl, "distinctMembers")),
      all_disjoint_(vocabulary(store, kOwl, "AllDisjointClasses")),
      all_different_(vocabulary(store, kOwl, "AllDifferent")),
      all_disjoint_properties_(vocabulary(store, kOwl, "AllDisjointProperties")),
      list_properties_{vocabulary(store, kOwl, "intersectionOf"),
                       vocabulary(store, kOwl, "unionOf"),
                       vocabulary(store, kOwl, "propertyChainAxiom"),
                       vocabulary(store, kOwl, "hasKey"), vocabulary(store, kOwl, "oneOf")} {}

bool ListVocabulary::touches(const Triple& t) const {
  if (t.p == first_ || t.p == rest_ || t.p == members_ || t.p == distinct_members_) return true;
  for (TermId p : list_properties_) {
    if (t.p == p) return true;
  }
  return t.p == type_ &&
         (t.o == all_disjoint_ || t.o == all_different_ || t.o == all_disjoint_properties_);
}

}  // namespace faultbench::kb::internal
