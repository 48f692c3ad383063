#include "ml/svm.h"

#include <libsvm/svm.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <ostream>

#include "base/check.h"
#include "base/error.h"
#include "ml/internal/model_io.h"
#include "ml/internal/text.h"

namespace faultbench::ml {

namespace internal {

// Owns a LIBSVM model, whichever way it was made: by svm_train (its support vectors point
// into the training problem's `nodes`, which are kept) or by read_model (LIBSVM's layout).
struct SvmModelHandle {
  svm_model* model = nullptr;
  std::vector<svm_node> nodes;  // the training problem's nodes (svm_train's SVs point here)
  std::vector<svm_node*> rows;
  std::vector<double> labels;
  ~SvmModelHandle() {
    if (model != nullptr) svm_free_and_destroy_model(&model);
  }
};

}  // namespace internal

namespace {

// LIBSVM draws the folds of its probability model from C's rand(): seed it right before each
// training, one training at a time, so that results depend only on the seed.
std::mutex& libsvm_mutex() {
  static std::mutex m;
  return m;
}

void silent(const char*) {}

// Sparse LIBSVM nodes of one encoded row (zeros left out), terminated by index -1.
void append_nodes(const double* x, std::size_t width, std::vector<svm_node>* nodes) {
  for (std::size_t c = 0; c < width; ++c) {
    if (x[c] != 0.0) nodes->push_back(svm_node{static_cast<int>(c + 1), x[c]});
  }
  nodes->push_back(svm_node{-1, 0.0});
}

template <typename T>
T* c_array(std::size_t n) {
  // T may itself be a pointer (LIBSVM's arrays of rows): sizeof(T) is meant.
  T* p = static_cast<T*>(
      std::calloc(n == 0 ? 1 : n, sizeof(T)));  // NOLINT(bugprone-sizeof-expression)
  FB_CHECK(p != nullptr);
  return p;
}

}  // namespace

Svm::Svm(SvmOptions options) : options_(options) {}
Svm::~Svm() = default;

void Svm::do_train(const Dataset& data) {
  encoder_.fit(data, Scaling::kUnit);
  std::vector<int> y;
  std::vector<double> weights;
  const Eigen::MatrixXd x = encoder_.encode_all(data, &y, &weights);
  // LIBSVM's C-SVC has no instance weights; training as if every weight were 1 would be wrong.
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (weights[i] != 1.0) {
      throw base::InputError(
          (data.relation.empty() ? std::string("training data") : data.relation) +
          ": an instance has weight " + internal::format_number(weights[i]) +
          "; the SVM (LIBSVM's C-SVC) takes no instance weights: use j48, nb, logistic or mlp, "
          "or data without weights");
    }
  }
  auto handle = std::make_unique<internal::SvmModelHandle>();
  model_.reset();
  std::vector<int> present;
  for (int c : y) {
    if (std::find(present.begin(), present.end(), c) == present.end()) present.push_back(c);
  }
  if (present.size() < 2) {
    single_class_ = present.empty() ? 0 : static_cast<std::size_t>(present[0]);
    return;
  }
  const Eigen::Index n = x.rows();
  const Eigen::MatrixXd xr = x.transpose();  // one encoded row per column, contiguous
  std::vector<std::size_t> starts;
  for (Eigen::Index i = 0; i < n; ++i) {
    starts.push_back(handle->nodes.size());
    append_nodes(xr.col(i).data(), encoder_.width(), &handle->nodes);
  }
  for (std::size_t s : starts) handle->rows.push_back(handle->nodes.data() + s);
  handle->labels.assign(y.begin(), y.end());
  svm_problem problem{static_cast<int>(n), handle->labels.data(), handle->rows.data()};
  svm_parameter param{};
  param.svm_type = C_SVC;
  param.kernel_type = options_.linear ? LINEAR : RBF;
  param.gamma = options_.gamma;
  param.cache_size = 100;
  param.eps = options_.tolerance;
  param.C = options_.c;
  param.shrinking = 1;
  param.probability = options_.probability ? 1 : 0;
  const char* error = svm_check_parameter(&problem, &param);
  FB_CHECK(error == nullptr);
  {
    const std::lock_guard<std::mutex> lock(libsvm_mutex());
    svm_set_print_string_function(&silent);
    std::srand(static_cast<unsigned>(options_.seed));
    handle->model = svm_train(&problem, &param);
  }
  model_ = std::move(handle);
}

std::vector<double> Svm::do_distribution(const std::vector<double>& row) const {
  const std::size_t classes = header().num_classes();
  std::vector<double> dist(classes, 0.0);
  if (model_ == nullptr) {
    dist[single_class_] = 1.0;
    return dist;
  }
  std::vector<double> x(encoder_.width());
  encoder_.encode(row, x.data());
  std::vector<svm_node> nodes;
  append_nodes(x.data(), x.size(), &nodes);
  const svm_model* m = model_->model;
  const int k = m->nr_class;
  if (options_.probability && svm_check_probability_model(m)) {
    std::vector<double> p(static_cast<std::size_t>(k));
    svm_predict_probability(m, nodes.data(), p.data());
    for (int i = 0; i < k; ++i)
      dist[static_cast<std::size_t>(m->label[i])] = p[static_cast<std::size_t>(i)];
    return dist;
  }
  // One-vs-one votes, normalised (Weka SMO's distribution without logistic models).
  const int pairs = k * (k - 1) / 2;
  std::vector<double> decision(static_cast<std::size_t>(pairs));
  svm_predict_values(m, nodes.data(), decision.data());
  std::size_t pair = 0;
  for (int i = 0; i < k; ++i) {
    for (int j = i + 1; j < k; ++j, ++pair) {
      dist[static_cast<std::size_t>(m->label[decision[pair] > 0 ? i : j])] += 1.0;
    }
  }
  for (double& d : dist) d /= static_cast<double>(pairs);
  return dist;
}

void Svm::write_model(std::ostream& out) const {
  out << internal::model_line(
             "options",
             {options_.c, options_.tolerance, options_.linear ? 1.0 : 0.0, options_.gamma,
              options_.probability ? 1.0 : 0.0, static_cast<double>(options_.seed)})
      << '\n';
  encoder_.write(out);
  if (model_ == nullptr) {
    out << internal::model_line("single_class", {static_cast<double>(single_class_)}) << '\n';
    return;
  }
  const svm_model* m = model_->model;
  const int k = m->nr_class, l = m->l, pairs = k * (k - 1) / 2;
  const bool prob = m->probA != nullptr && m->probB != nullptr;
  out << internal::model_line("libsvm",
                              {static_cast<double>(k), static_cast<double>(l), prob ? 1.0 : 0.0})
      << '\n';
  std::vector<double> labels, nsv;
  for (int i = 0; i < k; ++i) {
    labels.push_back(m->label[i]);
    nsv.push_back(m->nSV[i]);
  }
  out << internal::model_line("labels", labels) << '\n' << internal::model_line("nsv", nsv) << '\n';
  out << internal::model_line("rho", std::vector<double>(m->rho, m->rho + pairs)) << '\n';
  if (prob) {
    out << internal::model_line("prob_a", std::vector<double>(m->probA, m->probA + pairs)) << '\n';
    out << internal::model_line("prob_b", std::vector<double>(m->probB, m->probB + pairs)) << '\n';
  }
  for (int i = 0; i < l; ++i) {
    std::vector<double> v;
    v.reserve(static_cast<std::size_t>(k - 1));
    for (int j = 0; j < k - 1; ++j) v.push_back(m->sv_coef[j][i]);
    for (const svm_node* p = m->SV[i]; p->index != -1; ++p) {
      v.push_back(p->index);
      v.push_back(p->value);
    }
    out << internal::model_line("sv", v) << '\n';
  }
}

void Svm::read_model(internal::ModelReader& in) {
  const auto o = in.numbers("options", 6);
  options_ =
      SvmOptions{o[0], o[1], o[2] != 0.0, o[3], o[4] != 0.0, static_cast<std::uint64_t>(o[5])};
  encoder_.read(in, header());
  model_.reset();
  std::string key;
  const auto head = in.next_any(&key);
  const std::size_t classes = header().num_classes();
  if (key == "single_class") {
    if (head.size() != 1 || head[0] < 0 || head[0] >= static_cast<double>(classes)) {
      in.fail("bad single_class");
    }
    single_class_ = static_cast<std::size_t>(head[0]);
    return;
  }
  if (key != "libsvm" || head.size() != 3 || head[0] < 2 ||
      head[0] > static_cast<double>(classes) || head[1] < 1 || head[1] > 1e8) {
    in.fail("expected 'libsvm classes vectors probability'");
  }
  const int k = static_cast<int>(head[0]), l = static_cast<int>(head[1]);
  const bool prob = head[2] != 0.0;
  const auto pairs = static_cast<std::size_t>(k * (k - 1) / 2);
  const auto labels = in.numbers("labels", k);
  const auto nsv = in.numbers("nsv", k);
  const auto rho = in.numbers("rho", static_cast<long>(pairs));
  std::vector<double> prob_a, prob_b;
  if (prob) {
    prob_a = in.numbers("prob_a", static_cast<long>(pairs));
    prob_b = in.numbers("prob_b", static_cast<long>(pairs));
  }
  std::vector<std::vector<double>> vectors;
  std::size_t node_count = 0;
  for (int i = 0; i < l; ++i) {
    vectors.push_back(in.numbers("sv"));
    const std::size_t extra =
        vectors.back().size() -
        std::min<std::size_t>(vectors.back().size(), static_cast<std::size_t>(k - 1));
    if (vectors.back().size() < static_cast<std::size_t>(k - 1) || extra % 2 != 0)
      in.fail("bad support vector");
    node_count += extra / 2 + 1;
  }
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] < 0 || labels[i] >= static_cast<double>(classes) || nsv[i] < 0)
      in.fail("bad labels");
  }
  // Laid out as svm_load_model lays it out (free_sv = 1), so that LIBSVM frees it.
  auto handle = std::make_unique<internal::SvmModelHandle>();
  svm_model* m = c_array<svm_model>(1);
  m->param.svm_type = C_SVC;
  m->param.kernel_type = options_.linear ? LINEAR : RBF;
  m->param.gamma = options_.gamma;
  m->nr_class = k;
  m->l = l;
  m->free_sv = 1;
  m->label = c_array<int>(static_cast<std::size_t>(k));
  m->nSV = c_array<int>(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) {
    m->label[i] = static_cast<int>(labels[static_cast<std::size_t>(i)]);
    m->nSV[i] = static_cast<int>(nsv[static_cast<std::size_t>(i)]);
  }
  m->rho = c_array<double>(pairs);
  std::copy(rho.begin(), rho.end(), m->rho);
  if (prob) {
    m->probA = c_array<double>(pairs);
    m->probB = c_array<double>(pairs);
    std::copy(prob_a.begin(), prob_a.end(), m->probA);
    std::copy(prob_b.begin(), prob_b.end(), m->probB);
  }
  m->sv_coef = c_array<double*>(static_cast<std::size_t>(k - 1));
  for (int j = 0; j < k - 1; ++j) m->sv_coef[j] = c_array<double>(static_cast<std::size_t>(l));
  m->SV = c_array<svm_node*>(static_cast<std::size_t>(l));
  svm_node* space = c_array<svm_node>(node_count);
  handle->model = m;  // owned from here on, freed by LIBSVM
  std::size_t at = 0;
  for (int i = 0; i < l; ++i) {
    const auto& v = vectors[static_cast<std::size_t>(i)];
    for (int j = 0; j < k - 1; ++j) m->sv_coef[j][i] = v[static_cast<std::size_t>(j)];
    m->SV[i] = space + at;
    for (std::size_t p = static_cast<std::size_t>(k - 1); p + 1 < v.size(); p += 2) {
      if (v[p] < 1 || v[p] > static_cast<double>(encoder_.width()))
        in.fail("bad support vector index");
      space[at++] = svm_node{static_cast<int>(v[p]), v[p + 1]};
    }
    space[at++] = svm_node{-1, 0.0};
  }
  model_ = std::move(handle);
}

}  // namespace faultbench::ml
