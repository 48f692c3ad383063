#include "ml/evaluation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "base/check.h"
#include "base/error.h"
#include "ml/internal/java_random.h"

namespace faultbench::ml {

namespace {

Dataset subset(const Dataset& data, const std::vector<std::size_t>& order, std::size_t begin,
               std::size_t end) {
  Dataset s = data.empty_copy();
  for (std::size_t i = begin; i < end; ++i) s.add_row(data.rows[order[i]], data.weights[order[i]]);
  return s;
}

// Weka's Instances.randomize: Fisher-Yates from the end with java.util.Random.nextInt.
void randomize(std::vector<std::size_t>* order, internal::JavaRandom* random) {
  for (std::size_t j = order->size(); j-- > 1;) {
    const auto k = static_cast<std::size_t>(random->next_int(static_cast<std::int32_t>(j + 1)));
    std::swap((*order)[j], (*order)[k]);
  }
}

// Weka's fold bounds: the first n % folds folds get one extra instance.
std::size_t fold_begin(std::size_t n, std::size_t folds, std::size_t fold) {
  return fold * (n / folds) + std::min(fold, n % folds);
}

double fraction_pct(double part, double whole) { return whole > 0 ? 100.0 * part / whole : 0.0; }

}  // namespace

Evaluation::Evaluation(const Dataset& header)
    : num_classes_(header.num_classes()),
      class_names_(header.class_attribute().values),
      priors_(num_classes_, 1.0),
      priors_sum_(static_cast<double>(num_classes_)),
      confusion_(num_classes_, std::vector<double>(num_classes_, 0.0)) {
  FB_CHECK(num_classes_ > 0);
}

void Evaluation::set_priors(const Dataset& train) {
  FB_CHECK(train.num_classes() == num_classes_);
  std::fill(priors_.begin(), priors_.end(), 1.0);
  priors_sum_ = static_cast<double>(num_classes_);
  for (std::size_t i = 0; i < train.num_rows(); ++i) {
    const int c = train.class_of(i);
    if (c < 0) continue;
    priors_[static_cast<std::size_t>(c)] += train.weights[i];
    priors_sum_ += train.weights[i];
  }
}

void Evaluation::add(const std::vector<double>& predicted, std::size_t actual, double weight) {
  FB_CHECK(predicted.size() == num_classes_ && actual < num_classes_);
  int predicted_class = -1;
  double best = 0.0;
  for (std::size_t k = 0; k < num_classes_; ++k) {
    if (predicted[k] > best) {
      predicted_class = static_cast<int>(k);
      best = predicted[k];
    }
  }
  with_class_ += weight;
  predictions_.push_back({predicted, actual, weight});
  if (predicted_class < 0) {
    unclassified_ += weight;
    return;
  }
  // Errors over the whole distribution against the 0/1 vector of the actual class.
  double abs_err = 0.0, sqr_err = 0.0, prior_abs = 0.0, prior_sqr = 0.0;
  for (std::size_t k = 0; k < num_classes_; ++k) {
    const double target = k == actual ? 1.0 : 0.0;
    const double diff = predicted[k] - target;
    abs_err += std::fabs(diff);
    sqr_err += diff * diff;
    const double prior_diff = priors_[k] / priors_sum_ - target;
    prior_abs += std::fabs(prior_diff);
    prior_sqr += prior_diff * prior_diff;
  }
  const double n = static_cast<double>(num_classes_);
  sum_abs_err_ += weight * abs_err / n;
  sum_sqr_err_ += weight * sqr_err / n;
  sum_prior_abs_err_ += weight * prior_abs / n;
  sum_prior_sqr_err_ += weight * prior_sqr / n;
  confusion_[actual][static_cast<std::size_t>(predicted_class)] += weight;
  if (static_cast<std::size_t>(predicted_class) == actual) {
    correct_ += weight;
  } else {
    incorrect_ += weight;
  }
}

void Evaluation::add_predictions(const Classifier& model, const Dataset& test) {
  for (std::size_t i = 0; i < test.num_rows(); ++i) {
    const int c = test.class_of(i);
    if (c < 0) {
      missing_class_ += test.weights[i];
      continue;
    }
    add(model.distribution(test.rows[i]), static_cast<std::size_t>(c), test.weights[i]);
  }
}

double Evaluation::correct_pct() const { return fraction_pct(correct_, with_class_); }
double Evaluation::incorrect_pct() const { return fraction_pct(incorrect_, with_class_); }

double Evaluation::kappa() const {
  std::vector<double> rows(num_classes_, 0.0), cols(num_classes_, 0.0);
  double total = 0.0;
  for (std::size_t i = 0; i < num_classes_; ++i) {
    for (std::size_t j = 0; j < num_classes_; ++j) {
      rows[i] += confusion_[i][j];
      cols[j] += confusion_[i][j];
      total += confusion_[i][j];
    }
  }
  double agree = 0.0, chance = 0.0;
  for (std::size_t i = 0; i < num_classes_; ++i) {
    chance += rows[i] * cols[i];
    agree += confusion_[i][i];
  }
  chance /= total * total;
  agree /= total;
  return chance < 1.0 ? (agree - chance) / (1.0 - chance) : 1.0;
}

double Evaluation::mean_absolute_error() const {
  return sum_abs_err_ / (with_class_ - unclassified_);
}
double Evaluation::root_mean_squared_error() const {
  return std::sqrt(sum_sqr_err_ / (with_class_ - unclassified_));
}
double Evaluation::relative_absolute_error_pct() const {
  return 100.0 * mean_absolute_error() / (sum_prior_abs_err_ / with_class_);
}
double Evaluation::root_relative_squared_error_pct() const {
  return 100.0 * root_mean_squared_error() / std::sqrt(sum_prior_sqr_err_ / with_class_);
}

double Evaluation::precision(std::size_t cls) const {
  double column = 0.0;
  for (std::size_t i = 0; i < num_classes_; ++i) column += confusion_[i][cls];
  return column > 0 ? confusion_[cls][cls] / column : 0.0;
}

double Evaluation::recall(std::size_t cls) const {
  double row = 0.0;
  for (std::size_t j = 0; j < num_classes_; ++j) row += confusion_[cls][j];
  return row > 0 ? confusion_[cls][cls] / row : 0.0;
}

double Evaluation::f_measure(std::size_t cls) const {
  const double p = precision(cls), r = recall(cls);
  return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
}

std::string Evaluation::summary_text() const {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "Correctly Classified Instances   %12.0f   %12.4f %%\n"
                "Incorrectly Classified Instances %12.0f   %12.4f %%\n"
                "Kappa statistic                  %12.4f\n"
                "Mean absolute error              %12.4f\n"
                "Root mean squared error          %12.4f\n"
                "Relative absolute error          %12.4f %%\n"
                "Root relative squared error      %12.4f %%\n"
                "Total Number of Instances        %12.0f\n",
                correct_, correct_pct(), incorrect_, incorrect_pct(), kappa(),
                mean_absolute_error(), root_mean_squared_error(), relative_absolute_error_pct(),
                root_relative_squared_error_pct(), with_class_);
  return buf;
}

std::string Evaluation::confusion_text() const {
  std::string s;
  char buf[64];
  for (std::size_t j = 0; j < num_classes_; ++j) {
    std::snprintf(buf, sizeof buf, " %4c", static_cast<char>('a' + j % 26));
    s += buf;
  }
  s += "   <-- classified as\n";
  for (std::size_t i = 0; i < num_classes_; ++i) {
    for (std::size_t j = 0; j < num_classes_; ++j) {
      std::snprintf(buf, sizeof buf, " %4.0f", confusion_[i][j]);
      s += buf;
    }
    std::snprintf(buf, sizeof buf, " |  %c = ", static_cast<char>('a' + i % 26));
    s += buf + class_names_[i] + "\n";
  }
  return s;
}

std::string Evaluation::class_details_text() const {
  std::string s = "Precision  Recall  F-Measure  Class\n";
  char buf[128];
  for (std::size_t k = 0; k < num_classes_; ++k) {
    std::snprintf(buf, sizeof buf, "%9.3f %7.3f %10.3f  ", precision(k), recall(k), f_measure(k));
    s += buf + class_names_[k] + "\n";
  }
  return s;
}

std::vector<std::size_t> weka_cv_order(const Dataset& data, int folds, std::int64_t seed) {
  internal::JavaRandom random(seed);
  std::vector<std::size_t> order(data.num_rows());
  std::iota(order.begin(), order.end(), 0);
  randomize(&order, &random);
  // Weka's stratify: group the classes in order of first appearance, then deal them out.
  const auto same_class = [&](std::size_t a, std::size_t b) {
    const int x = data.class_of(a), y = data.class_of(b);
    return x == y;
  };
  std::size_t index = 1;
  while (index < order.size()) {
    const std::size_t first = order[index - 1];
    for (std::size_t j = index; j < order.size(); ++j) {
      if (same_class(first, order[j])) {
        std::swap(order[index], order[j]);
        ++index;
      }
    }
    ++index;
  }
  std::vector<std::size_t> dealt;
  dealt.reserve(order.size());
  for (std::size_t start = 0; dealt.size() < order.size(); ++start) {
    for (std::size_t j = start; j < order.size(); j += static_cast<std::size_t>(folds)) {
      dealt.push_back(order[j]);
    }
  }
  return dealt;
}

Evaluation cross_validate(const ClassifierFactory& make, const Dataset& data, int folds,
                          std::int64_t seed) {
  require_classifiable(data, data.relation);
  if (folds < 2 || static_cast<std::size_t>(folds) > data.num_rows()) {
    throw base::InputError("cross-validation needs 2 to " + std::to_string(data.num_rows()) +
                           " folds, not " + std::to_string(folds));
  }
  // The same java.util.Random shuffles the data, then each training fold (Weka's trainCV).
  internal::JavaRandom random(seed);
  std::vector<std::size_t> order = weka_cv_order(data, folds, seed);
  {
    std::vector<std::size_t> scratch(data.num_rows());
    randomize(&scratch, &random);  // advance past the shuffle weka_cv_order made
  }
  Evaluation eval(data);
  const std::size_t n = data.num_rows();
  const auto f = static_cast<std::size_t>(folds);
  for (std::size_t i = 0; i < f; ++i) {
    const std::size_t begin = fold_begin(n, f, i), end = fold_begin(n, f, i + 1);
    std::vector<std::size_t> train_order;
    train_order.insert(train_order.end(), order.begin(), order.begin() + static_cast<long>(begin));
    train_order.insert(train_order.end(), order.begin() + static_cast<long>(end), order.end());
    randomize(&train_order, &random);
    const Dataset train = subset(data, train_order, 0, train_order.size());
    const Dataset test = subset(data, order, begin, end);
    eval.set_priors(train);
    std::unique_ptr<Classifier> model = make();
    model->train(train);
    eval.add_predictions(*model, test);
  }
  return eval;
}

Evaluation percentage_split(const ClassifierFactory& make, const Dataset& data, double percent,
                            std::int64_t seed) {
  if (!(percent > 0 && percent < 100)) {
    throw base::InputError("the percentage split must be in (0, 100), not " +
                           std::to_string(percent));
  }
  internal::JavaRandom random(seed);
  std::vector<std::size_t> order(data.num_rows());
  std::iota(order.begin(), order.end(), 0);
  randomize(&order, &random);
  const auto train_size =
      static_cast<std::size_t>(std::llround(static_cast<double>(data.num_rows()) * percent / 100));
  return train_test(make, subset(data, order, 0, train_size),
                    subset(data, order, train_size, order.size()));
}

Evaluation train_test(const ClassifierFactory& make, const Dataset& train, const Dataset& test) {
  const Dataset conformed =
      conform_to(train, test, test.relation.empty() ? "test data" : test.relation);
  Evaluation eval(train);
  eval.set_priors(train);
  std::unique_ptr<Classifier> model = make();
  model->train(train);
  eval.add_predictions(*model, conformed);
  return eval;
}

double build_seconds(const ClassifierFactory& make, const Dataset& data) {
  std::unique_ptr<Classifier> model = make();
  const auto start = std::chrono::steady_clock::now();
  model->train(data);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace faultbench::ml
