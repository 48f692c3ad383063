faultbench_add_test(renders_test SOURCES campaign_plots_test.cc offscreen_renderer_test.cc plot_test.cc run_frames_test.cc run_plots_test.cc
  run_report_test.cc run_video_test.cc
  LIBS faultbench::renders faultbench::scenarios PkgConfig::LIBPNG PREFIX renders.)
