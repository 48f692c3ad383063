#include "kb/swrl.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "base/error.h"
#include "kb/rdf_io.h"

namespace faultbench::kb {
namespace {

using ::testing::HasSubstr;

const std::string kPrefixes = R"ttl(
@prefix rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> .
@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
@prefix owl: <http://www.w3.org/2002/07/owl#> .
@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .
@prefix swrl: <http://www.w3.org/2003/11/swrl#> .
@prefix swrlb: <http://www.w3.org/2003/11/swrlb#> .
@prefix swrla: <http://swrl.stanford.edu/ontologies/3.3/swrla.owl#> .
@prefix : <http://example.org/glass#> .
)ttl";

// A rule as Protégé 5 saves it (list nodes typed swrl:AtomList, variables as IRIs).
const std::string kProtegeRule = R"ttl(
:has_Ba a owl:DatatypeProperty .
:x a swrl:Variable .
:ba a swrl:Variable .
:rule1 a swrl:Imp ;
  rdfs:label "tableware rule" ;
  rdfs:comment "(9.0/1.0)" ;
  swrla:isRuleEnabled "true"^^xsd:boolean ;
  swrl:body [ a swrl:AtomList ;
    rdf:first [ a swrl:DatavaluedPropertyAtom ; swrl:propertyPredicate :has_Ba ;
                swrl:argument1 :x ; swrl:argument2 :ba ] ;
    rdf:rest [ a swrl:AtomList ;
      rdf:first [ a swrl:BuiltinAtom ; swrl:builtin swrlb:lessThanOrEqual ;
                  swrl:arguments [ rdf:first :ba ; rdf:rest [ rdf:first "0.27"^^xsd:float ;
                                                              rdf:rest rdf:nil ] ] ] ;
      rdf:rest rdf:nil ] ] ;
  swrl:head [ a swrl:AtomList ;
    rdf:first [ a swrl:ClassAtom ; swrl:classPredicate :Tableware ; swrl:argument1 :x ] ;
    rdf:rest rdf:nil ] .
)ttl";

Store load(const std::string& turtle) {
  Store store;
  read_rdf_string(store, Graph::kAsserted, kPrefixes + turtle, RdfSyntax::kTurtle, "test.ttl",
                  "http://example.org/glass");
  return store;
}

TermId iri(Store& s, const std::string& local) {
  return s.intern(Term::iri("http://example.org/glass#" + local));
}

// A rule with its terms spelt out, so rules of two stores can be compared.
std::string spelt(const DatalogRule& r, const Dictionary& d) {
  const auto term = [&](const RuleTerm& t) {
    return t.is_variable ? std::string("?").append(r.variable_names.at(t.variable))
                         : to_ntriples(d.term(t.constant));
  };
  std::string out = r.name;
  for (const auto* atoms : {&r.body, &r.head}) {
    for (const TripleAtom& a : *atoms) {
      out.append(" (").append(term(a.s)).append(" ").append(term(a.p)).append(" ");
      out.append(term(a.o)).append(")");
    }
    out.append(" |");
  }
  for (const BuiltinAtom& b : r.builtins) {
    out.append(" ").append(builtin_name(b.op));
    for (const RuleTerm& t : b.args) out.append(" ").append(term(t));
  }
  return out;
}

std::string error_of(const std::string& turtle) {
  Store store = load(turtle);
  try {
    read_swrl_rules(store, Graph::kAsserted);
  } catch (const base::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Swrl, ReadsARuleAsProtegeWritesIt) {
  Store store = load(kProtegeRule);
  const std::vector<SwrlRule> rules = read_swrl_rules(store, Graph::kAsserted);
  ASSERT_EQ(rules.size(), 1u);
  const SwrlRule& r = rules[0];
  EXPECT_EQ(r.iri, "http://example.org/glass#rule1");
  EXPECT_EQ(r.label, "tableware rule");
  EXPECT_EQ(r.comment, "(9.0/1.0)");
  EXPECT_TRUE(r.enabled);
  EXPECT_EQ(r.rule.name, "tableware rule");
  EXPECT_EQ(r.rule.variable_names, (std::vector<std::string>{"x", "ba"}));
  const TermId type = store.intern(Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type"));
  const TermId limit = store.intern(Term::literal("0.27", kXsdFloat));
  const std::vector<TripleAtom> body = {
      {RuleTerm::var(0), RuleTerm::term(iri(store, "has_Ba")), RuleTerm::var(1)}};
  const std::vector<TripleAtom> head = {
      {RuleTerm::var(0), RuleTerm::term(type), RuleTerm::term(iri(store, "Tableware"))}};
  const std::vector<BuiltinAtom> builtins = {
      {Builtin::kLessThanOrEqual, {RuleTerm::var(1), RuleTerm::term(limit)}}};
  EXPECT_EQ(r.rule.body, body);
  EXPECT_EQ(r.rule.head, head);
  EXPECT_EQ(r.rule.builtins, builtins);
  EXPECT_EQ(to_protege_syntax(r.rule, store.dictionary()),
            "has_Ba(?x, ?ba) ^ swrlb:lessThanOrEqual(?ba, 0.27) -> Tableware(?x)");
}

// The layout the OWL API 5 (Protégé) saves RDF/XML in: nested rdf:Descriptions, argument list
// nodes typed rdf:List, literals with rdf:datatype.
TEST(Swrl, ReadsRdfXmlAsTheOwlApiSavesIt) {
  const std::string xml = R"xml(<?xml version="1.0"?>
<rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#"
         xmlns:rdfs="http://www.w3.org/2000/01/rdf-schema#"
         xmlns:swrl="http://www.w3.org/2003/11/swrl#"
         xmlns:swrla="http://swrl.stanford.edu/ontologies/3.3/swrla.owl#">
  <rdf:Description rdf:about="urn:swrl:var#x">
    <rdf:type rdf:resource="http://www.w3.org/2003/11/swrl#Variable"/>
  </rdf:Description>
  <rdf:Description rdf:about="urn:swrl:var#si">
    <rdf:type rdf:resource="http://www.w3.org/2003/11/swrl#Variable"/>
  </rdf:Description>
  <rdf:Description>
    <swrla:isRuleEnabled rdf:datatype="http://www.w3.org/2001/XMLSchema#boolean">true</swrla:isRuleEnabled>
    <rdfs:comment>(2.0/1.0)</rdfs:comment>
    <rdfs:label>rule_29</rdfs:label>
    <rdf:type rdf:resource="http://www.w3.org/2003/11/swrl#Imp"/>
    <swrl:body>
      <rdf:Description>
        <rdf:type rdf:resource="http://www.w3.org/2003/11/swrl#AtomList"/>
        <rdf:first>
          <rdf:Description>
            <rdf:type rdf:resource="http://www.w3.org/2003/11/swrl#DatavaluedPropertyAtom"/>
            <swrl:propertyPredicate rdf:resource="http://example.org/glass#has_Si"/>
            <swrl:argument1 rdf:resource="urn:swrl:var#x"/>
            <swrl:argument2 rdf:resource="urn:swrl:var#si"/>
          </rdf:Description>
        </rdf:first>
        <rdf:rest>
          <rdf:Description>
            <rdf:type rdf:resource="http://www.w3.org/2003/11/swrl#AtomList"/>
            <rdf:first>
              <rdf:Description>
                <rdf:type rdf:resource="http://www.w3.org/2003/11/swrl#BuiltinAtom"/>
                <swrl:builtin rdf:resource="http://www.w3.org/2003/11/swrlb#lessThanOrEqual"/>
                <swrl:arguments>
                  <rdf:Description>
                    <rdf:type rdf:resource="http://www.w3.org/1999/02/22-rdf-syntax-ns#List"/>
                    <rdf:first rdf:resource="urn:swrl:var#si"/>
                    <rdf:rest>
                      <rdf:Description>
                        <rdf:type rdf:resource="http://www.w3.org/1999/02/22-rdf-syntax-ns#List"/>
                        <rdf:first rdf:datatype="http://www.w3.org/2001/XMLSchema#float">70.16</rdf:first>
                        <rdf:rest rdf:resource="http://www.w3.org/1999/02/22-rdf-syntax-ns#nil"/>
                      </rdf:Description>
                    </rdf:rest>
                  </rdf:Description>
                </swrl:arguments>
              </rdf:Description>
            </rdf:first>
            <rdf:rest rdf:resource="http://www.w3.org/1999/02/22-rdf-syntax-ns#nil"/>
          </rdf:Description>
        </rdf:rest>
      </rdf:Description>
    </swrl:body>
    <swrl:head>
      <rdf:Description>
        <rdf:type rdf:resource="http://www.w3.org/2003/11/swrl#AtomList"/>
        <rdf:first>
          <rdf:Description>
            <rdf:type rdf:resource="http://www.w3.org/2003/11/swrl#ClassAtom"/>
            <swrl:classPredicate rdf:resource="http://example.org/glass#build_wind_non-float"/>
            <swrl:argument1 rdf:resource="urn:swrl:var#x"/>
          </rdf:Description>
        </rdf:first>
        <rdf:rest rdf:resource="http://www.w3.org/1999/02/22-rdf-syntax-ns#nil"/>
      </rdf:Description>
    </swrl:head>
  </rdf:Description>
</rdf:RDF>
)xml";
  Store store;
  read_rdf_string(store, Graph::kAsserted, xml, RdfSyntax::kRdfXml, "rule.owl",
                  "http://example.org/glass");
  const std::vector<SwrlRule> rules = read_swrl_rules(store, Graph::kAsserted);
  ASSERT_EQ(rules.size(), 1u);
  EXPECT_TRUE(rules[0].iri.empty());
  EXPECT_EQ(rules[0].rule.name, "rule_29");
  EXPECT_EQ(rules[0].comment, "(2.0/1.0)");
  EXPECT_EQ(to_protege_syntax(rules[0].rule, store.dictionary()),
            "has_Si(?x, ?si) ^ swrlb:lessThanOrEqual(?si, 70.16) -> build_wind_non-float(?x)");
}

TEST(Swrl, FollowsListsWithoutAtomListTypes) {
  // Raptor's Turtle writer abbreviates the lists as collections and drops their types; the
  // first atom is untyped too: its predicates tell its kind.
  Store store = load(R"ttl(
:x a swrl:Variable . :y a swrl:Variable .
:r a swrl:Imp ;
  swrl:body ( [ swrl:propertyPredicate :linkedTo ;
                swrl:argument1 :x ; swrl:argument2 :y ]
              [ a swrl:DifferentIndividualsAtom ; swrl:argument1 :x ; swrl:argument2 :wheel ] ) ;
  swrl:head ( [ a swrl:SameIndividualAtom ; swrl:argument1 :y ; swrl:argument2 :hub ] ) .
)ttl");
  const std::vector<SwrlRule> rules = read_swrl_rules(store, Graph::kAsserted);
  ASSERT_EQ(rules.size(), 1u);
  EXPECT_EQ(rules[0].rule.name, "http://example.org/glass#r");
  EXPECT_TRUE(rules[0].label.empty());
  EXPECT_EQ(to_protege_syntax(rules[0].rule, store.dictionary()),
            "linkedTo(?x, ?y) ^ differentFrom(?x, wheel) -> sameAs(?y, hub)");
  // An individual not typed swrl:Variable is a constant.
  EXPECT_FALSE(rules[0].rule.body[1].o.is_variable);
}

TEST(Swrl, ReadsADisabledRuleButDoesNotEnableIt) {
  std::string text = kProtegeRule;
  text.replace(text.find("\"true\""), 6, "\"false\"");
  Store store = load(text);
  const std::vector<SwrlRule> rules = read_swrl_rules(store, Graph::kAsserted);
  ASSERT_EQ(rules.size(), 1u);
  EXPECT_FALSE(rules[0].enabled);
  EXPECT_TRUE(enabled_rules(rules).empty());
}

TEST(Swrl, RejectsAnUnknownBuiltinNamingTheRule) {
  std::string text = kProtegeRule;
  text.replace(text.find("swrlb:lessThanOrEqual"), 21, "swrlb:roughlyEqual");
  EXPECT_THAT(error_of(text), HasSubstr("SWRL rule 'tableware rule'"));
  EXPECT_THAT(error_of(text),
              HasSubstr("unknown built-in <http://www.w3.org/2003/11/swrlb#roughlyEqual>"));
  // Asked to, the reader leaves that rule out, says why, and keeps reading.
  Store store = load(text);
  std::vector<std::string> left_out;
  EXPECT_TRUE(read_swrl_rules(store, Graph::kAsserted, &left_out).empty());
  ASSERT_EQ(left_out.size(), 1u);
  EXPECT_THAT(left_out[0], HasSubstr("SWRL rule 'tableware rule'"));
}

TEST(Swrl, RejectsAnUnsafeRuleNamingTheRule) {
  // ?y in the head is bound by no body atom.
  const std::string message = error_of(R"ttl(
:x a swrl:Variable . :y a swrl:Variable .
:unsafe a swrl:Imp ; rdfs:label "unsafe rule" ;
  swrl:body ( [ a swrl:ClassAtom ; swrl:classPredicate :Wheel ; swrl:argument1 :x ] ) ;
  swrl:head ( [ a swrl:IndividualPropertyAtom ; swrl:propertyPredicate :drives ;
                swrl:argument1 :x ; swrl:argument2 :y ] ) .
)ttl");
  EXPECT_THAT(message, HasSubstr("rule 'unsafe rule'"));
  EXPECT_THAT(message, HasSubstr("head variable ?y"));
}

TEST(Swrl, RejectsMalformedListsAndAtomsNamingTheRule) {
  // A list node without rdf:rest.
  EXPECT_THAT(error_of(R"ttl(
:x a swrl:Variable .
:broken a swrl:Imp ;
  swrl:body [ rdf:first [ a swrl:ClassAtom ; swrl:classPredicate :A ; swrl:argument1 :x ] ] ;
  swrl:head ( [ a swrl:ClassAtom ; swrl:classPredicate :B ; swrl:argument1 :x ] ) .
)ttl"),
              HasSubstr("SWRL rule 'http://example.org/glass#broken': swrl:body"));
  // A circular list.
  EXPECT_THAT(error_of(R"ttl(
:x a swrl:Variable .
:loop a swrl:Imp ; rdfs:label "loop" ;
  swrl:body :n1 ;
  swrl:head ( [ a swrl:ClassAtom ; swrl:classPredicate :B ; swrl:argument1 :x ] ) .
:n1 rdf:first [ a swrl:ClassAtom ; swrl:classPredicate :A ; swrl:argument1 :x ] ; rdf:rest :n1 .
)ttl"),
              HasSubstr("'loop': swrl:body: the list is circular"));
  // An atom without its second argument.
  EXPECT_THAT(error_of(R"ttl(
:x a swrl:Variable .
:half a swrl:Imp ; rdfs:label "half" ;
  swrl:body ( [ a swrl:IndividualPropertyAtom ; swrl:propertyPredicate :p ; swrl:argument1 :x ] ) ;
  swrl:head ( [ a swrl:ClassAtom ; swrl:classPredicate :B ; swrl:argument1 :x ] ) .
)ttl"),
              HasSubstr("'half': body atom 1"));
  // Something in a list that is no atom.
  EXPECT_THAT(error_of(R"ttl(
:x a swrl:Variable .
:odd a swrl:Imp ; rdfs:label "odd" ;
  swrl:body ( :notAnAtom ) ;
  swrl:head ( [ a swrl:ClassAtom ; swrl:classPredicate :B ; swrl:argument1 :x ] ) .
)ttl"),
              HasSubstr("'odd': body atom 1"));
  // A rule without a head.
  EXPECT_THAT(error_of(R"ttl(
:x a swrl:Variable .
:headless a swrl:Imp ; rdfs:label "headless" ;
  swrl:body ( [ a swrl:ClassAtom ; swrl:classPredicate :A ; swrl:argument1 :x ] ) .
)ttl"),
              HasSubstr("'headless'"));
}

// Rules made in code, in the reader's variable order (first use, body then head).
std::vector<SwrlRule> sample_rules(Store& s) {
  const TermId type = s.intern(Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type"));
  SwrlRule glass;
  glass.iri = "http://example.org/glass#rule_3";
  glass.label = "rule_3";
  glass.comment = "(9.0/1.0)";
  glass.rule.name = "rule_3";
  glass.rule.variable_names = {"x", "ba", "mg"};
  glass.rule.body = {{RuleTerm::var(0), RuleTerm::term(iri(s, "has_Ba")), RuleTerm::var(1)},
                     {RuleTerm::var(0), RuleTerm::term(iri(s, "has_Mg")), RuleTerm::var(2)}};
  glass.rule.builtins = {
      {Builtin::kLessThanOrEqual,
       {RuleTerm::var(1), RuleTerm::term(s.intern(Term::literal("0.27", kXsdFloat)))}},
      {Builtin::kGreaterThan,
       {RuleTerm::var(2), RuleTerm::term(s.intern(Term::literal("2.41", kXsdFloat)))}}};
  glass.rule.head = {{RuleTerm::var(0), RuleTerm::term(type), RuleTerm::term(iri(s, "Tableware"))}};

  SwrlRule sum;  // a binding built-in, an object property, a disabled rule
  sum.iri = "http://example.org/glass#sum";
  sum.label = "sum";
  sum.enabled = false;
  sum.rule.name = "sum";
  sum.rule.variable_names = {"a", "b", "va", "vb", "total"};
  sum.rule.body = {{RuleTerm::var(0), RuleTerm::term(iri(s, "next")), RuleTerm::var(1)},
                   {RuleTerm::var(0), RuleTerm::term(iri(s, "weight")), RuleTerm::var(2)},
                   {RuleTerm::var(1), RuleTerm::term(iri(s, "weight")), RuleTerm::var(3)}};
  sum.rule.builtins = {{Builtin::kAdd, {RuleTerm::var(4), RuleTerm::var(2), RuleTerm::var(3)}}};
  sum.rule.head = {{RuleTerm::var(0), RuleTerm::term(iri(s, "pairWeight")), RuleTerm::var(4)},
                   {RuleTerm::var(0), RuleTerm::term(iri(s, "linked")), RuleTerm::var(1)}};
  return {glass, sum};
}

TEST(Swrl, PrintsInProtegeSyntaxWithEachBuiltinAfterItsInputs) {
  Store store;
  const std::vector<SwrlRule> rules = sample_rules(store);
  EXPECT_EQ(to_protege_syntax(rules[0].rule, store.dictionary()),
            "has_Ba(?x, ?ba) ^ swrlb:lessThanOrEqual(?ba, 0.27) ^ has_Mg(?x, ?mg) ^ "
            "swrlb:greaterThan(?mg, 2.41) -> Tableware(?x)");
  EXPECT_EQ(to_protege_syntax(rules[1].rule, store.dictionary()),
            "next(?a, ?b) ^ weight(?a, ?va) ^ weight(?b, ?vb) ^ swrlb:add(?total, ?va, ?vb) -> "
            "pairWeight(?a, ?total) ^ linked(?a, ?b)");
}

void expect_round_trip(RdfSyntax syntax) {
  Store written;
  const std::vector<SwrlRule> rules = sample_rules(written);
  write_swrl_rules(written, Graph::kAsserted, rules, "urn:swrl:var#");
  const std::string text = write_rdf_string(written, Graph::kAsserted, syntax);
  Store read;
  read_rdf_string(read, Graph::kAsserted, text, syntax, "rules", "http://example.org/glass");
  const std::vector<SwrlRule> back = read_swrl_rules(read, Graph::kAsserted);
  ASSERT_EQ(back.size(), rules.size()) << text;
  for (std::size_t i = 0; i < rules.size(); ++i) {
    EXPECT_EQ(back[i].iri, rules[i].iri);
    EXPECT_EQ(back[i].label, rules[i].label);
    EXPECT_EQ(back[i].comment, rules[i].comment);
    EXPECT_EQ(back[i].enabled, rules[i].enabled);
    EXPECT_EQ(spelt(back[i].rule, read.dictionary()), spelt(rules[i].rule, written.dictionary()));
  }
}

TEST(Swrl, RoundTripsThroughTurtle) { expect_round_trip(RdfSyntax::kTurtle); }

TEST(Swrl, RoundTripsThroughRdfXml) { expect_round_trip(RdfSyntax::kRdfXml); }

// A rule's encoding is all that read_swrl_rules reads (a store of it alone gives the same rules)
// and nothing of the ontology: not the individuals a built-in or an atom names, nor the
// ontology's own lists or blank nodes.
TEST(Swrl, TheRulesEncodingIsWhatTheReaderReadsAndNoMore) {
  Store store = load(kProtegeRule + R"ttl(
:Tableware a owl:Class ; owl:disjointWith :Window .
:AllGlass owl:unionOf ( :Tableware :Window ) .
[] a owl:AllDifferent ; owl:distinctMembers ( :g1 :g2 ) .
:g1 :has_Ba "0.1"^^xsd:float .
:named a swrl:Imp ; rdfs:label "named" ;
  swrl:body ( [ a swrl:IndividualPropertyAtom ; swrl:propertyPredicate :next ;
                swrl:argument1 :x ; swrl:argument2 :g1 ]
              [ a swrl:BuiltinAtom ; swrl:builtin swrlb:equal ;
                swrl:arguments ( :x :g2 ) ] ) ;
  swrl:head ( [ a swrl:ClassAtom ; swrl:classPredicate :Window ; swrl:argument1 :x ] ) .
)ttl");
  const std::vector<Triple> encoding = swrl_rule_encoding(store, Graph::kAsserted);
  EXPECT_TRUE(std::is_sorted(encoding.begin(), encoding.end()));
  Store alone;
  Store rest;
  for (const Triple& t : store.triples(Graph::kAsserted)) {
    const bool in = std::binary_search(encoding.begin(), encoding.end(), t);
    const Dictionary& d = store.dictionary();
    (in ? alone : rest).add(Graph::kAsserted, d.term(t.s), d.term(t.p), d.term(t.o));
  }
  const std::vector<SwrlRule> from_all = read_swrl_rules(store, Graph::kAsserted);
  const std::vector<SwrlRule> from_encoding = read_swrl_rules(alone, Graph::kAsserted);
  ASSERT_EQ(from_encoding.size(), 2u);
  ASSERT_EQ(from_all.size(), 2u);
  for (std::size_t i = 0; i < from_all.size(); ++i) {
    EXPECT_EQ(spelt(from_encoding[i].rule, alone.dictionary()),
              spelt(from_all[i].rule, store.dictionary()));
    EXPECT_EQ(from_encoding[i].comment, from_all[i].comment);
  }
  EXPECT_TRUE(read_swrl_rules(rest, Graph::kAsserted).empty());
  // What stays: the three ontology statements, the union's list of two, the AllDifferent axiom
  // with its list of two, the individual's value, the property's declaration.
  EXPECT_EQ(rest.size(Graph::kAsserted), 3u + 5u + 6u + 1u);
  EXPECT_TRUE(rest.contains(Graph::kAsserted, Term::iri("http://example.org/glass#g1"),
                            Term::iri("http://example.org/glass#has_Ba"),
                            Term::literal("0.1", kXsdFloat)));
  EXPECT_TRUE(swrl_rule_encoding(rest, Graph::kAsserted).empty());
}

TEST(Swrl, WritesTheVocabularyProtegeWrites) {
  Store store;
  write_swrl_rules(store, Graph::kAsserted, sample_rules(store), "urn:swrl:var#");
  const auto has = [&store](const std::string& s, const std::string& p, const Term& o) {
    return store.contains(Graph::kAsserted, Term::iri(s), Term::iri(p), o);
  };
  const std::string rdf = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";
  const std::string swrl = kSwrl;
  EXPECT_TRUE(has("http://example.org/glass#rule_3", rdf + "type", Term::iri(swrl + "Imp")));
  EXPECT_TRUE(has("urn:swrl:var#ba", rdf + "type", Term::iri(swrl + "Variable")));
  // The OWL API 5 does not type built-ins swrl:Builtin; it types argument list nodes rdf:List.
  EXPECT_FALSE(
      has(std::string(kSwrlb) + "lessThanOrEqual", rdf + "type", Term::iri(swrl + "Builtin")));
  EXPECT_TRUE(has("http://example.org/glass#rule_3", std::string(kSwrla) + "isRuleEnabled",
                  Term::literal("true", kXsdBoolean)));
  EXPECT_TRUE(has("http://example.org/glass#sum", std::string(kSwrla) + "isRuleEnabled",
                  Term::literal("false", kXsdBoolean)));
  const TermId type = *store.dictionary().find(Term::iri(rdf + "type"));
  const auto count = [&](const std::string& cls) {
    return store
        .match(Graph::kAsserted, {kAnyTerm, type, *store.dictionary().find(Term::iri(swrl + cls))})
        .size();
  };
  EXPECT_EQ(count("AtomList"), 11u);               // list nodes: 4 + 1 of rule_3, 4 + 2 of sum
  EXPECT_EQ(count("DatavaluedPropertyAtom"), 5u);  // has_Ba, has_Mg, weight x2, pairWeight
  EXPECT_EQ(count("IndividualPropertyAtom"), 2u);  // next, linked
  EXPECT_EQ(count("BuiltinAtom"), 3u);
  EXPECT_EQ(count("ClassAtom"), 1u);
  const TermId list = *store.dictionary().find(Term::iri(rdf + "List"));
  EXPECT_EQ(store.match(Graph::kAsserted, {kAnyTerm, type, list}).size(), 7u);  // 2 + 2 + 3 args
}

TEST(Swrl, RefusesToWriteWhatSwrlCannotSay) {
  Store store;
  SwrlRule r;
  r.rule.name = "variable predicate";
  r.rule.variable_names = {"x", "p", "y"};
  r.rule.body = {{RuleTerm::var(0), RuleTerm::var(1), RuleTerm::var(2)}};
  r.rule.head = {{RuleTerm::var(2), RuleTerm::var(1), RuleTerm::var(0)}};
  try {
    write_swrl_rules(store, Graph::kAsserted, {r}, "urn:swrl:var#");
    FAIL() << "no error";
  } catch (const base::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'variable predicate'"));
  }
}

}  // namespace
}  // namespace faultbench::kb
