#include "experiments/glass_ontology.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "kb/rdf_io.h"
#include "ml/arff.h"

namespace faultbench::experiments {
namespace {

const std::string kRdf = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";
const std::string kRdfs = "http://www.w3.org/2000/01/rdf-schema#";
const std::string kNs = kGlassNs;

ml::Dataset glass() { return ml::read_arff(FAULTBENCH_SOURCE_DIR "/ml/data/glass.arff"); }

bool has(const kb::Store& s, const std::string& subject, const std::string& p,
         const std::string& o) {
  return s.contains(kb::Graph::kAsserted, kb::Term::iri(subject), kb::Term::iri(p),
                    kb::Term::iri(o));
}

TEST(GlassOntology, GlassTypesFormTheWindowHierarchy) {
  kb::Store store;
  add_glass_ontology(store, kb::Graph::kAsserted, glass());
  const std::string sco = kRdfs + "subClassOf";
  EXPECT_TRUE(has(store, kNs + "WindowGlass", sco, kNs + "Glass"));
  EXPECT_TRUE(has(store, kNs + "NonWindowGlass", sco, kNs + "Glass"));
  for (const char* window :
       {"build wind float", "build wind non-float", "vehic wind float", "vehic wind non-float"}) {
    EXPECT_TRUE(has(store, glass_class_iri(window), sco, kNs + "WindowGlass")) << window;
  }
  for (const char* other : {"containers", "tableware", "headlamps"}) {
    EXPECT_TRUE(has(store, glass_class_iri(other), sco, kNs + "NonWindowGlass")) << other;
  }
  EXPECT_EQ(glass_class_iri("build wind non-float"), kNs + "build_wind_non-float");
  EXPECT_TRUE(store.contains(
      kb::Graph::kAsserted, kb::Term::iri(glass_class_iri("vehic wind float")),
      kb::Term::iri(kRdfs + "label"), kb::Term::literal("vehicle windows float processed")));
}

TEST(GlassOntology, AttributesAreFloatSubPropertiesOfHasValue) {
  kb::Store store;
  add_glass_ontology(store, kb::Graph::kAsserted, glass());
  const std::string xsd_float = kb::kXsdFloat;
  EXPECT_TRUE(has(store, kNs + "has_value", kRdfs + "range", xsd_float));
  for (const char* a : {"RI", "Na", "Mg", "Al", "Si", "K", "Ca", "Ba", "Fe"}) {
    EXPECT_TRUE(has(store, glass_property_iri(a), kRdfs + "subPropertyOf", kNs + "has_value")) << a;
    EXPECT_TRUE(has(store, glass_property_iri(a), kRdfs + "range", xsd_float)) << a;
  }
  EXPECT_FALSE(has(store, glass_property_iri("Type"), kRdfs + "subPropertyOf", kNs + "has_value"));
}

TEST(GlassOntology, EachSampleIsAnIndividualWithItsExactValues) {
  const ml::Dataset data = glass();
  kb::Store store;
  const std::vector<kb::TermId> samples = populate_glass(store, kb::Graph::kAsserted, data);
  ASSERT_EQ(samples.size(), 214u);
  EXPECT_EQ(store.dictionary().term(samples[0]), kb::Term::iri(kNs + "glass_1"));
  for (std::size_t row : {0u, 100u, 213u}) {
    for (std::size_t a = 0; a + 1 < data.num_attributes(); ++a) {
      const kb::TermId p =
          *store.dictionary().find(kb::Term::iri(glass_property_iri(data.attributes[a].name)));
      const auto values = store.match(kb::Graph::kAsserted, {samples[row], p, kb::kAnyTerm});
      ASSERT_EQ(values.size(), 1u);
      const kb::Term& literal = store.dictionary().term(values[0].o);
      EXPECT_EQ(literal.datatype, kb::kXsdFloat);
      EXPECT_EQ(*kb::numeric_value(literal), data.rows[row][a]);
    }
  }
  // The recorded class is not told to the knowledge base.
  EXPECT_FALSE(store.dictionary().find(kb::Term::iri(glass_class_iri("tableware"))).has_value());
}

TEST(GlassOntology, WritesTurtleAndRdfXmlThatReadBack) {
  kb::Store store;
  add_glass_ontology(store, kb::Graph::kAsserted, glass());
  populate_glass(store, kb::Graph::kAsserted, glass());
  for (kb::RdfSyntax syntax : {kb::RdfSyntax::kTurtle, kb::RdfSyntax::kRdfXml}) {
    const std::string text =
        kb::write_rdf_string(store, kb::Graph::kAsserted, syntax, glass_prefixes());
    kb::Store back;
    kb::read_rdf_string(back, kb::Graph::kAsserted, text, syntax, "glass", kNs);
    EXPECT_EQ(back.size(kb::Graph::kAsserted), store.size(kb::Graph::kAsserted));
  }
}

}  // namespace
}  // namespace faultbench::experiments
