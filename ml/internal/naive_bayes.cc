#include "ml/internal/naive_bayes.h"

#include <algorithm>
#include <cmath>
#include <ostream>

#include "ml/internal/model_io.h"

namespace faultbench::ml::internal {

namespace {
constexpr double kDefaultPrecision = 0.01;
constexpr double kFloor = 1e-75;  // Weka's floor on a factor, and its underflow rescale

// The mean gap between distinct known values of an attribute (Weka's numeric precision).
double precision_of(const Dataset& data, std::size_t a) {
  std::vector<double> values;
  for (std::size_t i = 0; i < data.num_rows(); ++i) {
    if (data.class_of(i) >= 0 && !is_missing(data.rows[i][a])) values.push_back(data.rows[i][a]);
  }
  if (values.empty()) return kDefaultPrecision;
  std::sort(values.begin(), values.end());
  double delta_sum = 0.0;
  int distinct = 0;
  double last = values[0];
  for (std::size_t i = 1; i < values.size(); ++i) {
    if (values[i] != last) {
      delta_sum += values[i] - last;
      last = values[i];
      ++distinct;
    }
  }
  return distinct > 0 ? delta_sum / distinct : kDefaultPrecision;
}
}  // namespace

double normal_probability(double z) {
  // Cephes ndtr's split: erf near zero, erfc in the tails.
  const double x = z * M_SQRT1_2;
  const double ax = std::fabs(x);
  if (ax < M_SQRT1_2) return 0.5 + 0.5 * std::erf(x);
  const double y = 0.5 * std::erfc(ax);
  return x > 0 ? 1.0 - y : y;
}

NormalEstimator::NormalEstimator(double p) : precision(p), stddev(p / 6.0) {}

void NormalEstimator::add(double value, double weight) {
  if (weight == 0.0) return;
  value = std::nearbyint(value / precision) * precision;
  sum_of_weights += weight;
  sum_of_values += value * weight;
  sum_of_squares += value * value * weight;
  if (sum_of_weights > 0) {
    mean = sum_of_values / sum_of_weights;
    const double sd = std::sqrt(std::fabs(sum_of_squares - mean * sum_of_values) / sum_of_weights);
    // A zero spread says nothing of scale yet: keep the default.
    if (sd > 1e-10) stddev = std::max(precision / 6.0, sd);
  }
}

double NormalEstimator::probability(double value) const {
  value = std::nearbyint(value / precision) * precision;
  const double lower = (value - mean - precision / 2) / stddev;
  const double upper = (value - mean + precision / 2) / stddev;
  return normal_probability(upper) - normal_probability(lower);
}

void NaiveBayes::do_train(const Dataset& data) {
  const std::size_t classes = data.num_classes();
  const std::size_t atts = data.num_attributes();
  class_counts_.assign(classes, 1.0);
  normals_.assign(atts, {});
  counts_.assign(atts, {});
  for (std::size_t a = 0; a < atts; ++a) {
    if (a == data.class_index) continue;
    const Attribute& att = data.attributes[a];
    if (att.is_numeric()) {
      normals_[a].assign(classes, NormalEstimator(precision_of(data, a)));
    } else {
      counts_[a].assign(classes, std::vector<double>(att.values.size(), 1.0));
    }
  }
  for (std::size_t i = 0; i < data.num_rows(); ++i) {
    const int c = data.class_of(i);
    if (c < 0) continue;
    const auto cls = static_cast<std::size_t>(c);
    const double w = data.weights[i];
    for (std::size_t a = 0; a < atts; ++a) {
      const double v = data.rows[i][a];
      if (a == data.class_index || is_missing(v)) continue;
      if (!normals_[a].empty()) {
        normals_[a][cls].add(v, w);
      } else {
        counts_[a][cls][static_cast<std::size_t>(v)] += w;
      }
    }
    class_counts_[cls] += w;
  }
}

std::vector<double> NaiveBayes::do_distribution(const std::vector<double>& row) const {
  const std::size_t classes = class_counts_.size();
  double class_total = 0.0;
  for (double c : class_counts_) class_total += c;
  std::vector<double> probs(classes);
  for (std::size_t k = 0; k < classes; ++k) probs[k] = class_counts_[k] / class_total;
  for (std::size_t a = 0; a < row.size(); ++a) {
    if (a == header().class_index || is_missing(row[a])) continue;
    double max = 0.0;
    for (std::size_t k = 0; k < classes; ++k) {
      double p = 0.0;
      if (!normals_[a].empty()) {
        p = normals_[a][k].probability(row[a]);
      } else {
        const auto& counts = counts_[a][k];
        double total = 0.0;
        for (double c : counts) total += c;
        p = counts[static_cast<std::size_t>(row[a])] / total;
      }
      probs[k] *= std::max(kFloor, p);
      max = std::max(max, probs[k]);
    }
    if (max > 0 && max < kFloor) {
      for (double& p : probs) p *= 1e75;
    }
  }
  double sum = 0.0;
  for (double p : probs) sum += p;
  for (double& p : probs) p /= sum;
  return probs;
}

void NaiveBayes::write_model(std::ostream& out) const {
  out << internal::model_line("classes", class_counts_) << '\n';
  for (std::size_t a = 0; a < normals_.size(); ++a) {
    for (const auto& n : normals_[a]) {
      out << internal::model_line("normal", {static_cast<double>(a), n.precision, n.sum_of_weights,
                                             n.sum_of_values, n.sum_of_squares, n.mean, n.stddev})
          << '\n';
    }
    for (const auto& c : counts_[a]) out << internal::model_line("counts", c) << '\n';
  }
}

void NaiveBayes::read_model(internal::ModelReader& in) {
  const Dataset& h = header();
  const std::size_t classes = h.num_classes();
  class_counts_ = in.numbers("classes", static_cast<long>(classes));
  normals_.assign(h.num_attributes(), {});
  counts_.assign(h.num_attributes(), {});
  for (std::size_t a = 0; a < h.num_attributes(); ++a) {
    if (a == h.class_index) continue;
    const Attribute& att = h.attributes[a];
    for (std::size_t k = 0; k < classes; ++k) {
      if (att.is_numeric()) {
        const auto v = in.numbers("normal", 7);
        if (v[0] != static_cast<double>(a) || !(v[1] > 0) || !(v[6] > 0)) {
          in.fail("bad estimator for attribute '" + att.name + "'");
        }
        NormalEstimator n(v[1]);
        n.sum_of_weights = v[2];
        n.sum_of_values = v[3];
        n.sum_of_squares = v[4];
        n.mean = v[5];
        n.stddev = v[6];
        normals_[a].push_back(n);
      } else {
        counts_[a].push_back(in.numbers("counts", static_cast<long>(att.values.size())));
      }
    }
  }
}

}  // namespace faultbench::ml::internal
