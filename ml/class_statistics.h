#pragma once
// Per-class statistics as Weka 3.8 reports them under "=== Detailed Accuracy By Class ===":
// the rates, precision, recall and F-measure of the confusion matrix, the Matthews correlation
// coefficient, and the areas under the ROC and precision-recall curves of the recorded
// predictions (weka.classifiers.evaluation.Evaluation and ThresholdCurve). As in Weka 3.8, a
// figure whose denominator is zero is NaN (printed "?"), and the weighted average is over the
// classes present in the test data, each by its weight there, so a NaN of a present class makes
// the average NaN.

#include <cstddef>
#include <vector>

#include "ml/evaluation.h"

namespace faultbench::ml {

struct ClassStatistics {
  double tp_rate = 0.0;  // = recall
  double fp_rate = 0.0;
  double precision = 0.0;
  double recall = 0.0;
  double f_measure = 0.0;
  double mcc = 0.0;
  double roc_area = 0.0;
  double prc_area = 0.0;
};

// The statistics of class `cls` (positive) against all others.
ClassStatistics class_statistics(const Evaluation& eval, std::size_t cls);

// Each figure averaged over the classes, weighted by their weight in the confusion matrix.
ClassStatistics weighted_class_statistics(const Evaluation& eval);

// One point of a threshold curve: the weights predicted positive and negative at a threshold.
struct ThresholdPoint {
  double threshold = 0.0;  // the class probability at or above which an instance is positive
  double true_positives = 0.0, false_negatives = 0.0;
  double false_positives = 0.0, true_negatives = 0.0;
};

// Weka's ThresholdCurve.getCurve for class `cls`: one point per distinct predicted probability
// of the class, in increasing threshold, then the point where nothing is positive. Predictions
// with a negative weight are left out, as Weka leaves them.
std::vector<ThresholdPoint> threshold_curve(const std::vector<Prediction>& predictions,
                                            std::size_t cls);

// The area under the ROC curve (the Wilcoxon-Mann-Whitney statistic, ties counting half) and
// under the precision-recall curve (precision times each step of recall, from the highest
// threshold down), as ThresholdCurve.getROCArea and getPRCArea; NaN when undefined.
double roc_area(const std::vector<ThresholdPoint>& curve);
double prc_area(const std::vector<ThresholdPoint>& curve);

}  // namespace faultbench::ml
