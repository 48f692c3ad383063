faultbench_add_test(kb_store_test SOURCES store_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_rdf_io_test SOURCES rdf_io_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_reasoner_test SOURCES reasoner_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_jackal_ontology_test SOURCES jackal_ontology_test.cc LIBS faultbench::kb PREFIX kb.)
# The Jackal ontology checked by Konclude, an OWL 2 DL reasoner, through OwlConvert
# (tools/owl_convert): `external` tests, registered with FAULTBENCH_EXTERNAL_TESTS.
if(FAULTBENCH_EXTERNAL_TESTS)
  add_subdirectory(konclude)
endif()
faultbench_add_test(kb_sparql_test SOURCES sparql_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_sparql_dataset_test SOURCES sparql_dataset_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_sparql_vs_rasqal_test SOURCES sparql_vs_rasqal_test.cc LIBS faultbench::kb PkgConfig::RASQAL PREFIX kb.)
faultbench_add_test(kb_builtins_test SOURCES builtins_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_string_builtins_test SOURCES string_builtins_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_temporal_builtins_test SOURCES temporal_builtins_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_uri_builtins_test SOURCES uri_builtins_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_exact_decimal_test SOURCES exact_decimal_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_xsd_lexical_test SOURCES xsd_lexical_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_owl_rl_rules_test SOURCES owl_rl_rules_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_incremental_test SOURCES incremental_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_swrl_test SOURCES swrl_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_tree_rules_test SOURCES tree_rules_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_ontology_catalog_test SOURCES ontology_catalog_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_xsd_number_test SOURCES xsd_number_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_owl_rl_profile_test SOURCES owl_rl_profile_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_sparql_parser_test SOURCES sparql_parser_test.cc LIBS faultbench::kb PREFIX kb.)
# The W3C SPARQL test suites, run from their manifests (tests/kb/w3c/w3c_sparql_test.cc).
faultbench_add_test(kb_w3c_sparql_test SOURCES w3c/w3c_sparql_test.cc w3c/manifest.cc
                    w3c/expected_results.cc
                    LIBS faultbench::kb PkgConfig::LIBXML2 nlohmann_json::nlohmann_json PREFIX kb.)
# The SPARQL grammar alone on the same suites' queries.
faultbench_add_test(kb_w3c_sparql_grammar_test SOURCES w3c/w3c_sparql_grammar_test.cc
                    w3c/manifest.cc LIBS faultbench::kb PREFIX kb.)
# Its report goes beside the executable wherever it is run from.
target_compile_definitions(kb_w3c_sparql_test PRIVATE
  FAULTBENCH_W3C_REPORT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
