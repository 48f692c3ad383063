faultbench_add_test(ml_data_test SOURCES arff_test.cc csv_test.cc LIBS faultbench::ml PREFIX ml.)
faultbench_add_test(ml_j48_test SOURCES j48_test.cc LIBS faultbench::ml PREFIX ml.)
faultbench_add_test(ml_evaluation_test SOURCES evaluation_test.cc LIBS faultbench::ml PREFIX ml.)
faultbench_add_test(ml_naive_bayes_test SOURCES naive_bayes_test.cc LIBS faultbench::ml PREFIX ml.)
