#include "ml/classifier.h"

#include <fstream>
#include <sstream>

#include "base/check.h"
#include "base/error.h"
#include "ml/arff.h"
#include "ml/internal/logistic.h"
#include "ml/internal/model_io.h"
#include "ml/internal/naive_bayes.h"
#include "ml/j48.h"
#include "ml/mlp.h"
#include "ml/svm.h"

namespace faultbench::ml {

using internal::Logistic;
using internal::NaiveBayes;

namespace {
constexpr const char* kMagic = "faultbench-ml-model";
constexpr int kFormatVersion = 1;
}  // namespace

Classifier::~Classifier() = default;

void Classifier::train(const Dataset& data) {
  require_classifiable(data, data.relation.empty() ? "training data" : data.relation);
  header_ = data.empty_copy();
  do_train(data);
  trained_ = true;
}

std::vector<double> Classifier::distribution(const std::vector<double>& row) const {
  FB_CHECK(trained_);
  FB_CHECK(row.size() == header_.num_attributes());
  return do_distribution(row);
}

std::size_t Classifier::predict(const std::vector<double>& row) const {
  const std::vector<double> d = distribution(row);
  std::size_t best = 0;
  for (std::size_t i = 1; i < d.size(); ++i) {
    if (d[i] > d[best]) best = i;
  }
  return best;
}

void Classifier::save(const std::string& path) const {
  FB_CHECK(trained_);
  std::ostringstream header;
  write_arff(header_, header);
  const std::string header_text = header.str();
  std::ofstream out(path);
  if (!out) throw base::InputError(path + ": cannot write the model file");
  std::size_t header_lines = 0;
  for (char c : header_text) header_lines += c == '\n';
  out << kMagic << ' ' << kFormatVersion << ' ' << algorithm() << '\n';
  out << "class_index " << header_.class_index << '\n';
  out << "header_lines " << header_lines << '\n' << header_text;
  write_model(out);
  if (!out) throw base::InputError(path + ": writing the model file failed");
}

std::vector<std::string> algorithm_names() { return {"j48", "nb", "svm", "logistic", "mlp"}; }

std::unique_ptr<Classifier> make_classifier(std::string_view algorithm) {
  if (algorithm == "j48") return std::make_unique<J48>();
  if (algorithm == "nb") return std::make_unique<NaiveBayes>();
  if (algorithm == "svm") return std::make_unique<Svm>();
  if (algorithm == "logistic") return std::make_unique<Logistic>();
  if (algorithm == "mlp") return std::make_unique<Mlp>();
  std::string known;
  for (const auto& n : algorithm_names()) known += (known.empty() ? "" : ", ") + n;
  throw base::InputError("unknown algorithm '" + std::string(algorithm) + "' (known: " + known +
                         ")");
}

std::unique_ptr<Classifier> load_classifier(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw base::InputError(path + ": cannot open the model file");
  std::string magic, algorithm;
  int version = 0;
  in >> magic >> version >> algorithm;
  if (magic != kMagic || version != kFormatVersion) {
    throw base::InputError(path + ":1: not a faultbench ML model (version " +
                           std::to_string(kFormatVersion) + ")");
  }
  in.ignore(1 << 20, '\n');
  std::unique_ptr<Classifier> model;
  try {
    model = make_classifier(algorithm);
  } catch (const base::InputError& e) {
    throw base::InputError(path + ":1: " + e.what());
  }
  internal::ModelReader reader(in, path, 1);
  const std::size_t class_index = reader.count("class_index");
  const std::size_t header_lines = reader.count("header_lines");
  // Three blank lines stand for the lines above, so that errors name the file's own lines.
  std::string header_text = "\n\n\n";
  for (std::size_t i = 0; i < header_lines; ++i) {
    std::string line;
    if (!std::getline(in, line)) reader.fail("the model's header ends early");
    header_text += line + '\n';
  }
  std::istringstream header_in(header_text);
  model->header_ = parse_arff(header_in, path);
  if (class_index >= model->header_.num_attributes()) reader.fail("class_index out of range");
  model->header_.class_index = class_index;
  internal::ModelReader body(in, path, 3 + static_cast<int>(header_lines));
  model->read_model(body);
  model->trained_ = true;
  return model;
}

}  // namespace faultbench::ml
