faultbench_add_test(renders_test SOURCES plot_test.cc run_plots_test.cc
  LIBS faultbench::renders faultbench::scenarios PkgConfig::LIBPNG PREFIX renders.)
