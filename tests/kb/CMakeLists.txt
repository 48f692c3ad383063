faultbench_add_test(kb_store_test SOURCES store_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_rdf_io_test SOURCES rdf_io_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_reasoner_test SOURCES reasoner_test.cc LIBS faultbench::kb PREFIX kb.)
faultbench_add_test(kb_builtins_test SOURCES builtins_test.cc LIBS faultbench::kb PREFIX kb.)
