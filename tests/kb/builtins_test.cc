// The SWRL built-ins as the reasoner evaluates them (Pellet's semantics), each on hand-worked
// values, through rules added to a Reasoner.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "base/error.h"
#include "kb/internal/rule_text.h"
#include "kb/reasoner.h"

namespace faultbench::kb {
namespace {

const std::string kEx = "http://example.org/robot#";
const std::string kXsd = "http://www.w3.org/2001/XMLSchema#";

class BuiltinsTest : public ::testing::Test {
 protected:
  TermId ex(const std::string& local) { return store_.intern(Term::iri(kEx + local)); }
  TermId lit(const std::string& lexical, const char* datatype) {
    return store_.intern(Term::literal(lexical, datatype));
  }
  // Whether the rule "?x ex:a ?a . ?x ex:b ?b . <builtin> -> ?x rdf:type ex:Hit" concludes
  // for one individual with values a and b.
  bool holds(const std::string& builtin, TermId a, TermId b) {
    Store store;
    store.add(Graph::kAsserted,
              {store.intern(Term::iri(kEx + "x")), store.intern(Term::iri(kEx + "a")),
               store.intern(store_.dictionary().term(a))});
    store.add(Graph::kAsserted,
              {store.intern(Term::iri(kEx + "x")), store.intern(Term::iri(kEx + "b")),
               store.intern(store_.dictionary().term(b))});
    Reasoner reasoner(store);
    reasoner.add_rules({internal::parse_rule(
        store, "test", "?x ex:a ?a . ?x ex:b ?b . " + builtin + " -> ?x rdf:type ex:Hit")});
    reasoner.materialise();
    return store.contains(Graph::kInferred, Term::iri(kEx + "x"),
                          Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type"),
                          Term::iri(kEx + "Hit"));
  }
  // The value the binding built-in gives ?r from a and b, as its N-Triples form, or "" when the
  // built-in fails.
  std::string computed(const std::string& builtin, TermId a, TermId b) {
    Store store;
    const TermId x = store.intern(Term::iri(kEx + "x"));
    store.add(Graph::kAsserted,
              {x, store.intern(Term::iri(kEx + "a")), store.intern(store_.dictionary().term(a))});
    store.add(Graph::kAsserted,
              {x, store.intern(Term::iri(kEx + "b")), store.intern(store_.dictionary().term(b))});
    Reasoner reasoner(store);
    reasoner.add_rules({internal::parse_rule(
        store, "test", "?x ex:a ?a . ?x ex:b ?b . " + builtin + " -> ?x ex:r ?r")});
    reasoner.materialise();
    const auto found = store.match(Graph::kInferred,
                                   TriplePattern{x, store.intern(Term::iri(kEx + "r")), kAnyTerm});
    if (found.empty()) return "";
    EXPECT_EQ(found.size(), 1u);
    return to_ntriples(store.dictionary().term(found[0].o));
  }

  Store store_;  // holds the terms the tests write
};

std::string typed(const std::string& lexical, const std::string& local) {
  return "\"" + lexical + "\"^^<" + kXsd + local + ">";
}

TEST_F(BuiltinsTest, ComparesNumbersByValueAcrossDatatypes) {
  const TermId d027 = lit("0.27", kXsdDouble), i1 = lit("1", kXsdInteger);
  const TermId f1 = lit("1.0", kXsdFloat), dec05 = lit("0.5", kXsdDecimal);
  EXPECT_TRUE(holds("swrlb:lessThan ?a ?b", d027, i1));
  EXPECT_FALSE(holds("swrlb:lessThan ?a ?b", i1, d027));
  EXPECT_FALSE(holds("swrlb:lessThan ?a ?b", i1, f1));
  EXPECT_TRUE(holds("swrlb:lessThanOrEqual ?a ?b", i1, f1));
  EXPECT_TRUE(holds("swrlb:greaterThan ?a ?b", dec05, d027));
  EXPECT_TRUE(holds("swrlb:greaterThanOrEqual ?a ?b", f1, i1));
  EXPECT_FALSE(holds("swrlb:greaterThanOrEqual ?a ?b", d027, dec05));
  EXPECT_TRUE(holds("swrlb:equal ?a ?b", i1, f1));  // 1 = 1.0 by value
  EXPECT_FALSE(holds("swrlb:notEqual ?a ?b", i1, f1));
  EXPECT_TRUE(holds("swrlb:notEqual ?a ?b", i1, d027));
}

// Protégé users write xsd:int: "has_temp(?m, ?t) ^ swrlb:greaterThan(?t, 40) -> Hot(?m)" holds for
// 50 of every type derived from integer, and an integer out of its type's range is no number.
TEST_F(BuiltinsTest, ComparesEveryTypeDerivedFromIntegerAsAnInteger) {
  const TermId forty = lit("40", kXsdInteger);
  for (const char* type : {"int", "long", "short", "byte", "nonNegativeInteger", "positiveInteger",
                           "unsignedInt", "unsignedLong", "unsignedShort", "unsignedByte"}) {
    const std::string datatype = kXsd + type;
    const TermId fifty = lit("50", datatype.c_str());
    EXPECT_TRUE(holds("swrlb:greaterThan ?a ?b", fifty, forty)) << type;
    EXPECT_FALSE(holds("swrlb:lessThan ?a ?b", fifty, forty)) << type;
    EXPECT_TRUE(holds("swrlb:equal ?a ?b", fifty, lit("50.0", kXsdDecimal))) << type;
    EXPECT_EQ(computed("swrlb:add ?r ?a ?b", fifty, forty), typed("90", "integer")) << type;
  }
  const std::string byte = kXsd + "byte";
  EXPECT_FALSE(holds("swrlb:greaterThan ?a ?b", lit("300", byte.c_str()), forty));
}

// Integers and decimals compare exactly: 2^53 + 1 is not 2^53, 0.30000000000000001 not 0.3.
TEST_F(BuiltinsTest, ComparesIntegersAndDecimalsExactly) {
  const TermId two53 = lit("9007199254740992", kXsdInteger);
  const TermId two53_1 = lit("9007199254740993", kXsdInteger);
  EXPECT_TRUE(holds("swrlb:greaterThan ?a ?b", two53_1, two53));
  EXPECT_TRUE(holds("swrlb:notEqual ?a ?b", two53_1, two53));
  EXPECT_FALSE(
      holds("swrlb:equal ?a ?b", lit("0.3", kXsdDecimal), lit("0.30000000000000001", kXsdDecimal)));
  EXPECT_TRUE(holds("swrlb:lessThan ?a ?b", lit("0.3", kXsdDecimal),
                    lit("0.30000000000000001", kXsdDecimal)));
  // A double among them compares as doubles, as XPath promotes the decimal.
  EXPECT_TRUE(
      holds("swrlb:equal ?a ?b", lit("0.3", kXsdDouble), lit("0.30000000000000001", kXsdDecimal)));
}

TEST_F(BuiltinsTest, ComparesStringsLexicographicallyAndFailsOnMixedKinds) {
  const TermId abc = lit("abc", kXsdString), abd = lit("abd", kXsdString);
  const TermId one = lit("1", kXsdInteger), iri = ex("motor");
  EXPECT_TRUE(holds("swrlb:lessThan ?a ?b", abc, abd));
  EXPECT_FALSE(holds("swrlb:greaterThan ?a ?b", abc, abd));
  // A string and a number, or an IRI, cannot be ordered: neither < nor >= holds.
  EXPECT_FALSE(holds("swrlb:lessThan ?a ?b", abc, one));
  EXPECT_FALSE(holds("swrlb:greaterThanOrEqual ?a ?b", abc, one));
  EXPECT_FALSE(holds("swrlb:lessThan ?a ?b", iri, one));
  // An ill-typed number is no number: the comparison fails rather than erring.
  EXPECT_FALSE(holds("swrlb:lessThan ?a ?b", lit("abc", kXsdDouble), one));
}

TEST_F(BuiltinsTest, EqualOnNonNumbersComparesTerms) {
  const TermId motor = ex("motor"), wheel = ex("wheel"), s = lit("motor", kXsdString);
  EXPECT_TRUE(holds("swrlb:equal ?a ?b", motor, motor));
  EXPECT_FALSE(holds("swrlb:equal ?a ?b", motor, wheel));
  EXPECT_TRUE(holds("swrlb:notEqual ?a ?b", motor, s));
  EXPECT_FALSE(holds("swrlb:notEqual ?a ?b", s, s));
}

TEST_F(BuiltinsTest, ArithmeticBindsTheWidestTypeInCanonicalForm) {
  const TermId i2 = lit("2", kXsdInteger), i3 = lit("03", kXsdInteger);
  const TermId dec = lit("1.50", kXsdDecimal), f = lit("0.5", kXsdFloat);
  const TermId d = lit("2.5", kXsdDouble), zero = lit("0", kXsdInteger);
  EXPECT_EQ(computed("swrlb:add ?r ?a ?b", i2, i3), typed("5", "integer"));
  EXPECT_EQ(computed("swrlb:add ?r ?a ?b", i2, dec), typed("3.5", "decimal"));
  EXPECT_EQ(computed("swrlb:add ?r ?a ?b", dec, f), typed("2", "float"));
  EXPECT_EQ(computed("swrlb:subtract ?r ?a ?b", i2, i3), typed("-1", "integer"));
  EXPECT_EQ(computed("swrlb:subtract ?r ?a ?b", f, d), typed("-2", "double"));
  EXPECT_EQ(computed("swrlb:multiply ?r ?a ?b", i3, d), typed("7.5", "double"));
  EXPECT_EQ(computed("swrlb:multiply ?r ?a ?b", dec, i2), typed("3.0", "decimal"));
  EXPECT_EQ(computed("swrlb:divide ?r ?a ?b", i3, i2), typed("1.5", "decimal"));
  EXPECT_EQ(computed("swrlb:divide ?r ?a ?b", d, f), typed("5", "double"));
  EXPECT_EQ(computed("swrlb:divide ?r ?a ?b", i2, zero), "");  // an integer by zero: fails
  EXPECT_EQ(computed("swrlb:divide ?r ?a ?b", d, zero), typed("INF", "double"));  // XPath
  EXPECT_EQ(computed("swrlb:abs ?r ?a", lit("-2.5", kXsdDouble), zero), typed("2.5", "double"));
  EXPECT_EQ(computed("swrlb:add ?r ?a ?b", i2, lit("x", kXsdString)), "");  // not a number
}

TEST_F(BuiltinsTest, ArithmeticWithABoundResultTestsIt) {
  const TermId i2 = lit("2", kXsdInteger), i3 = lit("3", kXsdInteger);
  EXPECT_TRUE(holds("swrlb:add \"5.0\"^^xsd:double ?a ?b", i2, i3));
  EXPECT_FALSE(holds("swrlb:add \"6\"^^xsd:integer ?a ?b", i2, i3));
  EXPECT_TRUE(holds("swrlb:multiply \"6\"^^xsd:integer ?a ?b", i2, i3));
  EXPECT_TRUE(holds("swrlb:subtract ?b ?b \"0\"^^xsd:integer", i2, i3));
  EXPECT_TRUE(holds("swrlb:abs ?b \"-3\"^^xsd:integer", i2, i3));
  EXPECT_FALSE(holds("swrlb:abs ?a \"-3\"^^xsd:integer", i2, i3));
  EXPECT_FALSE(holds("swrlb:divide ?a ?b \"0\"^^xsd:integer", i2, i3));
}

// The rest of the SWRL math built-ins, after XPath's op:numeric-* and fn: functions.
TEST_F(BuiltinsTest, MathBuiltinsFollowXPath) {
  const TermId i7 = lit("7", kXsdInteger), i2 = lit("2", kXsdInteger);
  const TermId neg7 = lit("-7", kXsdInteger), zero = lit("0", kXsdInteger);
  const TermId half = lit("2.5", kXsdDecimal), neg_half = lit("-2.5", kXsdDecimal);
  const TermId d = lit("3.14159", kXsdDouble), minus_one = lit("-1", kXsdInteger);
  EXPECT_EQ(computed("swrlb:integerDivide ?r ?a ?b", i7, i2), typed("3", "integer"));
  EXPECT_EQ(computed("swrlb:integerDivide ?r ?a ?b", neg7, i2), typed("-3", "integer"));
  EXPECT_EQ(computed("swrlb:integerDivide ?r ?a ?b", half, lit("0.5", kXsdDecimal)),
            typed("5", "integer"));
  EXPECT_EQ(computed("swrlb:integerDivide ?r ?a ?b", i7, zero), "");
  EXPECT_EQ(computed("swrlb:mod ?r ?a ?b", i7, i2), typed("1", "integer"));
  EXPECT_EQ(computed("swrlb:mod ?r ?a ?b", neg7, i2), typed("-1", "integer"));  // dividend's sign
  EXPECT_EQ(computed("swrlb:mod ?r ?a ?b", i7, zero), "");
  EXPECT_EQ(computed("swrlb:pow ?r ?a ?b", i2, lit("10", kXsdInteger)), typed("1024", "integer"));
  EXPECT_EQ(computed("swrlb:pow ?r ?a ?b", i2, minus_one), typed("0.5", "decimal"));
  EXPECT_EQ(computed("swrlb:unaryMinus ?r ?a", i7, zero), typed("-7", "integer"));
  EXPECT_EQ(computed("swrlb:unaryPlus ?r ?a", half, zero), typed("2.5", "decimal"));
  EXPECT_EQ(computed("swrlb:ceiling ?r ?a", lit("2.1", kXsdDecimal), zero),
            typed("3.0", "decimal"));
  EXPECT_EQ(computed("swrlb:floor ?r ?a", lit("-2.1", kXsdDouble), zero), typed("-3", "double"));
  EXPECT_EQ(computed("swrlb:round ?r ?a", half, zero), typed("3.0", "decimal"));
  EXPECT_EQ(computed("swrlb:round ?r ?a", neg_half, zero), typed("-2.0", "decimal"));  // half up
  EXPECT_EQ(computed("swrlb:roundHalfToEven ?r ?a", half, zero), typed("2.0", "decimal"));
  EXPECT_EQ(computed("swrlb:roundHalfToEven ?r ?a ?b", d, i2), typed("3.14", "double"));
  EXPECT_EQ(computed("swrlb:sin ?r ?a", zero, zero), typed("0", "double"));
  EXPECT_EQ(computed("swrlb:cos ?r ?a", zero, zero), typed("1", "double"));
  EXPECT_EQ(computed("swrlb:tan ?r ?a", zero, zero), typed("0", "double"));
  EXPECT_EQ(computed("swrlb:booleanNot ?r ?a", lit("true", kXsdBoolean), zero),
            typed("false", "boolean"));
  EXPECT_EQ(computed("swrlb:booleanNot ?r ?a", lit("0", kXsdBoolean), zero),
            typed("true", "boolean"));
  EXPECT_EQ(computed("swrlb:booleanNot ?r ?a", i7, zero), "");       // not a boolean
  EXPECT_TRUE(holds("swrlb:mod \"1\"^^xsd:integer ?a ?b", i7, i2));  // a bound result is tested
  EXPECT_FALSE(holds("swrlb:mod \"2\"^^xsd:integer ?a ?b", i7, i2));
}

// Integers and decimals are computed exactly (XPath's xs:integer and xs:decimal arithmetic),
// where doubles would round: two ROS stamps in nanoseconds, 0.1 + 0.2, a half at 2.675.
TEST_F(BuiltinsTest, IntegerAndDecimalArithmeticIsExact) {
  const auto integer = [&](const char* v) { return lit(v, kXsdInteger); };
  const auto decimal = [&](const char* v) { return lit(v, kXsdDecimal); };
  const TermId zero = integer("0");
  EXPECT_EQ(computed("swrlb:subtract ?r ?a ?b", integer("1735000000123456789"),
                     integer("1735000000000000000")),
            typed("123456789", "integer"));  // doubles: 123456768
  EXPECT_EQ(computed("swrlb:add ?r ?a ?b", decimal("0.1"), decimal("0.2")),
            typed("0.3", "decimal"));
  EXPECT_EQ(computed("swrlb:multiply ?r ?a ?b", integer("9007199254740993"), integer("3")),
            typed("27021597764222979", "integer"));
  EXPECT_EQ(computed("swrlb:divide ?r ?a ?b", integer("1"), integer("3")),
            typed("0.333333333333333333", "decimal"));  // 18 fraction digits, truncated
  EXPECT_EQ(computed("swrlb:integerDivide ?r ?a ?b", integer("9007199254740993"), integer("2")),
            typed("4503599627370496", "integer"));
  EXPECT_EQ(computed("swrlb:mod ?r ?a ?b", decimal("7.5"), integer("2")), typed("1.5", "decimal"));
  EXPECT_EQ(computed("swrlb:roundHalfToEven ?r ?a ?b", decimal("2.675"), integer("2")),
            typed("2.68", "decimal"));  // doubles: 2.67, 2.675 being 2.67499...
  EXPECT_EQ(computed("swrlb:roundHalfToEven ?r ?a ?b", integer("12450"), integer("-2")),
            typed("12400", "integer"));
  EXPECT_EQ(computed("swrlb:pow ?r ?a ?b", integer("10"), integer("20")),
            typed("100000000000000000000", "integer"));
  EXPECT_EQ(computed("swrlb:floor ?r ?a", decimal("-1.5"), zero), typed("-2.0", "decimal"));
  // A bound result is tested by value: 0.30 is 0.3.
  EXPECT_TRUE(holds("swrlb:add \"0.30\"^^xsd:decimal ?a ?b", decimal("0.1"), decimal("0.2")));
}

// Every built-in has one name, and the name leads back to it.
TEST_F(BuiltinsTest, EachBuiltinHasItsOwnName) {
  std::set<std::string> names;
  for (int op = 0; op <= static_cast<int>(Builtin::kIllTypedLiteral); ++op) {
    const auto b = static_cast<Builtin>(op);
    const std::string name(builtin_name(b));
    EXPECT_TRUE(names.insert(name).second) << name;
    EXPECT_EQ(builtin_named(name), b) << name;
  }
  EXPECT_EQ(names.count("swrlb:stringConcat"), 1u);
  EXPECT_FALSE(builtin_named("swrlb:hotterThan").has_value());
}

TEST_F(BuiltinsTest, RuleWithAnUnboundHeadVariableIsRejectedByName) {
  Store store;
  Reasoner reasoner(store);
  DatalogRule rule;
  rule.name = "has_Ba_rule";
  rule.variable_names = {"x", "y"};
  rule.body = {{RuleTerm::var(0), RuleTerm::term(store.intern(Term::iri(kEx + "p"))),
                RuleTerm::term(store.intern(Term::iri(kEx + "o")))}};
  rule.head = {
      {RuleTerm::var(1), RuleTerm::term(store.intern(Term::iri(kEx + "p"))), RuleTerm::var(0)}};
  try {
    reasoner.add_rules({rule});
    FAIL() << "an unsafe rule was accepted";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has_Ba_rule"), std::string::npos) << e.what();
  }
}

TEST_F(BuiltinsTest, SwrlRuleConclusionsChainWithOwlRulesAndAreExplained) {
  Store store;
  const TermId x = store.intern(Term::iri(kEx + "glass1"));
  store.add(Graph::kAsserted, {x, store.intern(Term::iri(kEx + "has_Ba")),
                               store.intern(Term::literal("0.1", kXsdFloat))});
  store.add(Graph::kAsserted,
            {store.intern(Term::iri(kEx + "Tableware")),
             store.intern(Term::iri("http://www.w3.org/2000/01/rdf-schema#subClassOf")),
             store.intern(Term::iri(kEx + "Glass"))});
  Reasoner reasoner(store);
  reasoner.add_rules({internal::parse_rule(
      store, "leaf-3",
      "?x ex:has_Ba ?ba . swrlb:lessThanOrEqual ?ba \"0.27\"^^xsd:double -> ?x rdf:type "
      "ex:Tableware")});
  reasoner.materialise();
  const TermId type = store.intern(Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type"));
  const Triple tableware{x, type, store.intern(Term::iri(kEx + "Tableware"))};
  const Triple glass{x, type, store.intern(Term::iri(kEx + "Glass"))};
  ASSERT_TRUE(store.contains(Graph::kInferred, tableware));
  ASSERT_TRUE(store.contains(Graph::kInferred, glass));
  EXPECT_EQ(reasoner.explain(tableware)->rule, "leaf-3");
  EXPECT_EQ(reasoner.explain(glass)->rule, "cax-sco");
  EXPECT_EQ(reasoner.explain(glass)->premises[1], tableware);
}

}  // namespace
}  // namespace faultbench::kb
