faultbench_add_test(scenarios_test SOURCES scenario_loader_test.cc LIBS faultbench::scenarios)
