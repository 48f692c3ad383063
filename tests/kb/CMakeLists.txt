faultbench_add_test(kb_store_test SOURCES store_test.cc LIBS faultbench::kb PREFIX kb.)
