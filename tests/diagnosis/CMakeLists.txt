faultbench_add_test(diagnosis_tree_to_rules_test SOURCES tree_to_rules_test.cc
  LIBS faultbench::diagnosis PREFIX diagnosis.)
faultbench_add_test(diagnosis_glass_ontology_test SOURCES glass_ontology_test.cc
  LIBS faultbench::diagnosis PREFIX diagnosis.)
faultbench_add_test(diagnosis_glass_experiment_test SOURCES glass_experiment_test.cc
  LIBS faultbench::diagnosis PREFIX diagnosis.)
