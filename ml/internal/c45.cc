#include "ml/internal/c45.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "base/check.h"

namespace faultbench::ml::internal {

namespace {

// Weka's Utils comparisons: equal within 1e-6.
constexpr double kSmall = 1e-6;
bool eq(double a, double b) { return a - b < kSmall && b - a < kSmall; }
bool gr(double a, double b) { return a - b > kSmall; }
bool sm(double a, double b) { return b - a > kSmall; }
bool gr_or_eq(double a, double b) { return b - a < kSmall; }
bool sm_or_eq(double a, double b) { return a - b < kSmall; }

const double kLog2 = std::log(2.0);
// x log2 x, zero for tiny x (Weka's EntropyBasedSplitCrit.logFunc).
double log_func(double x) { return x < 1e-6 ? 0.0 : x * std::log(x) / kLog2; }

// Entropy sums in Weka's unnormalised form (bits times weight).
double old_ent(const Distribution& d) {
  double s = 0.0;
  for (double c : d.per_class) s += log_func(c);
  return log_func(d.total) - s;
}
double new_ent(const Distribution& d) {
  double s = 0.0;
  for (std::size_t b = 0; b < d.num_bags(); ++b) {
    for (double c : d.per_class_per_bag[b]) s += log_func(c);
    s -= log_func(d.per_bag[b]);
  }
  return -s;
}
// Information gain per instance, scaled by the fraction of instances with known values.
double info_gain(const Distribution& d, double total_weight, double old_entropy) {
  double numerator = old_entropy - new_ent(d);
  if (eq(numerator, 0.0)) return 0.0;
  const double unknown_rate = (total_weight - d.total) / total_weight;
  numerator *= 1.0 - unknown_rate;
  return numerator / d.total;
}
// Split information with the unknown-value instances as a bag of their own.
double gain_ratio(const Distribution& d, double total_weight, double gain) {
  double split_ent = 0.0;
  if (gr(d.total, 0.0)) {
    for (double b : d.per_bag) split_ent -= log_func(b);
    split_ent -= log_func(total_weight - d.total);
    split_ent += log_func(total_weight);
  }
  if (eq(split_ent, 0.0)) return 0.0;
  return gain / (split_ent / total_weight);
}

struct Context {
  const Dataset& data;
  const C45Options& options;
  std::size_t classes;
  std::size_t class_index;
};

std::size_t class_of(const Context& c, const WeightedRow& r) {
  return static_cast<std::size_t>(r.values[c.class_index]);
}

double sum_of_weights(const std::vector<WeightedRow>& rows) {
  double s = 0.0;
  for (const auto& r : rows) s += r.weight;
  return s;
}

// A candidate split of one attribute and its criteria.
struct Candidate {
  SplitModel model;
  double info_gain = 0.0;
  double gain_ratio = 0.0;
  bool valid = false;
};

Candidate evaluate_nominal(const Context& c, const std::vector<WeightedRow>& rows, std::size_t att,
                           double total_weight) {
  Candidate cand;
  Distribution d(c.data.attributes[att].values.size(), c.classes);
  for (const auto& r : rows) {
    const double v = r.values[att];
    if (!is_missing(v)) d.add(static_cast<std::size_t>(v), class_of(c, r), r.weight);
  }
  // At least two branches must hold min_num_obj instances.
  int big = 0;
  for (double b : d.per_bag) big += gr_or_eq(b, c.options.min_num_obj);
  if (big < 2) return cand;
  cand.info_gain = info_gain(d, total_weight, old_ent(d));
  cand.gain_ratio = gain_ratio(d, total_weight, cand.info_gain);
  cand.model.attribute = static_cast<int>(att);
  cand.model.numeric = false;
  cand.model.distribution = std::move(d);
  cand.valid = true;
  return cand;
}

Candidate evaluate_numeric(const Context& c, const std::vector<WeightedRow>& rows, std::size_t att,
                           double total_weight) {
  Candidate cand;
  // Known values in ascending order, then the missing ones.
  std::vector<std::size_t> order(rows.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double x = rows[a].values[att], y = rows[b].values[att];
    if (is_missing(x)) return false;
    if (is_missing(y)) return true;
    return x < y;
  });
  const auto value = [&](std::size_t i) { return rows[order[i]].values[att]; };
  Distribution d(2, c.classes);
  std::size_t first_miss = 0;
  while (first_miss < order.size() && !is_missing(value(first_miss))) {
    const WeightedRow& r = rows[order[first_miss]];
    d.add(1, class_of(c, r), r.weight);
    ++first_miss;
  }
  double min_split = 0.1 * d.total / static_cast<double>(c.classes);
  if (sm_or_eq(min_split, c.options.min_num_obj)) {
    min_split = c.options.min_num_obj;
  } else if (gr(min_split, 25.0)) {
    min_split = 25.0;
  }
  if (sm(static_cast<double>(first_miss), 2.0 * c.options.min_num_obj)) return cand;
  const double default_ent = old_ent(d);
  double best_gain = 0.0;
  long split_index = -1;
  long candidates = 0;
  std::size_t last = 0;
  for (std::size_t next = 1; next < first_miss; ++next) {
    if (value(next - 1) + 1e-5 < value(next)) {
      // Move rows [last, next) from the right branch to the left one.
      for (std::size_t i = last; i < next; ++i) {
        const WeightedRow& r = rows[order[i]];
        const std::size_t cls = class_of(c, r);
        d.per_class_per_bag[1][cls] -= r.weight;
        d.per_bag[1] -= r.weight;
        d.per_class_per_bag[0][cls] += r.weight;
        d.per_bag[0] += r.weight;
      }
      if (gr_or_eq(d.per_bag[0], min_split) && gr_or_eq(d.per_bag[1], min_split)) {
        const double gain = info_gain(d, total_weight, default_ent);
        if (gr(gain, best_gain)) {
          best_gain = gain;
          split_index = static_cast<long>(next) - 1;
        }
        ++candidates;
      }
      last = next;
    }
  }
  if (candidates == 0) return cand;
  // MDL correction: the cost of choosing among the candidate thresholds.
  if (c.options.mdl_correction) {
    best_gain -= std::log(static_cast<double>(candidates)) / kLog2 / total_weight;
  }
  if (sm_or_eq(best_gain, 0.0) || split_index < 0) return cand;
  const std::size_t s = static_cast<std::size_t>(split_index);
  double split_point = (value(s + 1) + value(s)) / 2.0;
  if (split_point == value(s + 1)) split_point = value(s);  // rounding swallowed the midpoint
  Distribution split(2, c.classes);
  for (std::size_t i = 0; i < first_miss; ++i) {
    const WeightedRow& r = rows[order[i]];
    split.add(i <= s ? 0 : 1, class_of(c, r), r.weight);
  }
  cand.info_gain = best_gain;
  cand.gain_ratio = gain_ratio(split, total_weight, best_gain);
  cand.model.attribute = static_cast<int>(att);
  cand.model.numeric = true;
  cand.model.split_point = split_point;
  cand.model.distribution = std::move(split);
  cand.valid = true;
  return cand;
}

// Spreads the rows with the split attribute missing over the bags in proportion to their weights.
void add_with_unknown(const Context& c, Distribution* d, const std::vector<WeightedRow>& rows,
                      std::size_t att) {
  std::vector<double> probs(d->num_bags());
  for (std::size_t b = 0; b < probs.size(); ++b) {
    probs[b] =
        eq(d->total, 0.0) ? 1.0 / static_cast<double>(probs.size()) : d->per_bag[b] / d->total;
  }
  for (const auto& r : rows) {
    if (!is_missing(r.values[att])) continue;
    const std::size_t cls = class_of(c, r);
    d->per_class[cls] += r.weight;
    d->total += r.weight;
    for (std::size_t b = 0; b < probs.size(); ++b) {
      const double w = probs[b] * r.weight;
      d->per_class_per_bag[b][cls] += w;
      d->per_bag[b] += w;
    }
  }
}

SplitModel no_split(const Context& c, const std::vector<WeightedRow>& rows) {
  SplitModel m;
  m.distribution = Distribution::of(rows, c.classes, c.class_index);
  return m;
}

SplitModel select_model(const Context& c, const std::vector<WeightedRow>& rows) {
  const Distribution check = Distribution::of(rows, c.classes, c.class_index);
  if (sm(check.total, 2.0 * c.options.min_num_obj) ||
      eq(check.total, check.per_class[check.max_class()])) {
    return no_split(c, rows);
  }
  const double all_count = static_cast<double>(c.data.num_rows());
  // Nominal attributes with many values count in the average gain only if all attributes do.
  bool multi_val = true;
  for (const Attribute& a : c.data.attributes) {
    if (a.is_numeric() || sm(static_cast<double>(a.values.size()), 0.3 * all_count)) {
      multi_val = false;
      break;
    }
  }
  const double total_weight = sum_of_weights(rows);
  std::vector<Candidate> cands(c.data.num_attributes());
  double average_gain = 0.0;
  int valid_models = 0;
  for (std::size_t a = 0; a < c.data.num_attributes(); ++a) {
    if (a == c.class_index) continue;
    const Attribute& att = c.data.attributes[a];
    cands[a] = att.is_numeric() ? evaluate_numeric(c, rows, a, total_weight)
                                : evaluate_nominal(c, rows, a, total_weight);
    if (cands[a].valid && (att.is_numeric() || multi_val ||
                           sm(static_cast<double>(att.values.size()), 0.3 * all_count))) {
      average_gain += cands[a].info_gain;
      ++valid_models;
    }
  }
  if (valid_models == 0) return no_split(c, rows);
  average_gain /= valid_models;
  double min_result = 0.0;
  int best = -1;
  for (std::size_t a = 0; a < cands.size(); ++a) {
    if (cands[a].valid && cands[a].info_gain >= average_gain - 1e-3 &&
        gr(cands[a].gain_ratio, min_result)) {
      best = static_cast<int>(a);
      min_result = cands[a].gain_ratio;
    }
  }
  if (best < 0 || eq(min_result, 0.0)) return no_split(c, rows);
  SplitModel model = std::move(cands[static_cast<std::size_t>(best)].model);
  add_with_unknown(c, &model.distribution, rows, static_cast<std::size_t>(best));
  if (model.numeric) {
    // C4.5 puts the threshold on the largest training value not above the midpoint. Weka
    // compares with its 1e-6 tolerance there (Utils.gr); an exact comparison keeps two values
    // closer than that from leaving the threshold below this node's left rows, which would send
    // every row down one branch and recurse for ever.
    double point = -std::numeric_limits<double>::max();
    for (const auto& row : c.data.rows) {
      const double v = row[static_cast<std::size_t>(best)];
      if (!is_missing(v) && v > point && sm_or_eq(v, model.split_point)) point = v;
    }
    model.split_point = point;
  }
  return model;
}

std::vector<std::vector<WeightedRow>> split_rows(const SplitModel& m,
                                                 const std::vector<WeightedRow>& rows) {
  std::vector<std::vector<WeightedRow>> subsets(m.num_subsets());
  for (const auto& r : rows) {
    const int s = m.which_subset(r.values);
    if (s >= 0) {
      subsets[static_cast<std::size_t>(s)].push_back(r);
      continue;
    }
    for (std::size_t b = 0; b < subsets.size(); ++b) {
      const double w = m.distribution.per_bag[b] / m.distribution.total;
      if (gr(w, 0.0)) subsets[b].push_back(WeightedRow{r.values, w * r.weight});
    }
  }
  return subsets;
}

std::unique_ptr<C45Node> build_tree(const Context& c, std::vector<WeightedRow> rows) {
  auto node = std::make_unique<C45Node>();
  node->model = select_model(c, rows);
  if (node->model.num_subsets() > 1) {
    node->is_leaf = false;
    auto subsets = split_rows(node->model, rows);
    for (auto& s : subsets) node->sons.push_back(build_tree(c, std::move(s)));
  } else {
    node->is_leaf = true;
    node->is_empty = eq(sum_of_weights(rows), 0.0);
  }
  node->train = std::move(rows);
  return node;
}

void make_leaf(C45Node* node) {
  node->sons.clear();
  node->is_leaf = true;
  // The leaf's distribution is the split's, its bags merged into one.
  const Distribution& split = node->model.distribution;
  SplitModel leaf;
  leaf.distribution = Distribution(1, split.per_class.size());
  leaf.distribution.per_class_per_bag[0] = split.per_class;
  leaf.distribution.per_bag[0] = split.total;
  leaf.distribution.per_class = split.per_class;
  leaf.distribution.total = split.total;
  node->model = std::move(leaf);
}

double training_errors(const C45Node& node) {
  if (node.is_leaf) return node.model.distribution.num_incorrect();
  double e = 0.0;
  for (const auto& s : node.sons) e += training_errors(*s);
  return e;
}

// Replaces subtrees that make no fewer training errors than a leaf would.
void collapse(C45Node* node) {
  if (node->is_leaf) return;
  const double subtree = training_errors(*node);
  const double leaf = node->model.distribution.num_incorrect();
  if (subtree >= leaf - 1e-3) {
    make_leaf(node);
  } else {
    for (auto& s : node->sons) collapse(s.get());
  }
}

double errors_for_distribution(const Distribution& d, double cf) {
  if (eq(d.total, 0.0)) return 0.0;
  return d.num_incorrect() + add_errs(d.total, d.num_incorrect(), cf);
}

double estimated_errors(const C45Node& node, double cf) {
  if (node.is_leaf) return errors_for_distribution(node.model.distribution, cf);
  double e = 0.0;
  for (const auto& s : node.sons) e += estimated_errors(*s, cf);
  return e;
}

// The split's distribution recomputed for other rows (Weka's resetDistribution).
Distribution distribution_for(const Context& c, const SplitModel& m,
                              const std::vector<WeightedRow>& rows) {
  if (m.attribute < 0) return Distribution::of(rows, c.classes, c.class_index);
  Distribution d(m.num_subsets(), c.classes);
  for (const auto& r : rows) {
    const int s = m.which_subset(r.values);
    if (s >= 0) d.add(static_cast<std::size_t>(s), class_of(c, r), r.weight);
  }
  add_with_unknown(c, &d, rows, static_cast<std::size_t>(m.attribute));
  return d;
}

// Estimated errors if `rows` went down this subtree (for subtree raising).
double errors_for_branch(const Context& c, C45Node* node, const std::vector<WeightedRow>& rows) {
  if (node->is_leaf) {
    return errors_for_distribution(Distribution::of(rows, c.classes, c.class_index),
                                   c.options.confidence);
  }
  Distribution other = distribution_for(c, node->model, rows);
  std::swap(node->model.distribution, other);
  const auto subsets = split_rows(node->model, rows);
  std::swap(node->model.distribution, other);
  double e = 0.0;
  for (std::size_t i = 0; i < node->sons.size(); ++i) {
    e += errors_for_branch(c, node->sons[i].get(), subsets[i]);
  }
  return e;
}

// Re-distributes `rows` down the subtree after it was raised.
void new_distribution(const Context& c, C45Node* node, std::vector<WeightedRow> rows) {
  node->model.distribution = distribution_for(c, node->model, rows);
  if (!node->is_leaf) {
    auto subsets = split_rows(node->model, rows);
    for (std::size_t i = 0; i < node->sons.size(); ++i) {
      new_distribution(c, node->sons[i].get(), std::move(subsets[i]));
    }
  } else if (!eq(sum_of_weights(rows), 0.0)) {
    node->is_empty = false;
  }
  node->train = std::move(rows);
}

void prune(const Context& c, C45Node* node) {
  if (node->is_leaf) return;
  for (auto& s : node->sons) prune(c, s.get());
  const double cf = c.options.confidence;
  const std::size_t largest = node->model.distribution.max_bag();
  const double errors_largest = c.options.subtree_raising
                                    ? errors_for_branch(c, node->sons[largest].get(), node->train)
                                    : std::numeric_limits<double>::max();
  const double errors_leaf = errors_for_distribution(node->model.distribution, cf);
  const double errors_tree = estimated_errors(*node, cf);
  if (sm_or_eq(errors_leaf, errors_tree + 0.1) && sm_or_eq(errors_leaf, errors_largest + 0.1)) {
    make_leaf(node);
    return;
  }
  if (sm_or_eq(errors_largest, errors_tree + 0.1)) {
    std::unique_ptr<C45Node> raised = std::move(node->sons[largest]);
    node->sons = std::move(raised->sons);
    node->model = std::move(raised->model);
    node->is_leaf = raised->is_leaf;
    new_distribution(c, node, std::move(node->train));
    prune(c, node);
  }
}

void clear_train(C45Node* node) {
  node->train.clear();
  node->train.shrink_to_fit();
  for (auto& s : node->sons) clear_train(s.get());
}

double probability(const C45Node& node, std::size_t cls, const double* values, double weight) {
  if (node.is_leaf) return weight * node.model.distribution.prob(cls);
  const int s = node.model.which_subset(values);
  if (s < 0) {
    double p = 0.0;
    for (std::size_t b = 0; b < node.sons.size(); ++b) {
      if (node.sons[b]->is_empty) continue;
      const double w = node.model.distribution.per_bag[b] / node.model.distribution.total;
      p += probability(*node.sons[b], cls, values, w * weight);
    }
    return p;
  }
  const std::size_t b = static_cast<std::size_t>(s);
  if (node.sons[b]->is_empty) return weight * node.model.distribution.prob(cls, b);
  return probability(*node.sons[b], cls, values, weight);
}

}  // namespace

Distribution::Distribution(std::size_t bags, std::size_t classes)
    : per_class_per_bag(bags, std::vector<double>(classes, 0.0)),
      per_bag(bags, 0.0),
      per_class(classes, 0.0) {}

Distribution Distribution::of(const std::vector<WeightedRow>& rows, std::size_t classes,
                              std::size_t class_index) {
  Distribution d(1, classes);
  for (const auto& r : rows) d.add(0, static_cast<std::size_t>(r.values[class_index]), r.weight);
  return d;
}

void Distribution::add(std::size_t bag, std::size_t cls, double weight) {
  per_class_per_bag[bag][cls] += weight;
  per_bag[bag] += weight;
  per_class[cls] += weight;
  total += weight;
}

std::size_t Distribution::max_class() const {
  double max = 0.0;
  std::size_t index = 0;
  for (std::size_t i = 0; i < per_class.size(); ++i) {
    if (gr(per_class[i], max)) {
      max = per_class[i];
      index = i;
    }
  }
  return index;
}

std::size_t Distribution::max_class(std::size_t bag) const {
  if (!gr(per_bag[bag], 0.0)) return max_class();
  double max = 0.0;
  std::size_t index = 0;
  for (std::size_t i = 0; i < per_class.size(); ++i) {
    if (gr(per_class_per_bag[bag][i], max)) {
      max = per_class_per_bag[bag][i];
      index = i;
    }
  }
  return index;
}

std::size_t Distribution::max_bag() const {
  double max = 0.0;
  std::size_t index = 0;
  for (std::size_t b = 0; b < per_bag.size(); ++b) {
    if (gr_or_eq(per_bag[b], max)) {
      max = per_bag[b];
      index = b;
    }
  }
  return index;
}

double Distribution::num_incorrect() const { return total - per_class[max_class()]; }

double Distribution::num_incorrect(std::size_t bag) const {
  return per_bag[bag] - per_class_per_bag[bag][max_class(bag)];
}

double Distribution::prob(std::size_t cls) const {
  return eq(total, 0.0) ? 0.0 : per_class[cls] / total;
}

double Distribution::prob(std::size_t cls, std::size_t bag) const {
  return gr(per_bag[bag], 0.0) ? per_class_per_bag[bag][cls] / per_bag[bag] : prob(cls);
}

int SplitModel::which_subset(const double* values) const {
  FB_CHECK(attribute >= 0);
  const double v = values[attribute];
  if (is_missing(v)) return -1;
  if (numeric) return v <= split_point ? 0 : 1;
  return static_cast<int>(v);
}

std::unique_ptr<C45Node> build_c45(const Dataset& data, const C45Options& options) {
  const Context c{data, options, data.num_classes(), data.class_index};
  std::vector<WeightedRow> rows;
  for (std::size_t i = 0; i < data.num_rows(); ++i) {
    if (data.class_of(i) >= 0) rows.push_back(WeightedRow{data.rows[i].data(), data.weights[i]});
  }
  std::unique_ptr<C45Node> root = build_tree(c, std::move(rows));
  collapse(root.get());
  if (options.prune) prune(c, root.get());
  clear_train(root.get());
  return root;
}

std::vector<double> c45_distribution(const C45Node& root, const double* values,
                                     std::size_t num_classes) {
  std::vector<double> d(num_classes);
  for (std::size_t k = 0; k < num_classes; ++k) d[k] = probability(root, k, values, 1.0);
  return d;
}

double add_errs(double n, double e, double cf) {
  FB_CHECK(cf > 0.0 && cf <= 0.5);
  if (e < 1.0) {
    // Interpolate between zero and one error (C4.5's rule for the pessimistic estimate).
    const double base = n * (1.0 - std::pow(cf, 1.0 / n));
    if (e == 0.0) return base;
    return base + e * (add_errs(n, 1.0, cf) - base);
  }
  if (e + 0.5 >= n) return std::max(n - e, 0.0);
  const double z = normal_inverse(1.0 - cf);
  const double f = (e + 0.5) / n;
  const double r =
      (f + (z * z) / (2 * n) + z * std::sqrt((f / n) - (f * f / n) + (z * z / (4 * n * n)))) /
      (1 + (z * z) / n);
  return (r * n) - e;
}

double normal_inverse(double p) {
  FB_CHECK(p > 0.0 && p < 1.0);
  // Acklam's rational approximation, then Newton steps on erfc to full double precision.
  static constexpr double kA[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                  -2.759285104469687e+02, 1.383577518672690e+02,
                                  -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double kB[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                  -1.556989798598866e+02, 6.680131188771972e+01,
                                  -1.328068155288572e+01};
  static constexpr double kC[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                  -2.400758277161838e+00, -2.549732539343734e+00,
                                  4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double kD[] = {7.784695709041462e-03, 3.224671290700398e-01,
                                  2.445134137142996e+00, 3.754408661907416e+00};
  double x = 0.0;
  if (p < 0.02425) {
    const double q = std::sqrt(-2 * std::log(p));
    x = (((((kC[0] * q + kC[1]) * q + kC[2]) * q + kC[3]) * q + kC[4]) * q + kC[5]) /
        ((((kD[0] * q + kD[1]) * q + kD[2]) * q + kD[3]) * q + 1);
  } else if (p <= 1 - 0.02425) {
    const double q = p - 0.5;
    const double r = q * q;
    x = (((((kA[0] * r + kA[1]) * r + kA[2]) * r + kA[3]) * r + kA[4]) * r + kA[5]) * q /
        (((((kB[0] * r + kB[1]) * r + kB[2]) * r + kB[3]) * r + kB[4]) * r + 1);
  } else {
    const double q = std::sqrt(-2 * std::log(1 - p));
    x = -(((((kC[0] * q + kC[1]) * q + kC[2]) * q + kC[3]) * q + kC[4]) * q + kC[5]) /
        ((((kD[0] * q + kD[1]) * q + kD[2]) * q + kD[3]) * q + 1);
  }
  for (int i = 0; i < 3; ++i) {
    const double err = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
    const double density = std::exp(-x * x / 2) / std::sqrt(2 * M_PI);
    x -= err / density;
  }
  return x;
}

}  // namespace faultbench::ml::internal
