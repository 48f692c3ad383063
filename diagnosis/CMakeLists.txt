# The diagnoser: the learning tier's models turned into the knowledge tier's rules, and the
# experiments that couple the two. It knows nothing of the simulator.
add_library(faultbench_diagnosis
  glass_experiment.cc
  glass_ontology.cc
  kb_scale.cc
  tree_to_rules.cc
)
add_library(faultbench::diagnosis ALIAS faultbench_diagnosis)
target_include_directories(faultbench_diagnosis PUBLIC ${FAULTBENCH_ROOT})
target_link_libraries(faultbench_diagnosis PUBLIC faultbench::ml faultbench::kb)
