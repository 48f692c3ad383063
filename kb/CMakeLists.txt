# The knowledge tier: RDF store, RDF file reading and writing, and (to come) the reasoner and
# SPARQL. It knows nothing of robots or the simulator.
add_library(faultbench_kb
  dictionary.cc
  internal/triple_index.cc
  store.cc
  term.cc
)
add_library(faultbench::kb ALIAS faultbench_kb)
target_include_directories(faultbench_kb PUBLIC ${FAULTBENCH_ROOT})
target_link_libraries(faultbench_kb PUBLIC faultbench::base)
