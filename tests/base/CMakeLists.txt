faultbench_add_test(base_test SOURCES random_test.cc digest_test.cc file_bytes_test.cc utf8_test.cc
  LIBS faultbench::base)
