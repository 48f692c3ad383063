#include "kb/rdf_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include "base/error.h"

namespace faultbench::kb {
namespace {

constexpr const char* kRobotTurtle = R"(@prefix ex: <http://example.org/robot#> .
@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .
@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .

ex:left_motor a ex:Motor ;
  rdfs:label "left motor" , "moteur gauche"@fr ;
  ex:temperature "41.5"^^xsd:double ;
  ex:rated "80.0"^^xsd:float ;
  ex:poles 8 ;
  ex:enabled true ;
  ex:since "2026-12-13T17:00:00Z"^^xsd:dateTime ;
  ex:serial "A-7"^^ex:SerialCode ;
  ex:note """two
lines with "quotes" inside""" ;
  ex:reading _:r1 .
_:r1 ex:id "r1" ; ex:value "1.0E2"^^xsd:double ; ex:next _:r2 .
_:r2 ex:id "r2" ; ex:value "-0.5"^^xsd:decimal .
[ ex:id "anon" ; ex:about ex:left_motor ] .
<relative> ex:id "rel" .
)";

// The graph as N-Triples lines, each blank node named by its ex:id value, so two graphs compare
// equal exactly when they are isomorphic (every blank node of the test data has an ex:id).
std::set<std::string> canonical(const Store& store, Graph graph) {
  const Dictionary& d = store.dictionary();
  const auto id_iri = d.find(Term::iri("http://example.org/robot#id"));
  std::map<TermId, std::string> blank_names;
  if (id_iri) {
    for (const Triple& t : store.match(graph, TriplePattern{kAnyTerm, *id_iri, kAnyTerm})) {
      if (d.term(t.s).is_blank()) blank_names[t.s] = "_:" + d.term(t.o).value;
    }
  }
  const auto name = [&](TermId id) {
    if (!d.term(id).is_blank()) return to_ntriples(d.term(id));
    const auto it = blank_names.find(id);
    EXPECT_NE(it, blank_names.end()) << "blank node without ex:id";
    return it == blank_names.end() ? std::string("_:?") : it->second;
  };
  std::set<std::string> lines;
  for (const Triple& t : store.triples(graph)) {
    lines.insert(name(t.s) + " " + name(t.p) + " " + name(t.o) + " .");
  }
  return lines;
}

const std::vector<Prefix> kPrefixes = {{"ex", "http://example.org/robot#"},
                                       {"xsd", "http://www.w3.org/2001/XMLSchema#"},
                                       {"rdfs", "http://www.w3.org/2000/01/rdf-schema#"}};

TEST(RdfIo, ReadsTurtleWithEveryKindOfTerm) {
  Store store;
  const std::size_t added = read_rdf_string(store, Graph::kAsserted, kRobotTurtle,
                                            RdfSyntax::kTurtle, "robot.ttl", "http://base/");
  EXPECT_EQ(added, 19u);
  const Term motor = Term::iri("http://example.org/robot#left_motor");
  const auto ex = [](const std::string& local) {
    return Term::iri("http://example.org/robot#" + local);
  };
  EXPECT_TRUE(store.contains(Graph::kAsserted, motor, ex("temperature"),
                             Term::literal("41.5", kXsdDouble)));
  EXPECT_TRUE(
      store.contains(Graph::kAsserted, motor, ex("rated"), Term::literal("80.0", kXsdFloat)));
  EXPECT_TRUE(
      store.contains(Graph::kAsserted, motor, ex("poles"), Term::literal("8", kXsdInteger)));
  EXPECT_TRUE(
      store.contains(Graph::kAsserted, motor, ex("enabled"), Term::literal("true", kXsdBoolean)));
  EXPECT_TRUE(store.contains(Graph::kAsserted, motor, ex("since"),
                             Term::literal("2026-12-13T17:00:00Z", kXsdDateTime)));
  EXPECT_TRUE(store.contains(Graph::kAsserted, motor, ex("serial"),
                             Term::literal("A-7", "http://example.org/robot#SerialCode")));
  EXPECT_TRUE(store.contains(Graph::kAsserted, motor,
                             Term::iri("http://www.w3.org/2000/01/rdf-schema#label"),
                             Term::lang_literal("moteur gauche", "fr")));
  EXPECT_TRUE(store.contains(Graph::kAsserted, motor, ex("note"),
                             Term::literal("two\nlines with \"quotes\" inside")));
  EXPECT_TRUE(store.contains(Graph::kAsserted, Term::iri("http://base/relative"), ex("id"),
                             Term::literal("rel")));
  EXPECT_EQ(store.size(Graph::kInferred), 0u);
}

TEST(RdfIo, GivesEachFileItsOwnBlankNodes) {
  Store store;
  const char* text = "_:x <urn:p> \"1\" .\n";
  read_rdf_string(store, Graph::kAsserted, text, RdfSyntax::kNTriples, "a.nt", "urn:a");
  read_rdf_string(store, Graph::kAsserted, text, RdfSyntax::kNTriples, "b.nt", "urn:b");
  EXPECT_EQ(store.size(Graph::kAsserted), 2u);
}

TEST(RdfIo, RoundTripsTurtleThroughRdfXmlWithoutLoss) {
  Store original;
  read_rdf_string(original, Graph::kAsserted, kRobotTurtle, RdfSyntax::kTurtle, "robot.ttl",
                  "http://base/");
  const std::string xml =
      write_rdf_string(original, Graph::kAsserted, RdfSyntax::kRdfXml, kPrefixes);
  Store from_xml;
  read_rdf_string(from_xml, Graph::kAsserted, xml, RdfSyntax::kRdfXml, "robot.rdf", "http://x/");
  EXPECT_EQ(canonical(from_xml, Graph::kAsserted), canonical(original, Graph::kAsserted)) << xml;

  const std::string turtle =
      write_rdf_string(from_xml, Graph::kAsserted, RdfSyntax::kTurtle, kPrefixes);
  Store back;
  read_rdf_string(back, Graph::kAsserted, turtle, RdfSyntax::kTurtle, "back.ttl", "http://y/");
  EXPECT_EQ(canonical(back, Graph::kAsserted), canonical(original, Graph::kAsserted)) << turtle;

  const std::string ntriples = write_rdf_string(back, Graph::kAsserted, RdfSyntax::kNTriples);
  Store from_nt;
  read_rdf_string(from_nt, Graph::kAsserted, ntriples, RdfSyntax::kNTriples, "back.nt",
                  "http://z/");
  EXPECT_EQ(canonical(from_nt, Graph::kAsserted), canonical(original, Graph::kAsserted));
}

// Raptor is fed in 64 KiB pieces (libxml2 rejects one huge push): terms cut at a piece
// boundary must still arrive whole.
TEST(RdfIo, ReadsRdfXmlMuchLargerThanOnePiece) {
  Store store;
  for (int i = 0; i < 4000; ++i) {
    const Term obs =
        Term::iri(std::string("http://example.org/robot#obs").append(std::to_string(i)));
    store.add(Graph::kAsserted, obs, Term::iri("http://example.org/robot#value"),
              Term::literal(std::to_string(i * 0.25), kXsdDouble));
    store.add(Graph::kAsserted, obs, Term::iri("http://example.org/robot#label"),
              Term::lang_literal(std::string("reading ").append(std::to_string(i)), "en"));
  }
  const std::string xml = write_rdf_string(store, Graph::kAsserted, RdfSyntax::kRdfXml, kPrefixes);
  ASSERT_GT(xml.size(), 4u * 64 * 1024);
  Store back;
  EXPECT_EQ(read_rdf_string(back, Graph::kAsserted, xml, RdfSyntax::kRdfXml, "big.rdf", "urn:x"),
            8000u);
  EXPECT_EQ(canonical(back, Graph::kAsserted), canonical(store, Graph::kAsserted));
}

TEST(RdfIo, SavesAndReloadsOneGraphThroughAFile) {
  Store store;
  store.add(Graph::kAsserted, Term::iri("urn:a"), Term::iri("urn:p"), Term::iri("urn:b"));
  store.add(Graph::kLive, Term::iri("urn:a"), Term::iri("urn:t"), Term::literal("3.5", kXsdDouble));
  const auto dir = std::filesystem::temp_directory_path() / "faultbench_kb_rdf_io_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "live.ttl").string();
  write_rdf_file(store, Graph::kLive, path, RdfSyntax::kTurtle);
  Store reloaded;
  EXPECT_EQ(read_rdf_file(reloaded, Graph::kAsserted, path), 1u);
  EXPECT_TRUE(reloaded.contains(Graph::kAsserted, Term::iri("urn:a"), Term::iri("urn:t"),
                                Term::literal("3.5", kXsdDouble)));
  std::filesystem::remove_all(dir);
}

// The message of the InputError `read` throws, or "" when it throws none.
template <typename F>
std::string error_of(F read) {
  try {
    read();
  } catch (const base::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RdfIo, NamesFileAndLineOfMalformedTurtle) {
  Store store;
  const std::string message = error_of([&] {
    read_rdf_string(store, Graph::kAsserted,
                    "@prefix ex: <urn:ex#> .\nex:a ex:b ex:c .\nex:a ex:b .\n", RdfSyntax::kTurtle,
                    "bad.ttl", "urn:base");
  });
  EXPECT_THAT(message, ::testing::StartsWith("bad.ttl:3:")) << message;
  const std::string undefined = error_of([&] {
    read_rdf_string(
        store, Graph::kAsserted,
        "@prefix ex: <urn:ex#> .\nex:a ex:b ex:c .\n\nex:d nope:p ex:e .\nex:f ex:g ex:h .\n",
        RdfSyntax::kTurtle, "prefix.ttl", "urn:base");
  });
  EXPECT_THAT(undefined, ::testing::StartsWith("prefix.ttl:4: undefined prefix")) << undefined;
}

// "\uD800" escapes half a surrogate pair, no character: Serd passes it on as bytes that are not
// UTF-8, which JSON and the RDF/XML writer then cannot take. It is refused, with its line.
TEST(RdfIo, RefusesALiteralThatIsNotUnicodeNamingItsLine) {
  for (const char* bad : {"\"x\\uD800y\"", "\"\\uDFFF\"@en", "\"\\u0000\""}) {
    Store store;
    const std::string message = error_of([&] {
      read_rdf_string(
          store, Graph::kAsserted,
          std::string("@prefix ex: <urn:ex#> .\nex:a ex:b ex:c .\nex:a ex:p ") + bad + " .\n",
          RdfSyntax::kTurtle, "surrogate.ttl", "urn:base");
    });
    EXPECT_THAT(message, ::testing::StartsWith("surrogate.ttl:3: literal '")) << message;
    EXPECT_THAT(message, ::testing::HasSubstr("not valid UTF-8")) << message;
  }
  Store store;
  read_rdf_string(store, Graph::kAsserted, "<urn:a> <urn:p> \"\\u00fc \\U0001F600\" .\n",
                  RdfSyntax::kTurtle, "fine.ttl", "urn:base");
  EXPECT_TRUE(store.contains(Graph::kAsserted, Term::iri("urn:a"), Term::iri("urn:p"),
                             Term::literal("\xc3\xbc \xf0\x9f\x98\x80")));
}

// Serd reads nested collections and blank nodes by recursion: 40,000 levels overflowed its
// stack. Past kMaxTurtleNesting the text is refused, naming where; up to it, it is read.
TEST(RdfIo, RefusesTurtleNestedDeeperThanTheLimitAndReadsItUpToIt) {
  const auto nested = [](int depth, bool collections) {
    std::string text = "<urn:a> <urn:p> ";
    for (int i = 0; i < depth; ++i) text += collections ? "( " : "[ <urn:q> ";
    text += "<urn:z>";
    for (int i = 0; i < depth; ++i) text += collections ? " )" : " ]";
    return text + " .\n";
  };
  for (const bool collections : {true, false}) {
    SCOPED_TRACE(collections ? "collections" : "blank nodes");
    Store at_limit;
    read_rdf_string(at_limit, Graph::kAsserted, nested(kMaxTurtleNesting, collections),
                    RdfSyntax::kTurtle, "deep.ttl", "urn:base");
    EXPECT_GT(at_limit.size(Graph::kAsserted), static_cast<std::size_t>(kMaxTurtleNesting));
    for (const int depth : {kMaxTurtleNesting + 1, 40000}) {
      Store store;
      const std::string message = error_of([&] {
        read_rdf_string(store, Graph::kAsserted, "# two lines\n" + nested(depth, collections),
                        RdfSyntax::kTurtle, "deep.ttl", "urn:base");
      });
      EXPECT_THAT(message, ::testing::StartsWith("deep.ttl:2:")) << message.substr(0, 200);
      EXPECT_THAT(message, ::testing::HasSubstr("nested deeper than 1000 levels"));
      EXPECT_EQ(store.size(Graph::kAsserted), 0u);
    }
  }
  // An escaped '#' in a local name starts no comment that would hide the nesting after it.
  {
    Store store;
    std::string text = "@prefix ex: <urn:ex#> .\nex:a\\#b <urn:p> ";
    for (int i = 0; i < 40000; ++i) text += "( ";
    const std::string message = error_of([&] {
      read_rdf_string(store, Graph::kAsserted, text, RdfSyntax::kTurtle, "escaped.ttl", "urn:base");
    });
    EXPECT_THAT(message, ::testing::StartsWith("escaped.ttl:2:")) << message.substr(0, 200);
  }
  // Brackets in comments, IRIs and strings are no nesting.
  const std::string many(3 * kMaxTurtleNesting, '(');
  Store store;
  read_rdf_string(store, Graph::kAsserted,
                  "# " + many + "\n<urn:a> <urn:p> \"" + many + "\" , '''" + many +
                      "!''' , <urn:x" + std::string(2000, '[') + "> .\n",
                  RdfSyntax::kTurtle, "strings.ttl", "urn:base");
  EXPECT_EQ(store.size(Graph::kAsserted), 3u);
}

TEST(RdfIo, NamesFileAndLineOfMalformedRdfXml) {
  Store store;
  const std::string message = error_of([&] {
    read_rdf_string(store, Graph::kAsserted,
                    "<?xml version=\"1.0\"?>\n"
                    "<rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\">\n"
                    "  <rdf:Description rdf:about=\"urn:a\">\n"
                    "  </rdf:Descr>\n"
                    "</rdf:RDF>\n",
                    RdfSyntax::kRdfXml, "bad.rdf", "urn:base");
  });
  EXPECT_THAT(message, ::testing::StartsWith("bad.rdf:4:")) << message;
  // Where libxml2 gives no line (no document at all), the error is at the last line read, never
  // "line 0".
  const std::pair<const char*, const char*> lineless[] = {
      {"", "empty.rdf:1: "}, {"not xml at all\n", "empty.rdf:1: "}, {"\n\n  \n", "empty.rdf:3: "}};
  for (const auto& document : lineless) {
    const std::string empty = error_of([&] {
      read_rdf_string(store, Graph::kAsserted, document.first, RdfSyntax::kRdfXml, "empty.rdf",
                      "urn:base");
    });
    EXPECT_THAT(empty, ::testing::StartsWith(document.second)) << empty;
  }
}

TEST(RdfIo, NeverLoadsExternalXmlEntities) {
  const auto dir = std::filesystem::temp_directory_path() / "faultbench_kb_entity_test";
  std::filesystem::create_directories(dir);
  const auto secret = dir / "secret.txt";
  std::ofstream(secret) << "TOP-SECRET-4711";
  const std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<!DOCTYPE rdf:RDF [ <!ENTITY leak SYSTEM \"file://" +
      secret.string() +
      "\"> ]>\n"
      "<rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\"\n"
      "         xmlns:ex=\"http://example.org/robot#\">\n"
      "  <rdf:Description rdf:about=\"http://example.org/robot#a\">\n"
      "    <ex:note>before &leak; after</ex:note>\n"
      "  </rdf:Description>\n"
      "</rdf:RDF>\n";
  Store store;
  read_rdf_string(store, Graph::kAsserted, xml, RdfSyntax::kRdfXml, "entity.rdf", "urn:base");
  // The statement is read, with the entity left out.
  const auto note = store.match(Graph::kAsserted, TriplePattern{});
  ASSERT_EQ(note.size(), 1u);
  EXPECT_THAT(store.dictionary().term(note[0].o).value, ::testing::StartsWith("before"));
  store.dictionary().for_each([](TermId, const Term& term) {
    EXPECT_EQ(term.value.find("TOP-SECRET"), std::string::npos) << to_ntriples(term);
  });
  std::filesystem::remove_all(dir);
}

TEST(RdfIo, RejectsUnknownFileExtensions) {
  EXPECT_EQ(syntax_for_path("a/b.owl"), RdfSyntax::kRdfXml);
  EXPECT_EQ(syntax_for_path("b.ttl"), RdfSyntax::kTurtle);
  EXPECT_THROW(syntax_for_path("b.json"), base::InputError);
}

}  // namespace
}  // namespace faultbench::kb

namespace faultbench::kb {
namespace {

// An empty Turtle or N-Triples document holds no triples, however much was read before it
// (Serd reads past an empty string's end: the W3C suites' empty data files met other bytes).
TEST(RdfIo, AnEmptyDocumentHasNoTriples) {
  Store store;
  std::string before;
  for (int i = 0; i < 200; ++i) {
    before += "<http://e/s" + std::to_string(i) + "> <http://e/p> \"v\" .\n";
  }
  for (int round = 0; round < 20; ++round) {
    read_rdf_string(store, Graph::kAsserted, before, RdfSyntax::kNTriples, "before.nt",
                    "http://e/");
    for (const RdfSyntax syntax : {RdfSyntax::kTurtle, RdfSyntax::kNTriples}) {
      EXPECT_EQ(read_rdf_string(store, Graph::kLive, "", syntax, "empty", "http://e/"), 0u);
    }
  }
  EXPECT_EQ(store.size(Graph::kLive), 0u);
}

}  // namespace
}  // namespace faultbench::kb
