faultbench_add_test(kb_store_test SOURCES store_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_rdf_io_test SOURCES rdf_io_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_reasoner_test SOURCES reasoner_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_jackal_ontology_test SOURCES jackal_ontology_test.cc LIBS faultbench::kb PREFIX kb.)
# The store's reader and writer as a command, for the Konclude tests' RDF/XML case.
add_executable(kb_rdf_rewrite rdf_rewrite_main.cc)
target_link_libraries(kb_rdf_rewrite PRIVATE faultbench::kb)

# The Jackal ontology checked by Konclude, an OWL 2 DL reasoner, through OwlConvert
# (tools/owl_convert). Each case is one ctest; the script says what each asserts.
set(konclude_cases
  ontology_consistent JackalOntologyKoncludeConsistent
  rdfxml_as_the_bench_writes_it JackalOntologyRdfXmlAsTheBenchWritesItLoadsInTheOwlApi
  disjoint_classes_clash JackalOntologyKoncludeDetectsDisjointClasses
  domain_clash JackalOntologyKoncludeDetectsDomainClash
  streamed_readings_consistent JackalOntologyKoncludeStreamedReadingsStayConsistent
  two_values_of_one_reading JackalOntologyKoncludeDetectsTwoValuesOfOneReading
  swrl_rules_dropped OwlConvertDropsSwrlRulesForKonclude
  undeclared_entity_rejected OwlConvertRejectsUndeclaredEntities
  non_rl_axiom_rejected OwlConvertRejectsNonRlAxioms)
if(FAULTBENCH_OWL_TOOLS_MISSING)
  # Missing tools fail the tests loudly: CI installs them with scripts/setup.sh.
  while(konclude_cases)
    list(POP_FRONT konclude_cases case name)
    add_test(NAME kb.${name}
             COMMAND sh -c "echo 'missing: ${FAULTBENCH_OWL_TOOLS_MISSING}; run scripts/setup.sh and configure again' >&2; exit 1")
  endwhile()
else()
  # Building the tools is a fixture, so `ctest -R kb.` works after building only some targets.
  add_test(NAME kb.OwlConvertBuilt
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR}
                   --target faultbench_owl_convert kb_rdf_rewrite)
  set_tests_properties(kb.OwlConvertBuilt PROPERTIES FIXTURES_SETUP owl_convert)
  while(konclude_cases)
    list(POP_FRONT konclude_cases case name)
    add_test(NAME kb.${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/jackal_konclude_test.sh ${case}
                     ${FAULTBENCH_OWL_CONVERT} ${FAULTBENCH_KONCLUDE} $<TARGET_FILE:kb_rdf_rewrite>
                     ${FAULTBENCH_ROOT}/kb/ontologies/jackal.ttl
                     ${CMAKE_CURRENT_BINARY_DIR}/konclude)
    set_tests_properties(kb.${name} PROPERTIES FIXTURES_REQUIRED owl_convert TIMEOUT 300)
  endwhile()
endif()
faultbench_add_test(kb_sparql_test SOURCES sparql_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_sparql_vs_rasqal_test SOURCES sparql_vs_rasqal_test.cc LIBS faultbench::kb PkgConfig::RASQAL PREFIX kb.)
faultbench_add_test(kb_builtins_test SOURCES builtins_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_owl_rl_rules_test SOURCES owl_rl_rules_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_incremental_test SOURCES incremental_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_swrl_test SOURCES swrl_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_tree_rules_test SOURCES tree_rules_test.cc LIBS faultbench::kb PREFIX kb.)
