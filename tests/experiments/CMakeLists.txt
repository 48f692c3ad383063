# Experiment One and the ontology scaling test (experiments/).
foreach(t glass_ontology_test glass_experiment_test kb_scale_test)
  faultbench_add_test(experiments_${t} SOURCES ${t}.cc LIBS faultbench::experiments
    faultbench::diagnosis PREFIX experiments.)
endforeach()
