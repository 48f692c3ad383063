// Protégé's XML catalog: one entry per ontology file, its IRI to the file beside the catalog.

#include "kb/ontology_catalog.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/file_bytes.h"
#include "kb/rdf_io.h"

namespace faultbench::kb {
namespace {

namespace fs = std::filesystem;

const std::string kShipped = FAULTBENCH_SOURCE_DIR "/kb/ontologies/";

// The catalog shipped beside the ontologies is the one their declarations give, so that an
// ontology renamed or added without its catalog entry fails here.
TEST(OntologyCatalog, TheShippedCatalogIsTheOneItsFilesDeclare) {
  EXPECT_EQ(base::read_file_bytes(kShipped + kCatalogFileName),
            xml_catalog({kShipped + "jackal.ttl", kShipped + "jackal_features.ttl",
                         kShipped + "expert_rules.ttl"}));
  EXPECT_EQ(ontology_iri(kShipped + "expert_rules.ttl"),
            "http://faultbench.org/ontology/jackal/expert");
}

TEST(OntologyCatalog, AFileOfNoOntologyHasNoEntryOneOfTwoIsRefusedAndNamesAreEscaped) {
  const fs::path dir =
      fs::temp_directory_path() / ("faultbench_catalog_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string none = (dir / "plain.ttl").string(), two = (dir / "two.ttl").string(),
                    odd = (dir / "a&b.ttl").string();
  base::write_file_bytes(none, "<http://e.org/a> <http://e.org/b> <http://e.org/c> .\n");
  base::write_file_bytes(two,
                         "<http://e.org/x> a <http://www.w3.org/2002/07/owl#Ontology> .\n"
                         "<http://e.org/y> a <http://www.w3.org/2002/07/owl#Ontology> .\n");
  base::write_file_bytes(odd,
                         "<http://e.org/o?a=1&b=2> a <http://www.w3.org/2002/07/owl#Ontology> .\n");
  EXPECT_EQ(ontology_iri(none), std::nullopt);
  EXPECT_EQ(xml_catalog({none, odd}),
            "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n"
            "<catalog prefer=\"public\" xmlns=\"urn:oasis:names:tc:entity:xmlns:xml:catalog\">\n"
            "  <uri name=\"http://e.org/o?a=1&amp;b=2\" uri=\"a&amp;b.ttl\"/>\n"
            "</catalog>\n");
  try {
    xml_catalog({two});
    ADD_FAILURE() << "two ontologies in one file were taken";
  } catch (const base::InputError& e) {
    EXPECT_EQ(std::string(e.what()), two +
                                         ": declares 2 ontologies (http://e.org/x, "
                                         "http://e.org/y); one file holds one ontology");
  }
  fs::remove_all(dir);
}

// The shipped expert rules with what they import, through kb/ontologies/catalog-v001.xml.
TEST(OntologyCatalog, TheShippedRulesReadWithTheirImportsThroughTheirCatalog) {
  Store store;
  const OntologyClosure c =
      read_ontology_closure(store, Graph::kAsserted, kShipped + "expert_rules.ttl");
  ASSERT_EQ(c.files.size(), 3u);
  EXPECT_EQ(c.files[0], kShipped + "expert_rules.ttl");
  EXPECT_EQ(fs::path(c.files[1]).filename(), "jackal_features.ttl");
  EXPECT_EQ(fs::path(c.files[2]).filename(), "jackal.ttl");
  EXPECT_TRUE(c.unresolved.empty());
  Store jackal;
  read_rdf_file(jackal, Graph::kAsserted, kShipped + "jackal.ttl");
  EXPECT_GT(store.size(Graph::kAsserted), jackal.size(Graph::kAsserted));
}

class CatalogFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("faultbench_catalog_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "sub");
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    base::write_file_bytes(dir_ / name, text);
    return (dir_ / name).string();
  }
  fs::path dir_;
};

// As Protégé writes a catalog: entries inside a <group>, a file: URI; an import cycle is read
// once, an IRI no entry maps is listed and not fetched.
TEST_F(CatalogFiles, NestedEntriesCyclesAndAnUnresolvedImport) {
  const std::string owl = "<http://www.w3.org/2002/07/owl#";
  const std::string a =
      write("a.ttl", "<http://e.org/a> a " + owl + "Ontology> ; " + owl +
                         "imports> <http://e.org/b> , <http://e.org/missing> .\n");
  write("sub/b.ttl", "<http://e.org/b> a " + owl + "Ontology> ; " + owl +
                         "imports> <http://e.org/a> .\n<http://e.org/x> <http://e.org/p> 1 .\n");
  write("catalog-v001.xml",
        "<?xml version=\"1.0\"?>\n<catalog prefer=\"public\" "
        "xmlns=\"urn:oasis:names:tc:entity:xmlns:xml:catalog\">\n"
        "  <group id=\"Folder Repository\" xml:base=\"\">\n"
        "    <uri id=\"Automatically generated entry\" name=\"http://e.org/b\" "
        "uri=\"file:sub/b.ttl\"/>\n  </group>\n</catalog>\n");
  EXPECT_EQ(
      read_xml_catalog((dir_ / "catalog-v001.xml").string()),
      (std::map<std::string, std::string>{{"http://e.org/b", (dir_ / "sub/b.ttl").string()}}));
  Store store;
  const OntologyClosure c = read_ontology_closure(store, Graph::kAsserted, a);
  ASSERT_EQ(c.files.size(), 2u);
  EXPECT_EQ(c.files[1], (dir_ / "sub/b.ttl").string());
  EXPECT_EQ(c.unresolved, std::vector<std::string>{"http://e.org/missing"});
  EXPECT_TRUE(store.contains(Graph::kAsserted, Term::iri("http://e.org/x"),
                             Term::iri("http://e.org/p"),
                             Term::literal("1", "http://www.w3.org/2001/XMLSchema#integer")));
}

TEST_F(CatalogFiles, ABrokenCatalogIsRefusedNamingTheFileAndLine) {
  const std::string half = write("half.xml",
                                 "<catalog xmlns=\"urn:oasis:names:tc:entity:xmlns:xml:catalog\">\n"
                                 "<uri name=\"http://e.org/b\"/>\n</catalog>\n");
  const std::string other = write("other.xml", "<catalog><uri name=\"a\" uri=\"b\"/></catalog>\n");
  const std::string bad =
      write("bad.xml", "<catalog xmlns=\"urn:oasis:names:tc:entity:xmlns:xml:catalog\">\n<uri\n");
  const auto refusal = [](const std::string& path) -> std::string {
    try {
      read_xml_catalog(path);
    } catch (const base::InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(refusal(half), half + ":2: a catalog <uri> needs both its name and its uri");
  EXPECT_EQ(refusal(other), other +
                                ": not an XML catalog: the root element is not <catalog> of "
                                "urn:oasis:names:tc:entity:xmlns:xml:catalog");
  EXPECT_EQ(refusal(bad).rfind(bad + ":3: not an XML catalog: ", 0), 0u) << refusal(bad);
}

}  // namespace
}  // namespace faultbench::kb
