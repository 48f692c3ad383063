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
    set_tests_properties(kb.${name} PROPERTIES LABELS external)
  endwhile()
else()
  # Building the tools is a fixture, so `ctest -R kb.` works after building only some targets.
  add_test(NAME kb.OwlConvertBuilt
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR}
                   --target faultbench_owl_convert kb_rdf_rewrite)
  set_tests_properties(kb.OwlConvertBuilt PROPERTIES FIXTURES_SETUP owl_convert LABELS external)
  while(konclude_cases)
    list(POP_FRONT konclude_cases case name)
    add_test(NAME kb.${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/jackal_konclude_test.sh ${case}
                     ${FAULTBENCH_OWL_CONVERT} ${FAULTBENCH_KONCLUDE} $<TARGET_FILE:kb_rdf_rewrite>
                     ${FAULTBENCH_ROOT}/kb/ontologies/jackal.ttl
                     ${CMAKE_CURRENT_BINARY_DIR}/konclude)
    set_tests_properties(kb.${name} PROPERTIES FIXTURES_REQUIRED owl_convert TIMEOUT 300
                                                LABELS external)
  endwhile()
endif()
