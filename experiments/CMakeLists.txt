# Reproductions, not the online diagnoser: the reference paper's Experiment One (glass: J48 tree
# -> SWRL rules -> OWL ontology -> reasoner) and the ontology scaling test behind `kb scale`.
add_library(faultbench_experiments
  glass_experiment.cc
  glass_ontology.cc
  kb_scale.cc
)
add_library(faultbench::experiments ALIAS faultbench_experiments)
target_include_directories(faultbench_experiments PUBLIC ${FAULTBENCH_ROOT})
# diagnosis for the tree's decision paths (diagnosis/tree_to_rules.h), the coupling of ml and kb.
target_link_libraries(faultbench_experiments
  PUBLIC faultbench::ml faultbench::kb
  PRIVATE faultbench::diagnosis faultbench::base)
