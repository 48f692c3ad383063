#include "ml/j48.h"

#include <cmath>
#include <cstdio>
#include <ostream>

#include "base/check.h"
#include "ml/internal/c45.h"
#include "ml/internal/model_io.h"
#include "ml/internal/text.h"

namespace faultbench::ml {

using internal::C45Node;

namespace {

// A weight as Java prints Math.rint(x * 100) / 100: "9.0", "1.33".
std::string java_rounded(double x) {
  const double r = std::nearbyint(x * 100.0) / 100.0;
  std::string s = internal::format_number(r);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

TreeCondition condition(const Dataset& h, const C45Node& node, std::size_t branch) {
  TreeCondition c;
  c.attribute = static_cast<std::size_t>(node.model.attribute);
  c.attribute_name = h.attributes[c.attribute].name;
  if (node.model.numeric) {
    c.op = branch == 0 ? TreeCondition::Op::kLessOrEqual : TreeCondition::Op::kGreater;
    c.threshold = node.model.split_point;
  } else {
    c.op = TreeCondition::Op::kEquals;
    c.value = branch;
    c.value_name = h.attributes[c.attribute].values[branch];
  }
  return c;
}

TreeLeaf leaf_of(const Dataset& h, const internal::Distribution& d, std::size_t bag) {
  TreeLeaf leaf;
  leaf.class_index = d.max_class(bag);
  leaf.class_name = h.class_attribute().values[leaf.class_index];
  leaf.weight = d.per_bag[bag];
  leaf.errors = d.num_incorrect(bag);
  return leaf;
}

std::string label(const TreeLeaf& leaf) {
  std::string s = leaf.class_name + " (" + java_rounded(leaf.weight);
  if (leaf.errors > 1e-6) s.append("/").append(java_rounded(leaf.errors));
  return s + ")";
}

void dump(const Dataset& h, const C45Node& node, int depth, std::string* out) {
  for (std::size_t i = 0; i < node.sons.size(); ++i) {
    *out += '\n';
    for (int j = 0; j < depth; ++j) *out += "|   ";
    *out += condition(h, node, i).text();
    if (node.sons[i]->is_leaf) {
      out->append(": ").append(label(leaf_of(h, node.model.distribution, i)));
    } else {
      dump(h, *node.sons[i], depth + 1, out);
    }
  }
}

void collect(const Dataset& h, const C45Node& node, std::vector<TreeCondition>* path,
             std::vector<TreeLeaf>* out) {
  for (std::size_t i = 0; i < node.sons.size(); ++i) {
    path->push_back(condition(h, node, i));
    if (node.sons[i]->is_leaf) {
      TreeLeaf leaf = leaf_of(h, node.model.distribution, i);
      leaf.conditions = *path;
      out->push_back(std::move(leaf));
    } else {
      collect(h, *node.sons[i], path, out);
    }
    path->pop_back();
  }
}

std::size_t count_leaves(const C45Node& n) {
  if (n.is_leaf) return 1;
  std::size_t s = 0;
  for (const auto& c : n.sons) s += count_leaves(*c);
  return s;
}

std::size_t count_nodes(const C45Node& n) {
  std::size_t s = 1;
  for (const auto& c : n.sons) s += count_nodes(*c);
  return s;
}

void write_node(const C45Node& n, std::ostream& out) {
  const auto& d = n.model.distribution;
  out << internal::model_line(
             "node",
             {n.is_leaf ? 1.0 : 0.0, n.is_empty ? 1.0 : 0.0, static_cast<double>(n.model.attribute),
              n.model.numeric ? 1.0 : 0.0, n.model.split_point, static_cast<double>(d.num_bags())})
      << '\n';
  for (const auto& bag : d.per_class_per_bag) out << internal::model_line("bag", bag) << '\n';
  for (const auto& s : n.sons) write_node(*s, out);
}

std::unique_ptr<C45Node> read_node(internal::ModelReader& in, const Dataset& h, int depth) {
  if (depth > 10000) in.fail("the tree is too deep");
  const auto v = in.numbers("node", 6);
  auto n = std::make_unique<C45Node>();
  n->is_leaf = v[0] != 0.0;
  n->is_empty = v[1] != 0.0;
  n->model.numeric = v[3] != 0.0;
  n->model.split_point = v[4];
  const std::size_t classes = h.num_classes();
  const double bags = v[5];
  if (bags < 1 || bags > 1e6 || bags != std::floor(bags)) in.fail("bad number of branches");
  const std::size_t nb = static_cast<std::size_t>(bags);
  if (!n->is_leaf) {
    if (v[2] < 0 || v[2] >= static_cast<double>(h.num_attributes()) || v[2] == h.class_index ||
        nb < 2) {
      in.fail("bad split attribute");
    }
    n->model.attribute = static_cast<int>(v[2]);
    const Attribute& att = h.attributes[static_cast<std::size_t>(n->model.attribute)];
    if (att.is_numeric() != n->model.numeric || (!att.is_numeric() && nb != att.values.size()) ||
        (att.is_numeric() && nb != 2)) {
      in.fail("split does not fit the attribute '" + att.name + "'");
    }
  }
  n->model.distribution = internal::Distribution(nb, classes);
  for (std::size_t b = 0; b < nb; ++b) {
    const auto w = in.numbers("bag", static_cast<long>(classes));
    for (std::size_t k = 0; k < classes; ++k) n->model.distribution.add(b, k, w[k]);
  }
  if (!n->is_leaf) {
    for (std::size_t b = 0; b < nb; ++b) n->sons.push_back(read_node(in, h, depth + 1));
  }
  return n;
}

}  // namespace

std::string weka_decimal(double value, int decimals) {
  const double scaled = value * std::pow(10.0, decimals);
  if (!(std::fabs(scaled) < 9.2e18)) return internal::format_number(value);
  // Java's (long)(x + 0.5) truncation, as Weka rounds, not lround's half-away rule.
  const long long p = scaled > 0 ? static_cast<long long>(scaled + 0.5)               // NOLINT
                                 : -static_cast<long long>(std::fabs(scaled) + 0.5);  // NOLINT
  std::string digits = std::to_string(p < 0 ? -p : p);
  if (decimals > 0) {
    if (digits.size() <= static_cast<std::size_t>(decimals)) {
      digits = std::string(static_cast<std::size_t>(decimals) + 1 - digits.size(), '0') + digits;
    }
    digits.insert(digits.size() - static_cast<std::size_t>(decimals), 1, '.');
    while (digits.back() == '0') digits.pop_back();
    if (digits.back() == '.') digits.pop_back();
  }
  return p < 0 ? std::string(1, '-').append(digits) : digits;
}

std::string TreeCondition::text() const {
  switch (op) {
    case Op::kLessOrEqual:
      return attribute_name + " <= " + weka_decimal(threshold, 6);
    case Op::kGreater:
      return attribute_name + " > " + weka_decimal(threshold, 6);
    case Op::kEquals:
      return attribute_name + " = " + value_name;
  }
  return {};
}

J48::J48(J48Options options) : options_(options) {}
J48::~J48() = default;

void J48::do_train(const Dataset& data) {
  internal::C45Options o;
  o.confidence = options_.confidence;
  o.min_num_obj = options_.min_num_obj;
  o.prune = options_.prune;
  o.subtree_raising = options_.subtree_raising;
  root_ = internal::build_c45(data, o);
}

std::vector<double> J48::do_distribution(const std::vector<double>& row) const {
  return internal::c45_distribution(*root_, row.data(), header().num_classes());
}

std::string J48::to_string() const {
  FB_CHECK(root_ != nullptr);
  std::string s = options_.prune ? "J48 pruned tree\n" : "J48 unpruned tree\n";
  s += "------------------\n";
  if (root_->is_leaf) {
    s.append(": ").append(label(leaf_of(header(), root_->model.distribution, 0)));
  } else {
    dump(header(), *root_, 0, &s);
  }
  s += "\n\nNumber of Leaves  : \t" + std::to_string(num_leaves()) + "\n";
  s += "\nSize of the tree : \t" + std::to_string(tree_size()) + "\n";
  return s;
}

std::size_t J48::num_leaves() const { return count_leaves(*root_); }
std::size_t J48::tree_size() const { return count_nodes(*root_); }

std::vector<TreeLeaf> J48::leaves() const {
  std::vector<TreeLeaf> out;
  if (root_->is_leaf) {
    out.push_back(leaf_of(header(), root_->model.distribution, 0));
    return out;
  }
  std::vector<TreeCondition> path;
  collect(header(), *root_, &path, &out);
  return out;
}

void J48::write_model(std::ostream& out) const {
  out << internal::model_line(
             "options", {options_.confidence, options_.min_num_obj, options_.prune ? 1.0 : 0.0,
                         options_.subtree_raising ? 1.0 : 0.0})
      << '\n';
  write_node(*root_, out);
}

void J48::read_model(internal::ModelReader& in) {
  const auto o = in.numbers("options", 4);
  options_.confidence = o[0];
  options_.min_num_obj = o[1];
  options_.prune = o[2] != 0.0;
  options_.subtree_raising = o[3] != 0.0;
  root_ = read_node(in, header(), 0);
}

}  // namespace faultbench::ml
