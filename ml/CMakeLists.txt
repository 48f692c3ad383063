# The learning tier: data sets (ARFF, CSV), classifiers and their evaluation as Weka reports it.
# It knows nothing of robots or the simulator.
add_library(faultbench_ml
  arff.cc
  csv.cc
  class_statistics.cc
  classifier.cc
  dataset.cc
  evaluation.cc
  internal/c45.cc
  internal/model_io.cc
  internal/date_format.cc
  input_encoding.cc
  internal/text.cc
  j48.cc
  internal/logistic.cc
  internal/quasi_newton.cc
  mlp.cc
  internal/naive_bayes.cc
  svm.cc
  weka_text.cc
)
add_library(faultbench::ml ALIAS faultbench_ml)
target_include_directories(faultbench_ml PUBLIC ${FAULTBENCH_ROOT})
target_link_libraries(faultbench_ml PUBLIC faultbench::base Eigen3::Eigen)
# LIBSVM's CMake-less package: the library and its header under libsvm/.
find_library(FAULTBENCH_LIBSVM svm REQUIRED)
target_link_libraries(faultbench_ml PRIVATE ${FAULTBENCH_LIBSVM})
