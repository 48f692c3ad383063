#include "app/kb_command.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "app/data_files.h"
#include "app/kb_loading.h"
#include "base/error.h"
#include "experiments/glass_experiment.h"
#include "experiments/glass_ontology.h"
#include "kb/ontology_catalog.h"
#include "kb/owl_rl_profile.h"
#include "kb/rdf_io.h"
#include "kb/reasoner.h"
#include "kb/swrl.h"
#include "ml/arff.h"

namespace faultbench::app {

namespace {

// `kb check`'s exit code for an inconsistent ontology (1 is main's unexpected failure).
constexpr int kInconsistent = 3;

struct KbArguments {
  std::string file;
  bool explain = false;
  bool json = false;
  std::string data = "ml/data/glass.arff";
  std::string out;
};

// The imports read with the file, one line each (those not resolved were warned of).
void print_imports(const kb::OntologyClosure& c) {
  for (std::size_t i = 1; i < c.files.size(); ++i) std::printf("imports %s\n", c.files[i].c_str());
}

// The imports read and not resolved, and the rules left out, for JSON.
void add_loading(const ReasonedOntology& r, nlohmann::json& out) {
  out["imports"] = std::vector<std::string>(r.closure.files.begin() + 1, r.closure.files.end());
  out["unresolved_imports"] = r.closure.unresolved;
  out["rules_left_out"] = r.rules_left_out;
  nlohmann::json unapplied = nlohmann::json::array();
  for (const kb::UnappliedAxiom& a : r.unapplied) {
    unapplied.push_back({{"triple", triple_json(r.store, a.triple)}, {"why", a.why}});
  }
  out["unapplied_axioms"] = unapplied;
  out["unapplied_axiom_count"] = r.unapplied.size();
}

std::size_t enabled_count(const std::vector<kb::SwrlRule>& rules) {
  std::size_t n = 0;
  for (const kb::SwrlRule& r : rules) n += r.enabled ? 1 : 0;
  return n;
}

int reason(const KbArguments& args) {
  const auto r = load_and_reason(args.file);
  const std::size_t asserted = r->store.size(kb::Graph::kAsserted);
  const std::vector<kb::Triple> inferred = r->store.triples(kb::Graph::kInferred);
  if (args.json) {
    nlohmann::json out = {{"file", args.file},
                          {"asserted", asserted},
                          {"swrl_rules", r->rules.size()},
                          {"enabled_rules", enabled_count(r->rules)},
                          {"inferred", r->stats.inferred},
                          {"rounds", r->stats.rounds},
                          {"inconsistencies", r->reasoner->inconsistencies().size()},
                          {"seconds", r->seconds}};
    add_loading(*r, out);
    if (args.explain) {
      nlohmann::json triples = nlohmann::json::array();
      for (const kb::Triple& t : inferred) {
        const kb::Explanation* why = r->reasoner->explain(t);
        nlohmann::json premises = nlohmann::json::array();
        for (const kb::Triple& p : why->premises) premises.push_back(triple_json(r->store, p));
        triples.push_back(
            {{"triple", triple_json(r->store, t)}, {"rule", why->rule}, {"premises", premises}});
      }
      out["explanations"] = triples;
    }
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  std::printf("%s: %zu asserted triples, %zu SWRL rules (%zu enabled)\n", args.file.c_str(),
              asserted, r->rules.size(), enabled_count(r->rules));
  std::printf("inferred %zu triples in %zu rounds, %.6f s\n", r->stats.inferred, r->stats.rounds,
              r->seconds);
  print_imports(r->closure);
  if (!r->reasoner->inconsistencies().empty()) {
    std::printf("inconsistent: %zu %s (see `faultbench kb check`)\n",
                r->reasoner->inconsistencies().size(),
                r->reasoner->inconsistencies().size() == 1 ? "clash" : "clashes");
  }
  if (!args.explain) return 0;
  for (const kb::Triple& t : inferred) {
    const kb::Explanation* why = r->reasoner->explain(t);
    std::printf("\n%s\n  by %s from\n", triple_text(r->store, t).c_str(), why->rule.c_str());
    for (const kb::Triple& p : why->premises) {
      std::printf("    %s\n", triple_text(r->store, p).c_str());
    }
  }
  return 0;
}

// Prints `fact` and, when it was inferred, how: its rule and premises, each derived the same
// way, indented one level per step. `shown` stops a fact from being derived twice.
void print_derivation(const ReasonedOntology& r, const kb::Triple& fact, int depth,
                      std::set<kb::Triple>& shown) {
  const std::string indent(static_cast<std::size_t>(4 + 4 * depth), ' ');
  std::printf("%s%s\n", indent.c_str(), triple_text(r.store, fact).c_str());
  const kb::Explanation* why = r.reasoner->explain(fact);
  if (why == nullptr || !shown.insert(fact).second) return;
  std::printf("%s  by %s from\n", indent.c_str(), why->rule.c_str());
  for (const kb::Triple& p : why->premises) print_derivation(r, p, depth + 1, shown);
}

// Every inferred fact under `fact`'s derivation, with its rule and premises, for JSON.
void json_derivations(const ReasonedOntology& r, const kb::Triple& fact,
                      std::set<kb::Triple>& shown, nlohmann::json& out) {
  const kb::Explanation* why = r.reasoner->explain(fact);
  if (why == nullptr || !shown.insert(fact).second) return;
  nlohmann::json premises = nlohmann::json::array();
  for (const kb::Triple& p : why->premises) premises.push_back(triple_json(r.store, p));
  out.push_back(
      {{"triple", triple_json(r.store, fact)}, {"rule", why->rule}, {"premises", premises}});
  for (const kb::Triple& p : why->premises) json_derivations(r, p, shown, out);
}

int check(const KbArguments& args) {
  const auto r = load_and_reason(args.file);
  const std::vector<kb::Inconsistency>& clashes = r->reasoner->inconsistencies();
  if (args.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const kb::Inconsistency& c : clashes) {
      nlohmann::json facts = nlohmann::json::array();
      nlohmann::json derivations = nlohmann::json::array();
      std::set<kb::Triple> shown;
      for (const kb::Triple& f : c.facts) {
        facts.push_back(triple_json(r->store, f));
        json_derivations(*r, f, shown, derivations);
      }
      list.push_back({{"rule", c.rule}, {"facts", facts}, {"derivations", derivations}});
    }
    nlohmann::json out = {
        {"file", args.file}, {"consistent", clashes.empty()}, {"inconsistencies", list}};
    add_loading(*r, out);
    std::cout << out.dump(2) << '\n';
    return clashes.empty() ? 0 : kInconsistent;
  }
  if (clashes.empty()) {
    std::printf("%s: consistent (%zu asserted, %zu inferred triples, %zu SWRL rules)\n",
                args.file.c_str(), r->store.size(kb::Graph::kAsserted), r->stats.inferred,
                r->rules.size());
    print_imports(r->closure);
  } else {
    std::printf("%s: inconsistent, %zu %s\n", args.file.c_str(), clashes.size(),
                clashes.size() == 1 ? "clash" : "clashes");
    print_imports(r->closure);
    for (const kb::Inconsistency& c : clashes) {
      std::printf("\n%s:\n", c.rule.c_str());
      std::set<kb::Triple> shown;
      for (const kb::Triple& f : c.facts) print_derivation(*r, f, 0, shown);
    }
  }
  return clashes.empty() ? 0 : kInconsistent;
}

void write_glass(const kb::Store& store, const experiments::GlassRun& run, const std::string& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw base::InputError(dir + ": cannot create the directory: " + error.message());
  const auto prefixes = experiments::glass_prefixes();
  kb::write_rdf_file(store, kb::Graph::kAsserted, dir + "/glass.ttl", kb::RdfSyntax::kTurtle,
                     prefixes);
  kb::write_rdf_file(store, kb::Graph::kAsserted, dir + "/glass.owl", kb::RdfSyntax::kRdfXml,
                     prefixes);
  kb::write_rdf_file(store, kb::Graph::kInferred, dir + "/glass-inferred.ttl",
                     kb::RdfSyntax::kTurtle, prefixes);
  std::FILE* rules = std::fopen((dir + "/rules.txt").c_str(), "w");
  if (rules == nullptr) throw base::InputError(dir + "/rules.txt: cannot be written");
  for (const std::string& text : run.rules_text) std::fprintf(rules, "%s\n", text.c_str());
  std::fclose(rules);
}

int glass(const KbArguments& args) {
  const std::string data_file = data_path(args.data);  // the default is a shipped file
  const ml::Dataset data = ml::read_arff(data_file);
  kb::Store store;
  const experiments::GlassRun run = experiments::classify_glass(data, store);
  if (!args.out.empty()) write_glass(store, run, args.out);
  const experiments::GlassSeconds& s = run.seconds;
  if (args.json) {
    const nlohmann::json out = {{"instances", run.instances},
                                {"agreement", run.agreement},
                                {"rules", run.rules},
                                {"tree_correct", run.tree_correct},
                                {"inferred", run.inferred},
                                {"seconds",
                                 {{"train", s.train},
                                  {"generate_rules", s.generate_rules},
                                  {"populate", s.populate},
                                  {"reason", s.reason},
                                  {"read_back", s.read_back}}}};
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  std::printf("Experiment One on %s: %zu instances\n", data_file.c_str(), run.instances);
  std::printf("J48 tree -> %zu SWRL rules; the tree classifies %zu/%zu as recorded\n", run.rules,
              run.tree_correct, run.instances);
  std::printf("knowledge base agrees with the tree on %zu/%zu instances (%.2f %%)\n", run.agreement,
              run.instances, run.instances == 0 ? 0.0 : 100.0 * run.agreement / run.instances);
  std::printf("reasoner inferred %zu triples\n", run.inferred);
  std::printf(
      "seconds: train %.6f, generate rules %.6f, populate %.6f, reason %.6f, read back %.6f\n",
      s.train, s.generate_rules, s.populate, s.reason, s.read_back);
  if (!args.out.empty()) {
    std::printf("wrote %s/glass.ttl, glass.owl, glass-inferred.ttl, rules.txt\n", args.out.c_str());
  }
  for (std::size_t i = 0; i < run.instances; ++i) {
    if (run.kb_classes[i] != run.tree_classes[i]) {
      std::printf("  glass_%zu: tree '%s', knowledge base '%s'\n", i + 1,
                  run.tree_classes[i].c_str(), run.kb_classes[i].c_str());
    }
  }
  return 0;
}

}  // namespace

Command add_kb_command(CLI::App& app, const std::vector<KbSubcommandAdder>& more) {
  auto args = std::make_shared<KbArguments>();
  CLI::App* kb = app.add_subcommand(
      "kb",
      "Knowledge tier: reason over an ontology and its SWRL rules, check its consistency, run "
      "Experiment One (glass)");
  kb->require_subcommand(1);
  std::vector<Command> commands;

  CLI::App* re = kb->add_subcommand(
      "reason", "Materialise an ontology (Turtle, N-Triples or RDF/XML) with its SWRL rules");
  re->add_option("file", args->file, "Ontology file (.ttl, .nt, .rdf, .owl, .xml)")
      ->required()
      ->transform(existing_data_file());
  re->add_flag("--explain", args->explain, "Print each inferred triple with its rule and premises");
  re->add_flag("--json", args->json, "JSON instead of text");
  commands.push_back({re, [args] { return reason(*args); }});

  CLI::App* ch = kb->add_subcommand(
      "check",
      "Consistency: each rule that concludes false, with the facts that match it. Exit code 0 "
      "consistent, 3 inconsistent, 2 bad input");
  ch->add_option("file", args->file, "Ontology file (.ttl, .nt, .rdf, .owl, .xml)")
      ->required()
      ->transform(existing_data_file());
  ch->add_flag("--json", args->json, "JSON instead of text");
  commands.push_back({ch, [args] { return check(*args); }});

  CLI::App* gl = kb->add_subcommand(
      "glass",
      "Experiment One: J48 on the glass data, its leaves as SWRL rules in the glass ontology, "
      "every sample classified by the reasoner and compared with the tree");
  gl->add_option("--data", args->data, "Glass data set (ARFF)")
      ->capture_default_str()
      ->transform(existing_data_file());
  gl->add_option("--out", args->out,
                 "Directory for the populated ontology with its rules (glass.ttl, glass.owl), "
                 "the inferred triples and the rules in Protégé's syntax");
  gl->add_flag("--json", args->json,
               "JSON: instances, agreement (instances classified as the tree does), rules, "
               "seconds per step");
  commands.push_back({gl, [args] { return glass(*args); }});

  for (const KbSubcommandAdder& add : more) commands.push_back(add(*kb));
  return {kb, [commands] {
            for (const Command& c : commands) {
              if (c.parser->parsed()) return c.run();
            }
            return 2;
          }};
}

}  // namespace faultbench::app
