# The knowledge tier: RDF store, RDF file reading and writing, the reasoner, SWRL rules, SPARQL.
# It knows nothing of robots or the simulator.

# The SPARQL 1.1 grammar (internal/sparql_grammar.yy), made into a parser by Bison at build
# time. Its header and source go under the build tree's generated/ folder, included as
# "kb/internal/sparql_grammar.h" like any other.
find_package(BISON 3.8 REQUIRED)
set(FAULTBENCH_KB_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${FAULTBENCH_KB_GENERATED}/kb/internal)
bison_target(sparql_grammar internal/sparql_grammar.yy
             ${FAULTBENCH_KB_GENERATED}/kb/internal/sparql_grammar.cc
             DEFINES_FILE ${FAULTBENCH_KB_GENERATED}/kb/internal/sparql_grammar.h
             COMPILE_FLAGS "-Wall -Werror")

add_library(faultbench_kb
  ${BISON_sparql_grammar_OUTPUTS}
  dictionary.cc
  internal/builtins.cc
  internal/exact_decimal.cc
  internal/string_builtins.cc
  internal/temporal_builtins.cc
  internal/uri_builtins.cc
  internal/xsd_datetime.cc
  internal/xsd_lexical.cc
  internal/iri_resolution.cc
  internal/join.cc
  internal/raptor_io.cc
  internal/query_terms.cc
  internal/rasqal_aggregates.cc
  internal/rasqal_functions.cc
  internal/rasqal_query.cc
  internal/rasqal_terms.cc
  internal/rule_plan.cc
  internal/rule_text.cc
  internal/serd_io.cc
  internal/sparql_eval.cc
  internal/sparql_group.cc
  internal/sparql_lexer.cc
  internal/sparql_parser.cc
  internal/sparql_paths.cc
  internal/sparql_rules.cc
  internal/sparql_translate.cc
  internal/sparql_syntax.cc
  triple_index.cc
  internal/owl_rl_rules.cc
  rdf_io.cc
  reasoner.cc
  rule.cc
  sparql.cc
  store.cc
  swrl.cc
  ontology_catalog.cc
  owl_rl_profile.cc
  swrl_write.cc
  term.cc
  xsd_number.cc
  internal/xsd_cast.cc
  tree_rules.cc
)
add_library(faultbench::kb ALIAS faultbench_kb)
target_include_directories(faultbench_kb PUBLIC ${FAULTBENCH_ROOT})
target_include_directories(faultbench_kb PRIVATE ${FAULTBENCH_KB_GENERATED})
target_link_libraries(faultbench_kb PUBLIC faultbench::base)
# Serd, Raptor, Rasqal, libxml2 and ICU stay private: no type of theirs appears in a public
# header.
target_link_libraries(faultbench_kb PRIVATE PkgConfig::SERD PkgConfig::RAPTOR2 PkgConfig::RASQAL
                                            PkgConfig::LIBXML2 PkgConfig::ICU)
