// The knowledge tier's speed, for docs/kb.md: reading telemetry-shaped Turtle (Serd) and
// RDF/XML (Raptor2) into the store, adding and removing triples of known ids, materialising,
// the Jackal ontology, and a SPARQL join with a filter.

#include <benchmark/benchmark.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "kb/dictionary.h"
#include "kb/rdf_io.h"
#include "kb/reasoner.h"
#include "kb/rule.h"
#include "kb/sparql.h"
#include "kb/store.h"
#include "kb/term.h"
#include "tests/bench/kb_bench_data.h"

namespace faultbench::kb {
namespace {

using bench::telemetry_turtle;

void BM_ReadTurtle(benchmark::State& state) {
  const std::string text = telemetry_turtle(static_cast<int>(state.range(0)));
  std::size_t triples = 0;
  for (auto _ : state) {
    Store store;
    triples = read_rdf_string(store, Graph::kAsserted, text, RdfSyntax::kTurtle, "bench.ttl",
                              "http://example.org/");
    benchmark::DoNotOptimize(store);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * triples));
}
BENCHMARK(BM_ReadTurtle)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_ReadRdfXml(benchmark::State& state) {
  Store source;
  read_rdf_string(source, Graph::kAsserted, telemetry_turtle(static_cast<int>(state.range(0))),
                  RdfSyntax::kTurtle, "bench.ttl", "http://example.org/");
  const std::string xml = write_rdf_string(source, Graph::kAsserted, RdfSyntax::kRdfXml);
  std::size_t triples = 0;
  for (auto _ : state) {
    Store store;
    triples = read_rdf_string(store, Graph::kAsserted, xml, RdfSyntax::kRdfXml, "bench.rdf",
                              "http://example.org/");
    benchmark::DoNotOptimize(store);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * triples));
}
BENCHMARK(BM_ReadRdfXml)->Arg(20000)->Unit(benchmark::kMillisecond);

// Adds 1 M triples of known ids to an empty graph, then removes them all.
void BM_AddThenRemove(benchmark::State& state) {
  std::vector<Triple> triples;
  for (TermId s = 1; s <= 100000; ++s) {
    for (TermId p = 1; p <= 10; ++p) triples.push_back(Triple{s, p, (s * 10 + p) | kLiteralIdBit});
  }
  for (auto _ : state) {
    Store store;
    for (const Triple& t : triples) store.add(Graph::kLive, t);
    for (const Triple& t : triples) store.remove(Graph::kLive, t);
    benchmark::DoNotOptimize(store);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * triples.size()));
}
BENCHMARK(BM_AddThenRemove)->Unit(benchmark::kMillisecond);

// "prefix" followed by n (spelt out: GCC 12 warns falsely on "literal" + std::string).
std::string numbered(const char* prefix, int n) {
  return std::string(prefix).append(std::to_string(n));
}

// Full materialisation: 20 k individuals typed with the leaf of a 9-class subClassOf chain, each
// linked to the next through a sub-property of a property with a domain (cax-sco, scm-sco,
// prp-spo1, prp-dom): about 220 k inferred triples.
void BM_Materialise(benchmark::State& state) {
  Store store;
  const std::string ex = "http://example.org/jackal#";
  const auto iri = [&](const std::string& local) { return Term::iri(ex + local); };
  const Term type = Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type");
  const Term sco = Term::iri("http://www.w3.org/2000/01/rdf-schema#subClassOf");
  const Term spo = Term::iri("http://www.w3.org/2000/01/rdf-schema#subPropertyOf");
  const Term domain = Term::iri("http://www.w3.org/2000/01/rdf-schema#domain");
  for (int c = 0; c < 8; ++c) {
    store.add(Graph::kAsserted, iri(numbered("C", c)), sco, iri(numbered("C", c + 1)));
  }
  store.add(Graph::kAsserted, iri("next_reading"), spo, iri("related_to"));
  store.add(Graph::kAsserted, iri("related_to"), domain, iri("Reading"));
  for (int i = 0; i < 20000; ++i) {
    const Term x = iri(numbered("obs", i));
    store.add(Graph::kAsserted, x, type, iri("C0"));
    store.add(Graph::kAsserted, x, iri("next_reading"), iri(numbered("obs", i + 1)));
  }
  Reasoner reasoner(store);
  std::size_t inferred = 0;
  for (auto _ : state) inferred = reasoner.materialise().inferred;
  state.counters["inferred"] = static_cast<double>(inferred);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * inferred));
}
BENCHMARK(BM_Materialise)->Unit(benchmark::kMillisecond);

// The Jackal ontology (kb/ontologies/jackal.ttl): reading it, and materialising it.
void BM_ReadJackalOntology(benchmark::State& state) {
  const std::string path = std::string(FAULTBENCH_SOURCE_DIR).append("/kb/ontologies/jackal.ttl");
  std::size_t triples = 0;
  for (auto _ : state) {
    Store store;
    triples = read_rdf_file(store, Graph::kAsserted, path);
  }
  state.counters["triples"] = static_cast<double>(triples);
}
BENCHMARK(BM_ReadJackalOntology)->Unit(benchmark::kMillisecond);

void BM_MaterialiseJackalOntology(benchmark::State& state) {
  Store store;
  read_rdf_file(store, Graph::kAsserted,
                std::string(FAULTBENCH_SOURCE_DIR).append("/kb/ontologies/jackal.ttl"));
  Reasoner reasoner(store);
  std::size_t inferred = 0;
  for (auto _ : state) inferred = reasoner.materialise().inferred;
  state.counters["inferred"] = static_cast<double>(inferred);
}
BENCHMARK(BM_MaterialiseJackalOntology)->Unit(benchmark::kMillisecond);
// The Jackal ontology populated with telemetry as `faultbench kb scale` does it: each message an
// observation individual typed with its topic's subclass of jackal:Observation, linked to its
// topic (jackal:is_observation_of), stamped (jackal:has_stamp_ns) and carrying one to four
// readings, functional sub-properties of jackal:has_live_value with their own domains.
struct ObservationKind {
  const char* cls;
  const char* topic;
  std::vector<const char*> readings;
};

const std::vector<ObservationKind>& observation_kinds() {
  static const std::vector<ObservationKind> kinds = {
      {"FeedbackObservation",
       "topic_feedback",
       {"has_feedback_l_current", "has_feedback_r_current", "has_feedback_l_m_temperature",
        "has_feedback_r_m_temperature"}},
      {"CmdDriveObservation", "topic_cmd_drive", {"has_cmd_drive_left", "has_cmd_drive_right"}},
      {"StatusObservation",
       "topic_status",
       {"has_status_measured_battery", "has_status_drive_current", "has_status_total_current"}},
      {"WheelOdometryObservation",
       "topic_jackal_velocity_controller_odom",
       {"has_odom_linear_x", "has_odom_angular_z"}},
      {"FilteredOdometryObservation",
       "topic_odometry_filtered",
       {"has_filtered_linear_x", "has_filtered_angular_z", "has_filtered_yaw_variance"}},
      {"ImuObservation",
       "topic_imu_data",
       {"has_imu_angular_velocity_z", "has_imu_linear_acceleration_x"}},
      {"ScanObservation", "topic_scan", {"has_scan_min_range"}},
      {"MoveBaseStatusObservation", "topic_move_base_status", {"has_move_base_status"}},
  };
  return kinds;
}

// `observations` messages, round-robin over the topics, 20 ms apart, as Turtle.
std::string jackal_observations_turtle(int observations) {
  std::string text =
      "@prefix jackal: <http://faultbench.org/ontology/jackal#> .\n"
      "@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n";
  const std::vector<ObservationKind>& kinds = observation_kinds();
  for (int i = 0; i < observations; ++i) {
    const ObservationKind& kind = kinds[static_cast<std::size_t>(i) % kinds.size()];
    const std::string stamp = std::to_string(std::int64_t{20000000} * i);
    text.append("jackal:obs_").append(kind.topic + 6).append("_").append(stamp);
    text.append(" a jackal:").append(kind.cls);
    text.append(" ;\n  jackal:is_observation_of jackal:").append(kind.topic);
    text.append(" ;\n  jackal:has_stamp_ns \"").append(stamp).append("\"^^xsd:integer");
    for (std::size_t k = 0; k < kind.readings.size(); ++k) {
      const std::string reading = kind.readings[k];
      text.append(" ;\n  jackal:").append(reading).append(" \"");
      if (reading == "has_move_base_status") {
        text.append(std::to_string(1 + i % 3)).append("\"^^xsd:integer");
      } else {
        const double value = 20.0 + 10.0 * static_cast<double>(k) + (i % 1000) * 0.013;
        text.append(std::to_string(value)).append("\"^^xsd:double");
      }
    }
    text.append(" .\n");
  }
  return text;
}

// Full materialisation of the Jackal ontology with `range(0)` observations in its live graph
// (about 310 bytes of Turtle an observation: 12,700 of them and the ontology's own 90 kB are the
// issue's 4 MB, 40,000 are 12.4 MB).
void BM_MaterialiseJackalTelemetry(benchmark::State& state) {
  Store store;
  const std::string ontology =
      std::string(FAULTBENCH_SOURCE_DIR).append("/kb/ontologies/jackal.ttl");
  read_rdf_file(store, Graph::kAsserted, ontology);
  const std::string observations = jackal_observations_turtle(static_cast<int>(state.range(0)));
  read_rdf_string(store, Graph::kLive, observations, RdfSyntax::kTurtle, "observations.ttl",
                  "http://faultbench.org/ontology/jackal#");
  Reasoner reasoner(store);
  std::size_t inferred = 0;
  for (auto _ : state) inferred = reasoner.materialise().inferred;
  state.counters["turtle_mb"] =
      static_cast<double>(observations.size() + std::filesystem::file_size(ontology)) / 1e6;
  state.counters["asserted"] = static_cast<double>(store.size(Graph::kAsserted));
  state.counters["live"] = static_cast<double>(store.size(Graph::kLive));
  state.counters["inferred"] = static_cast<double>(inferred);
  state.counters["clashes"] = static_cast<double>(reasoner.inconsistencies().size());
}
BENCHMARK(BM_MaterialiseJackalTelemetry)->Arg(12700)->Arg(40000)->Unit(benchmark::kMillisecond);

// Runs `query` on `store` once per iteration; how many rows it answers.
std::size_t time_query(benchmark::State& state, const Store& store, const std::string& query) {
  std::size_t rows = 0;
  for (auto _ : state) {
    const SparqlResult result = sparql_query(store, query);
    rows = result.rows.size();
    benchmark::DoNotOptimize(result);
  }
  return rows;
}

// A two-pattern join with a FILTER over range(0) triples of telemetry (range(0) / 10
// observations of a type and nine readings): half the observations pass the filter. The same
// query and data as the Rasqal-alone reference in docs/kb.md (roqet on its own store).
void BM_SparqlJoinFilter(benchmark::State& state) {
  Store store;
  read_rdf_string(store, Graph::kAsserted, telemetry_turtle(static_cast<int>(state.range(0) / 10)),
                  RdfSyntax::kTurtle, "bench.ttl", "http://example.org/");
  const std::string query =
      "PREFIX ex: <http://example.org/jackal#>\n"
      "SELECT ?obs ?a ?b WHERE { ?obs ex:p0 ?a . ?obs ex:p1 ?b . FILTER(?a < 10.0) }";
  const std::size_t rows = time_query(state, store, query);
  state.counters["triples"] = static_cast<double>(store.size(Graph::kAsserted));
  state.counters["rows"] = static_cast<double>(rows);
}
BENCHMARK(BM_SparqlJoinFilter)->Arg(200000)->Unit(benchmark::kMillisecond);

// The same join and data spread over ten named graphs (the observations by subject), matched
// inside GRAPH ?g: the cost of reading named graphs one at a time and binding their names.
void BM_SparqlGraphJoinFilter(benchmark::State& state) {
  Store store;
  read_rdf_string(store, Graph::kAsserted, telemetry_turtle(static_cast<int>(state.range(0) / 10)),
                  RdfSyntax::kTurtle, "bench.ttl", "http://example.org/");
  std::vector<TermId> names;
  for (int g = 0; g < 10; ++g) {
    names.push_back(store.intern(Term::iri("http://example.org/lap" + std::to_string(g))));
  }
  for (const Triple& t : store.triples(Graph::kAsserted)) store.add_named(names[t.s % 10], t);
  store.clear(Graph::kAsserted);
  const std::string query =
      "PREFIX ex: <http://example.org/jackal#>\n"
      "SELECT ?g ?obs ?a ?b WHERE { GRAPH ?g { ?obs ex:p0 ?a . ?obs ex:p1 ?b . FILTER(?a < 10.0) } "
      "}";
  const std::size_t rows = time_query(state, store, query);
  state.counters["rows"] = static_cast<double>(rows);
}
BENCHMARK(BM_SparqlGraphJoinFilter)->Arg(200000)->Unit(benchmark::kMillisecond);

// A filter the algebra cannot compute, so Rasqal evaluates it on every row, with a function
// the bench computes inside Rasqal's tree (CONCAT): the cost of the expression path per row.
void BM_SparqlComputedFilter(benchmark::State& state) {
  Store store;
  read_rdf_string(store, Graph::kAsserted, telemetry_turtle(static_cast<int>(state.range(0) / 10)),
                  RdfSyntax::kTurtle, "bench.ttl", "http://example.org/");
  const std::string query =
      "PREFIX ex: <http://example.org/jackal#>\n"
      "SELECT ?obs WHERE { ?obs ex:p0 ?a FILTER(STRLEN(CONCAT(STR(?a), \"x\")) > 5) }";
  const std::size_t rows = time_query(state, store, query);
  state.counters["rows"] = static_cast<double>(rows);
}
BENCHMARK(BM_SparqlComputedFilter)->Arg(200000)->Unit(benchmark::kMillisecond);

// The fixed cost of one query: parse, translation, Rasqal's start-up, one index lookup.
void BM_SparqlAskOneFact(benchmark::State& state) {
  Store store;
  read_rdf_string(store, Graph::kAsserted, telemetry_turtle(1000), RdfSyntax::kTurtle, "bench.ttl",
                  "http://example.org/");
  const std::string query =
      "PREFIX ex: <http://example.org/jackal#>\nASK { ex:obs500 ex:p0 ?a FILTER(?a > 0.4) }";
  bool ask = false;
  for (auto _ : state) ask = sparql_query(store, query).ask;
  state.counters["ask"] = ask ? 1 : 0;
}
BENCHMARK(BM_SparqlAskOneFact)->Unit(benchmark::kMicrosecond);
// A telemetry store: a small robot schema (a sample class hierarchy, nine functional reading
// properties under one with a domain, a component range) plus one SWRL-style threshold rule,
// and `samples` samples of 12 live triples each, materialised.
class TelemetryStore {
 public:
  explicit TelemetryStore(int samples) : reasoner_(store_) {
    const Term type = rdf("type"), sco = rdfs("subClassOf"), spo = rdfs("subPropertyOf");
    add(Graph::kAsserted, iri("MotorSample"), sco, iri("Sample"));
    add(Graph::kAsserted, iri("Sample"), sco, iri("Observation"));
    add(Graph::kAsserted, iri("HotSample"), sco, iri("Alarm"));
    add(Graph::kAsserted, iri("reading"), rdfs("domain"), iri("Sample"));
    add(Graph::kAsserted, iri("of_component"), rdfs("range"), iri("Component"));
    add(Graph::kAsserted, iri("left_motor"), type, iri("Motor"));
    add(Graph::kAsserted, iri("Motor"), sco, iri("Component"));
    for (int k = 0; k < 9; ++k) {
      add(Graph::kAsserted, iri(numbered("p", k)), spo, iri("reading"));
      add(Graph::kAsserted, iri(numbered("p", k)), type,
          Term::iri("http://www.w3.org/2002/07/owl#FunctionalProperty"));
    }
    DatalogRule hot;
    hot.name = "hot-motor";
    hot.variable_names = {"x", "t"};
    hot.body = {{RuleTerm::var(0), RuleTerm::term(id(iri("p0"))), RuleTerm::var(1)}};
    hot.builtins = {{Builtin::kGreaterThan,
                     {RuleTerm::var(1), RuleTerm::term(id(Term::literal("80", kXsdDouble)))}}};
    hot.head = {{RuleTerm::var(0), RuleTerm::term(id(type)), RuleTerm::term(id(iri("HotSample")))}};
    reasoner_.add_rules({hot});
    for (int i = 0; i < samples; ++i) {
      for (const Triple& t : sample(i)) store_.add(Graph::kLive, t);
    }
    reasoner_.materialise();
  }

  // Sample i: its class, component, time and nine readings (p0 a temperature, hot every 7th).
  std::vector<Triple> sample(int i) {
    const Term obs = iri(numbered("obs", i));
    std::vector<Triple> out;
    out.push_back({id(obs), id(rdf("type")), id(iri("MotorSample"))});
    out.push_back({id(obs), id(iri("of_component")), id(iri("left_motor"))});
    out.push_back(
        {id(obs), id(iri("has_time")), id(Term::literal(std::to_string(i * 0.05), kXsdDouble))});
    for (int k = 0; k < 9; ++k) {
      const double value = k == 0 ? (i % 7 == 0 ? 85.0 : 40.0 + i % 10) : k + i * 0.001;
      out.push_back({id(obs), id(iri(numbered("p", k))),
                     id(Term::literal(std::to_string(value), kXsdDouble))});
    }
    return out;
  }

  Store& store() { return store_; }
  Reasoner& reasoner() { return reasoner_; }

 private:
  static Term iri(const std::string& local) {
    return Term::iri("http://example.org/jackal#" + local);
  }
  static Term rdf(const char* local) {
    return Term::iri(std::string("http://www.w3.org/1999/02/22-rdf-syntax-ns#").append(local));
  }
  static Term rdfs(const char* local) {
    return Term::iri(std::string("http://www.w3.org/2000/01/rdf-schema#").append(local));
  }
  TermId id(const Term& t) { return store_.intern(t); }
  void add(Graph g, const Term& s, const Term& p, const Term& o) { store_.add(g, s, p, o); }

  Store store_;
  Reasoner reasoner_;
};

// Full materialisation of `range(0)` telemetry samples under the robot schema (about 470
// bytes of Turtle a sample: 8,000 samples are 3.8 MB, about the issue's 4 MB ontology).
void BM_MaterialiseTelemetry(benchmark::State& state) {
  TelemetryStore telemetry(static_cast<int>(state.range(0)));
  std::size_t inferred = 0;
  for (auto _ : state) inferred = telemetry.reasoner().materialise().inferred;
  state.counters["live_triples"] = static_cast<double>(telemetry.store().size(Graph::kLive));
  state.counters["inferred"] = static_cast<double>(inferred);
}
BENCHMARK(BM_MaterialiseTelemetry)->Arg(8000)->Unit(benchmark::kMillisecond);

constexpr int kWindowSamples = 2200;  // 26 k live triples, 50 k with what follows

// Interning a tick's terms as the diagnosers write them: 40 IRIs the dictionary knows (the
// tick's properties and individuals) and 40 new xsd:double literals (its feature values), in a
// dictionary that starts with the 2,441 terms of a copied knowledge base and grows by each tick,
// over the 600 ticks of a 60 s run.
void BM_InternTickTerms(benchmark::State& state) {
  constexpr int kTicks = 600;
  Dictionary dictionary;
  std::vector<Term> known;
  for (int i = 0; i < 2441; ++i) {
    known.push_back(Term::iri("http://faultbench.org/ontology/jackal#term_" + std::to_string(i)));
    dictionary.intern(known.back());
  }
  std::vector<std::vector<Term>> ticks(kTicks);
  std::uint64_t value = 0;
  for (int k = 0; k < kTicks; ++k) {
    for (int i = 0; i < 40; ++i) ticks[k].push_back(known[(k * 7 + i * 61) % known.size()]);
    for (int i = 0; i < 40; ++i) {
      ticks[k].push_back(Term::literal("0." + std::to_string(1000003 * ++value), kXsdDouble));
    }
  }
  int k = 0;
  for (auto _ : state) {
    for (const Term& t : ticks[k++]) benchmark::DoNotOptimize(dictionary.intern(t));
  }
  state.SetItemsProcessed(state.iterations() * 80);
  state.counters["terms"] = static_cast<double>(dictionary.size());
}
BENCHMARK(BM_InternTickTerms)->Iterations(600)->Unit(benchmark::kMicrosecond);

// One telemetry sample entering a sliding window of samples, added incrementally to the live
// graph of the materialised store; the oldest sample leaves, untimed, so the store stays the
// same size.
void BM_AddSample(benchmark::State& state) {
  TelemetryStore telemetry(kWindowSamples);
  int next = kWindowSamples;
  std::size_t inferred = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const std::vector<Triple> entering = telemetry.sample(next);
    const std::vector<Triple> leaving = telemetry.sample(next - kWindowSamples);
    state.ResumeTiming();
    inferred = telemetry.reasoner().add(Graph::kLive, entering).inferred;
    state.PauseTiming();
    telemetry.reasoner().remove(Graph::kLive, leaving);
    ++next;
    state.ResumeTiming();
  }
  state.counters["store_triples"] = static_cast<double>(telemetry.store().size(Graph::kAsserted) +
                                                        telemetry.store().size(Graph::kLive) +
                                                        telemetry.store().size(Graph::kInferred));
  state.counters["inferred_per_sample"] = static_cast<double>(inferred);
}
BENCHMARK(BM_AddSample)->Unit(benchmark::kMicrosecond);

// The oldest sample leaving the window, removed incrementally (DRed); a new one enters, untimed.
void BM_RemoveSample(benchmark::State& state) {
  TelemetryStore telemetry(kWindowSamples);
  int next = kWindowSamples;
  std::size_t withdrawn = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const std::vector<Triple> entering = telemetry.sample(next);
    const std::vector<Triple> leaving = telemetry.sample(next - kWindowSamples);
    state.ResumeTiming();
    withdrawn = telemetry.reasoner().remove(Graph::kLive, leaving).withdrawn;
    state.PauseTiming();
    telemetry.reasoner().add(Graph::kLive, entering);
    ++next;
    state.ResumeTiming();
  }
  state.counters["withdrawn_per_sample"] = static_cast<double>(withdrawn);
}
BENCHMARK(BM_RemoveSample)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace faultbench::kb
