#include "ml/class_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace faultbench::ml {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Weka 3.8: a ratio with nothing in its denominator is undefined, not 0.
double ratio(double part, double whole) { return whole != 0.0 ? part / whole : kNan; }

// A point's precision and recall as Weka's TwoClassStats has them: 0 with an empty denominator.
double point_precision(const ThresholdPoint& p) {
  const double predicted = p.true_positives + p.false_positives;
  return predicted == 0.0 ? 0.0 : p.true_positives / predicted;
}
double point_recall(const ThresholdPoint& p) {
  const double positives = p.true_positives + p.false_negatives;
  return positives == 0.0 ? 0.0 : p.true_positives / positives;
}

}  // namespace

ClassStatistics class_statistics(const Evaluation& eval, std::size_t cls) {
  const auto& m = eval.confusion();
  const std::size_t n = eval.num_classes();
  double tp = 0.0, fn = 0.0, fp = 0.0, tn = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      const bool actual = i == cls, predicted = j == cls;
      (actual ? (predicted ? tp : fn) : (predicted ? fp : tn)) += m[i][j];
    }
  }
  ClassStatistics s;
  s.tp_rate = ratio(tp, tp + fn);
  s.fp_rate = ratio(fp, fp + tn);
  s.precision = ratio(tp, tp + fp);
  s.recall = s.tp_rate;
  s.f_measure = s.precision == 0.0 && s.recall == 0.0
                    ? 0.0
                    : 2.0 * s.precision * s.recall / (s.precision + s.recall);
  s.mcc = (tp * tn - fp * fn) / std::sqrt((tp + fp) * (tp + fn) * (tn + fp) * (tn + fn));
  const std::vector<ThresholdPoint> curve = threshold_curve(eval.predictions(), cls);
  s.roc_area = roc_area(curve);
  s.prc_area = prc_area(curve);
  return s;
}

ClassStatistics weighted_class_statistics(const Evaluation& eval) {
  const auto& m = eval.confusion();
  ClassStatistics sum;
  double total = 0.0;
  for (std::size_t c = 0; c < eval.num_classes(); ++c) {
    const double count = std::accumulate(m[c].begin(), m[c].end(), 0.0);
    total += count;
    if (!(count > 0.0)) continue;  // absent classes count for nothing, NaN or not
    const ClassStatistics s = class_statistics(eval, c);
    sum.tp_rate += count * s.tp_rate;
    sum.fp_rate += count * s.fp_rate;
    sum.precision += count * s.precision;
    sum.recall += count * s.recall;
    sum.f_measure += count * s.f_measure;
    sum.mcc += count * s.mcc;
    sum.roc_area += count * s.roc_area;
    sum.prc_area += count * s.prc_area;
  }
  for (double* f : {&sum.tp_rate, &sum.fp_rate, &sum.precision, &sum.recall, &sum.f_measure,
                    &sum.mcc, &sum.roc_area, &sum.prc_area}) {
    *f /= total;
  }
  return sum;
}

std::vector<ThresholdPoint> threshold_curve(const std::vector<Prediction>& predictions,
                                            std::size_t cls) {
  std::vector<ThresholdPoint> curve;
  if (predictions.empty()) return curve;
  double positives = 0.0, negatives = 0.0;
  for (const Prediction& p : predictions) {
    if (p.weight < 0.0) continue;
    (p.actual == cls ? positives : negatives) += p.weight;
  }
  const auto probability = [&](std::size_t i) { return predictions[i].distribution.at(cls); };
  std::vector<std::size_t> order(predictions.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return probability(a) < probability(b); });
  // Walking up the probabilities: at each new one, the instances below it turn negative.
  ThresholdPoint point{0.0, positives, 0.0, negatives, 0.0};
  double below_positive = 0.0, below_negative = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const double p = probability(order[k]);
    if (k == 0 || p > point.threshold) {
      point.true_positives -= below_positive;
      point.false_negatives += below_positive;
      point.false_positives -= below_negative;
      point.true_negatives += below_negative;
      point.threshold = p;
      curve.push_back(point);
      below_positive = below_negative = 0.0;
      if (k + 1 == order.size()) break;
    }
    const Prediction& pred = predictions[order[k]];
    if (pred.weight < 0.0) continue;
    (pred.actual == cls ? below_positive : below_negative) += pred.weight;
  }
  // And the threshold above them all, where nothing is positive.
  if (point.false_negatives != positives || point.true_negatives != negatives) {
    curve.push_back({probability(order.back()) + 10e-6, 0.0, positives, 0.0, negatives});
  }
  return curve;
}

double roc_area(const std::vector<ThresholdPoint>& curve) {
  if (curve.empty()) return kNan;
  const std::size_t n = curve.size();
  double area = 0.0, negatives_below = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    // The positives and negatives whose probability is this point's threshold.
    const double pos = curve[i].true_positives - (i + 1 < n ? curve[i + 1].true_positives : 0.0);
    const double neg = curve[i].false_positives - (i + 1 < n ? curve[i + 1].false_positives : 0.0);
    area += pos * (negatives_below + 0.5 * neg);
    negatives_below += neg;
  }
  return area / (curve.front().true_positives * curve.front().false_positives);
}

double prc_area(const std::vector<ThresholdPoint>& curve) {
  if (curve.empty()) return kNan;
  double area = 0.0;
  double last_recall = point_recall(curve.back());
  for (std::size_t i = curve.size() - 1; i-- > 0;) {
    const double recall = point_recall(curve[i]);
    area += point_precision(curve[i]) * (recall - last_recall);
    last_recall = recall;
  }
  return area == 0.0 ? kNan : area;
}

}  // namespace faultbench::ml
