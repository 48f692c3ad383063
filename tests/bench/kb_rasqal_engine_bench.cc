// The other way of running SPARQL on the store, measured against kb::sparql_query: the store
// bound to Rasqal as its triples source, so that Rasqal's own engine evaluates the query and
// asks the store's indexes for each triple pattern with the bindings it has so far. Also the
// Rasqal-alone reference: the same query on Rasqal's own in-memory store. See docs/kb.md.

#include <benchmark/benchmark.h>
#include <rasqal.h>

#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "kb/rdf_io.h"
#include "kb/store.h"
#include "tests/bench/kb_bench_data.h"

namespace faultbench::kb {
namespace {

// The store and the Rasqal literals made for its terms (one each, shared by reference).
struct Source {
  const Store* store = nullptr;
  rasqal_world* world = nullptr;
  std::unordered_map<TermId, rasqal_literal*> literals;
  std::unordered_map<const rasqal_literal*, TermId> ids;  // the reverse, for bound variables
};

unsigned char* c_copy(const std::string& s) {
  auto* out = static_cast<unsigned char*>(std::malloc(s.size() + 1));
  std::memcpy(out, s.c_str(), s.size() + 1);
  return out;
}

rasqal_literal* literal_of(Source& source, TermId id) {
  const auto [it, fresh] = source.literals.try_emplace(id, nullptr);
  if (fresh) {
    const Term& t = source.store->dictionary().term(id);
    raptor_world* raptor = rasqal_world_get_raptor(source.world);
    const auto* bytes = reinterpret_cast<const unsigned char*>(t.value.c_str());
    if (t.is_iri()) {
      it->second = rasqal_new_uri_literal(source.world, raptor_new_uri(raptor, bytes));
    } else if (t.is_blank()) {
      it->second = rasqal_new_simple_literal(source.world, RASQAL_LITERAL_BLANK, c_copy(t.value));
    } else {
      raptor_uri* datatype =
          t.datatype == kXsdString
              ? nullptr
              : raptor_new_uri(raptor, reinterpret_cast<const unsigned char*>(t.datatype.c_str()));
      it->second =
          rasqal_new_string_literal(source.world, c_copy(t.value), nullptr, datatype, nullptr);
    }
    source.ids.emplace(it->second, id);
  }
  return rasqal_new_literal_from_literal(it->second);
}

// The id of the term a constant or a bound variable holds: kAnyTerm for an open variable,
// nullopt when the store lacks the term.
std::optional<TermId> id_of(const Source& source, rasqal_literal* l) {
  if (l == nullptr) return kAnyTerm;
  // A value this source bound is one of its own literals (Rasqal copies them by reference).
  if (const auto known = source.ids.find(l); known != source.ids.end()) return known->second;
  Term term;
  const std::string text = reinterpret_cast<const char*>(rasqal_literal_as_string(l));
  if (l->type == RASQAL_LITERAL_URI) {
    term = Term::iri(text);
  } else if (l->type == RASQAL_LITERAL_BLANK) {
    term = Term::blank(text);
  } else {
    raptor_uri* dt = rasqal_literal_datatype(l);
    term = dt != nullptr
               ? Term::literal(text, reinterpret_cast<const char*>(raptor_uri_as_string(dt)))
               : Term::literal(text);
  }
  return source.store->dictionary().find(term);
}

// The id at one position of Rasqal's triple pattern; records its variable (if any) in
// `binding`, as Rasqal expects of a triples source.
std::optional<TermId> position_id(const Source& source, rasqal_literal* part,
                                  rasqal_variable*& binding) {
  binding = rasqal_literal_as_variable(part);
  if (binding == nullptr) return id_of(source, part);
  return id_of(source, binding->value);
}

// One triple pattern's matches, collected from every graph when Rasqal starts the pattern.
struct Match {
  Source* source = nullptr;
  std::vector<Triple> triples;
  std::size_t next = 0;
};

rasqal_triple_parts bind_match(rasqal_triples_match* rtm, void* user_data,
                               rasqal_variable* bindings[4], rasqal_triple_parts parts) {
  auto* m = static_cast<Match*>(user_data);
  (void)rtm;
  const Triple& t = m->triples[m->next];
  const TermId ids[3] = {t.s, t.p, t.o};
  const rasqal_triple_parts part_of[3] = {RASQAL_TRIPLE_SUBJECT, RASQAL_TRIPLE_PREDICATE,
                                          RASQAL_TRIPLE_OBJECT};
  int bound = 0;
  for (int i = 0; i < 3; ++i) {
    if (bindings[i] == nullptr || (parts & part_of[i]) == 0) continue;
    bool repeated = false;
    for (int j = 0; j < i; ++j) {
      if (bindings[j] != bindings[i]) continue;
      if (ids[j] != ids[i]) return static_cast<rasqal_triple_parts>(0);  // ?x p ?x, x != y
      repeated = true;
    }
    if (repeated) continue;
    rasqal_variable_set_value(bindings[i], literal_of(*m->source, ids[i]));
    bound |= part_of[i];
  }
  return static_cast<rasqal_triple_parts>(bound);
}

void next_match(rasqal_triples_match*, void* user_data) { ++static_cast<Match*>(user_data)->next; }

int is_end(rasqal_triples_match*, void* user_data) {
  const auto* m = static_cast<Match*>(user_data);
  return m->next >= m->triples.size() ? 1 : 0;
}

void finish(rasqal_triples_match*, void* user_data) { delete static_cast<Match*>(user_data); }

int init_triples_match(rasqal_triples_match* rtm, rasqal_triples_source*, void* user_data,
                       rasqal_triple_meta* meta, rasqal_triple* t) {
  Source* source = *static_cast<Source**>(user_data);
  auto* m = new Match{source, {}, 0};
  const auto s = position_id(*source, t->subject, meta->bindings[0]);
  const auto p = position_id(*source, t->predicate, meta->bindings[1]);
  const auto o = position_id(*source, t->object, meta->bindings[2]);
  if (s && p && o && !is_literal_id(*s) && !is_literal_id(*p)) {
    for (Graph g : kAllGraphs) {
      source->store->for_each_match(g, TriplePattern{*s, *p, *o},
                                    [&](const Triple& x) { m->triples.push_back(x); });
    }
  }
  rtm->user_data = m;
  rtm->bind_match = bind_match;
  rtm->next_match = next_match;
  rtm->is_end = is_end;
  rtm->finish = finish;
  return 0;
}

int triple_present(rasqal_triples_source*, void* user_data, rasqal_triple* t) {
  Source* source = *static_cast<Source**>(user_data);
  const auto s = id_of(*source, t->subject), p = id_of(*source, t->predicate),
             o = id_of(*source, t->object);
  if (!s || !p || !o) return 0;
  for (Graph g : kAllGraphs) {
    if (source->store->contains(g, Triple{*s, *p, *o})) return 1;
  }
  return 0;
}

void free_triples_source(void*) {}

int init_triples_source(rasqal_world*, raptor_sequence*, void* factory_user_data, void* user_data,
                        rasqal_triples_source* rts, rasqal_triples_error_handler2, unsigned int) {
  *static_cast<Source**>(user_data) = static_cast<Source*>(factory_user_data);
  rts->version = 1;
  rts->init_triples_match = init_triples_match;
  rts->triple_present = triple_present;
  rts->free_triples_source = free_triples_source;
  return 0;
}

int register_factory(rasqal_triples_source_factory* factory) {
  factory->version = 3;
  factory->user_data_size = sizeof(Source*);
  factory->init_triples_source2 = init_triples_source;
  return 0;
}

// Rows of a query run by Rasqal's engine on the store.
std::size_t rasqal_engine_rows(const Store& store, const std::string& query) {
  Source source;
  source.store = &store;
  source.world = rasqal_new_world();
  rasqal_world_open(source.world);
  rasqal_set_triples_source_factory(source.world, register_factory, &source);
  rasqal_query* q = rasqal_new_query(source.world, "sparql", nullptr);
  rasqal_query_prepare(q, reinterpret_cast<const unsigned char*>(query.c_str()), nullptr);
  rasqal_query_results* results = rasqal_query_execute(q);
  std::size_t rows = 0;
  while (results != nullptr && rasqal_query_results_finished(results) == 0) {
    for (int i = 0; i < rasqal_query_results_get_bindings_count(results); ++i) {
      benchmark::DoNotOptimize(rasqal_query_results_get_binding_value(results, i));
    }
    ++rows;
    rasqal_query_results_next(results);
  }
  if (results != nullptr) rasqal_free_query_results(results);
  rasqal_free_query(q);
  for (const auto& [id, l] : source.literals) rasqal_free_literal(l);
  rasqal_free_world(source.world);
  return rows;
}

const char* kJoinFilter =
    "PREFIX ex: <http://example.org/jackal#>\n"
    "SELECT ?obs ?a ?b WHERE { ?obs ex:p0 ?a . ?obs ex:p1 ?b . FILTER(?a < 10.0) }";

// BM_SparqlJoinFilter's query and data, evaluated by Rasqal's engine on the store's indexes.
void BM_RasqalEngineOnStoreJoinFilter(benchmark::State& state) {
  Store store;
  read_rdf_string(store, Graph::kAsserted,
                  bench::telemetry_turtle(static_cast<int>(state.range(0) / 10)),
                  RdfSyntax::kTurtle, "bench.ttl", "http://example.org/");
  std::size_t rows = 0;
  for (auto _ : state) rows = rasqal_engine_rows(store, kJoinFilter);
  state.counters["rows"] = static_cast<double>(rows);
}
BENCHMARK(BM_RasqalEngineOnStoreJoinFilter)->Arg(200000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace faultbench::kb
