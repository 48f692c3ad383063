# The knowledge tier: RDF store, RDF file reading and writing, the reasoner, SWRL rules, SPARQL.
# It knows nothing of robots or the simulator.
add_library(faultbench_kb
  dictionary.cc
  internal/builtins.cc
  internal/string_builtins.cc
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
target_link_libraries(faultbench_kb PUBLIC faultbench::base)
# Serd, Raptor, Rasqal, libxml2 and ICU stay private: no type of theirs appears in a public
# header.
target_link_libraries(faultbench_kb PRIVATE PkgConfig::SERD PkgConfig::RAPTOR2 PkgConfig::RASQAL
                                            PkgConfig::LIBXML2 PkgConfig::ICU)
