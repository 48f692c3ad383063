// kb::sparql_query against an independent engine: Rasqal's own, on its own in-memory store
// loaded from the same data as Turtle. Random small graphs and random queries (joins, nested
// groups, UNION, filters, DISTINCT) must give the same bag of rows.

#include <gtest/gtest.h>
#include <rasqal.h>

#include <set>
#include <string>
#include <vector>

#include "base/random.h"
#include "kb/rdf_io.h"
#include "kb/sparql.h"

namespace faultbench::kb {
namespace {

const std::string kEx = "http://example.org/g#";
using Rows = std::multiset<std::vector<std::string>>;

// A term as "<iri>" or "lexical|datatype", the same whichever engine produced it.
std::string key(const Term& t) {
  if (t.is_iri()) return std::string("<").append(t.value).append(">");
  return t.value + "|" + t.datatype;
}

std::string key(rasqal_literal* l) {
  if (l == nullptr) return "-";
  const std::string text = reinterpret_cast<const char*>(rasqal_literal_as_string(l));
  if (l->type == RASQAL_LITERAL_URI) return std::string("<").append(text).append(">");
  raptor_uri* dt = rasqal_literal_datatype(l);
  return text + "|" +
         (dt != nullptr ? reinterpret_cast<const char*>(raptor_uri_as_string(dt)) : kXsdString);
}

Rows ours(const Store& store, const std::string& query) {
  Rows rows;
  for (const auto& row : sparql_query(store, query).rows) {
    std::vector<std::string> r;
    for (const auto& cell : row) r.push_back(cell ? key(*cell) : "-");
    rows.insert(r);
  }
  return rows;
}

// The rows Rasqal's own engine gives for `query` over `turtle`.
Rows rasqal_alone(const std::string& turtle, const std::string& query) {
  rasqal_world* world = rasqal_new_world();
  rasqal_world_open(world);
  rasqal_world_set_log_handler(world, nullptr, [](void*, raptor_log_message* m) {
    if (m->level >= RAPTOR_LOG_LEVEL_ERROR) ADD_FAILURE() << "Rasqal: " << m->text;
  });
  raptor_world* raptor = rasqal_world_get_raptor(world);
  rasqal_query* q = rasqal_new_query(world, "sparql", nullptr);
  EXPECT_EQ(rasqal_query_prepare(q, reinterpret_cast<const unsigned char*>(query.c_str()), nullptr),
            0);
  std::string text = turtle;
  raptor_iostream* in = raptor_new_iostream_from_string(raptor, text.data(), text.size());
  raptor_uri* base = raptor_new_uri(raptor, reinterpret_cast<const unsigned char*>(kEx.c_str()));
  rasqal_query_add_data_graph(
      q, rasqal_new_data_graph_from_iostream(world, in, base, nullptr, RASQAL_DATA_GRAPH_BACKGROUND,
                                             nullptr, "turtle", nullptr));
  Rows rows;
  rasqal_query_results* results = rasqal_query_execute(q);
  EXPECT_NE(results, nullptr);
  while (results != nullptr && rasqal_query_results_finished(results) == 0) {
    std::vector<std::string> r;
    for (int i = 0; i < rasqal_query_results_get_bindings_count(results); ++i) {
      r.push_back(key(rasqal_query_results_get_binding_value(results, i)));
    }
    rows.insert(r);
    rasqal_query_results_next(results);
  }
  if (results != nullptr) rasqal_free_query_results(results);
  rasqal_free_query(q);
  raptor_free_uri(base);
  raptor_free_iostream(in);
  rasqal_free_world(world);
  return rows;
}

// A random graph: 5 nodes, 3 properties, objects nodes or small integers.
Store random_graph(base::Rng& rng) {
  Store store;
  const int facts = 8 + static_cast<int>(rng.next_u64() % 20);
  for (int i = 0; i < facts; ++i) {
    const Term s = Term::iri(kEx + std::string("n").append(std::to_string(rng.next_u64() % 5)));
    const Term p = Term::iri(kEx + std::string("p").append(std::to_string(rng.next_u64() % 3)));
    const Term o =
        rng.next_u64() % 2 == 0
            ? Term::iri(kEx + std::string("n").append(std::to_string(rng.next_u64() % 5)))
            : Term::literal(std::to_string(rng.next_u64() % 6), kXsdInteger);
    store.add(Graph::kAsserted, s, p, o);
  }
  return store;
}

// A random triple pattern over ?a ?b ?c and the graph's terms.
std::string random_triple(base::Rng& rng) {
  const auto node = [&rng]() -> std::string {
    const char* vars[] = {"?a", "?b", "?c"};
    if (rng.next_u64() % 4 == 0) {
      return std::string("ex:n").append(std::to_string(rng.next_u64() % 5));
    }
    return vars[rng.next_u64() % 3];
  };
  const std::string s = node();
  const std::string p = rng.next_u64() % 5 == 0
                            ? "?p"
                            : std::string("ex:p").append(std::to_string(rng.next_u64() % 3));
  return s + " " + p + " " + node() + " .";
}

std::string random_filter(base::Rng& rng) {
  const char* vars[] = {"?a", "?b", "?c"};
  const char* ops[] = {"<", ">", "<=", ">=", "=", "!="};
  const std::string v = vars[rng.next_u64() % 3];
  std::string f = v + " " + ops[rng.next_u64() % 6] + " " + std::to_string(rng.next_u64() % 6);
  switch (rng.next_u64() % 4) {
    case 0:
      f = std::string("!(").append(f).append(")");
      break;
    case 1:
      f = f + " || isIRI(" + v + ")";
      break;
    case 2:
      f = f + " && bound(" + vars[rng.next_u64() % 3] + ")";
      break;
    default:
      break;
  }
  return std::string(" FILTER(").append(f).append(")");
}

std::string random_query(base::Rng& rng) {
  std::string where = random_triple(rng);
  if (rng.next_u64() % 2 == 0) where.append(" ").append(random_triple(rng));
  // Rasqal 0.9.33 itself answers some OPTIONAL and UNION queries wrongly, so those forms are
  // compared only where it gets them right; kb.Sparql.* tests them against hand-worked answers.
  // Its OPTIONAL overwrites a shared variable: `ex:n3 ex:p2 ?a . ?b ex:p2 ?a OPTIONAL { ?a
  // ex:p0 ?d }` gives rows whose ?a is no ex:p2 of ex:n3. Its UNION leaks one branch's
  // bindings into the other's rows before a FILTER: `{ ?c ex:p1 ?b } UNION { ?a ex:p0 ex:n2 }
  // FILTER(isIRI(?a))` gives rows binding ?a, ?b and ?c at once.
  switch (rng.next_u64() % 4) {
    case 0:  // a nested group, joined with the rest
      where.append(" { ").append(random_triple(rng)).append(" }");
      break;
    case 1:  // a union, unfiltered
      where = std::string("{ ")
                  .append(where)
                  .append(" } UNION { ")
                  .append(random_triple(rng))
                  .append(" }");
      return std::string("PREFIX ex: <")
          .append(kEx)
          .append(">\nSELECT ?a ?b ?c WHERE { ")
          .append(where)
          .append(" }");
    default:
      break;
  }
  if (rng.next_u64() % 2 == 0) where += random_filter(rng);
  const std::string select = rng.next_u64() % 3 == 0 ? "SELECT DISTINCT ?a ?b" : "SELECT ?a ?b ?c";
  return std::string("PREFIX ex: <")
      .append(kEx)
      .append(">\n")
      .append(select)
      .append(" WHERE { ")
      .append(where)
      .append(" }");
}

TEST(SparqlVsRasqal, RandomQueriesGiveRasqalsOwnAnswers) {
  base::Rng rng(4);
  int compared = 0, nonempty = 0;
  for (int round = 0; round < 300; ++round) {
    const Store store = random_graph(rng);
    const std::string turtle = write_rdf_string(store, Graph::kAsserted, RdfSyntax::kTurtle);
    for (int k = 0; k < 5; ++k) {
      const std::string query = random_query(rng);
      // DISTINCT is applied here to Rasqal's plain answer: its own DISTINCT leaks memory.
      const std::size_t distinct = query.find("SELECT DISTINCT");
      Rows expected;
      if (distinct == std::string::npos) {
        expected = rasqal_alone(turtle, query);
      } else {
        const std::string plain = std::string(query).erase(distinct + 6, 9);
        const Rows all = rasqal_alone(turtle, plain);
        const std::set<std::vector<std::string>> unique(all.begin(), all.end());
        expected = Rows(unique.begin(), unique.end());
      }
      ASSERT_EQ(ours(store, query), expected) << query << "\nover\n" << turtle;
      ++compared;
      nonempty += expected.empty() ? 0 : 1;
    }
  }
  EXPECT_EQ(compared, 1500);
  EXPECT_GT(nonempty, 500);  // the queries are not all trivially empty
}

}  // namespace
}  // namespace faultbench::kb
