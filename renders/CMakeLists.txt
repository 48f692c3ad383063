# Read-only consumers of recorded runs: plots (PLplot), off-screen renders (OSMesa) and reports.
add_library(faultbench_renders
  internal/camera.cc
  campaign_plots.cc
  internal/class_colours.cc
  internal/image.cc
  internal/offscreen_renderer.cc
  internal/plot.cc
  report_document.cc
  run_frames.cc
  run_plots.cc
  run_record.cc
  run_report.cc
  run_timeline.cc
  internal/run_scene.cc
  run_video.cc
)
add_library(faultbench::renders ALIAS faultbench_renders)
target_include_directories(faultbench_renders PUBLIC ${FAULTBENCH_ROOT})
target_link_libraries(faultbench_renders
  PUBLIC faultbench::robots Eigen3::Eigen
  PRIVATE PkgConfig::PLPLOT PkgConfig::OSMESA PkgConfig::LIBPNG nlohmann_json::nlohmann_json)
