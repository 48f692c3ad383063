#include "app/ml_command.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/data_files.h"
#include "base/error.h"
#include "ml/class_statistics.h"
#include "ml/csv.h"
#include "ml/evaluation.h"
#include "ml/j48.h"
#include "ml/mlp.h"
#include "ml/svm.h"
#include "ml/weka_text.h"

namespace faultbench::app {

namespace {

struct MlArguments {
  std::string data;
  std::string algorithms = "j48,nb,svm,logistic,mlp";
  int folds = 10;
  std::int64_t seed = 1;
  std::string test;
  std::optional<double> split;
  bool json = false;
  bool weka = false;
  std::string algorithm = "j48";
  ml::J48Options j48;
  ml::MlpOptions mlp;
  std::string mlp_hidden;  // comma-separated units per hidden layer
  ml::SvmOptions svm;
  std::string model;
  std::string class_attribute = "last";  // Weka's -c: first, last or a 1-based index
};

// A data set with the class attribute the command line names (Weka's -c), the last by default.
ml::Dataset read_with_class(const std::string& path, const MlArguments& args) {
  ml::Dataset data = ml::read_dataset(path);
  const std::string& c = args.class_attribute;
  const std::size_t n = data.num_attributes();
  std::size_t index = n - 1;
  if (c == "first") {
    index = 0;
  } else if (c != "last") {
    std::size_t used = 0;
    long long value = 0;
    try {
      value = std::stoll(c, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != c.size() || value < 1 || static_cast<unsigned long long>(value) > n) {
      throw base::InputError("--class: '" + c + "' is not first, last or an attribute number of " +
                             path + " (1 to " + std::to_string(n) + ")");
    }
    index = static_cast<std::size_t>(value - 1);
  }
  data.class_index = index;
  ml::require_classifiable(data, path);
  return data;
}

// A classifier by name, the MLP and the SVM with the options given on the command line.
std::unique_ptr<ml::Classifier> make(const std::string& name, const MlArguments& args) {
  if (name == "svm") return std::make_unique<ml::Svm>(args.svm);
  if (name != "mlp") return ml::make_classifier(name);
  ml::MlpOptions options = args.mlp;
  std::stringstream in(args.mlp_hidden);
  for (std::string item; std::getline(in, item, ',');) {
    std::size_t used = 0;
    int units = 0;
    try {
      units = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || units < 1) {
      throw base::InputError("--mlp-hidden: '" + item + "' is not a positive number of units");
    }
    options.hidden.push_back(units);
  }
  return std::make_unique<ml::Mlp>(options);
}

std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  if (out.empty()) throw base::InputError("--algorithms: no algorithm given");
  return out;
}

// A class's figures (or their weighted averages) under Weka's names; an undefined one is null.
nlohmann::json statistics_json(const ml::ClassStatistics& s) {
  const auto value = [](double v) { return std::isnan(v) ? nlohmann::json() : nlohmann::json(v); };
  return {{"tp_rate", value(s.tp_rate)},     {"fp_rate", value(s.fp_rate)},
          {"precision", value(s.precision)}, {"recall", value(s.recall)},
          {"f_measure", value(s.f_measure)}, {"mcc", value(s.mcc)},
          {"roc_area", value(s.roc_area)},   {"prc_area", value(s.prc_area)}};
}

struct Row {
  std::string algorithm;
  ml::Evaluation eval;
  double build_seconds;
};

int evaluate(const MlArguments& args) {
  const ml::Dataset data = read_with_class(args.data, args);
  const std::vector<std::string> names = split_list(args.algorithms);
  for (const auto& n : names) make(n, args);  // unknown names and options fail before any work
  std::optional<ml::Dataset> test;
  if (!args.test.empty()) test = read_with_class(args.test, args);
  std::string protocol;
  if (test) {
    protocol = "test set " + args.test;
  } else if (args.split) {
    protocol = std::to_string(static_cast<int>(*args.split)) + " % split, seed " +
               std::to_string(args.seed);
  } else {
    protocol =
        std::to_string(args.folds) + "-fold cross-validation, seed " + std::to_string(args.seed);
  }
  std::vector<Row> rows;
  for (const auto& name : names) {
    const ml::ClassifierFactory factory = [&name, &args] { return make(name, args); };
    ml::Evaluation eval = test         ? ml::train_test(factory, data, *test)
                          : args.split ? ml::percentage_split(factory, data, *args.split, args.seed)
                                       : ml::cross_validate(factory, data, args.folds, args.seed);
    rows.push_back(Row{name, std::move(eval), ml::build_seconds(factory, data)});
  }
  if (args.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const Row& r : rows) {
      nlohmann::json classes = nlohmann::json::array();
      for (std::size_t k = 0; k < r.eval.num_classes(); ++k) {
        nlohmann::json c = statistics_json(ml::class_statistics(r.eval, k));
        c["class"] = r.eval.class_names()[k];
        classes.push_back(std::move(c));
      }
      out.push_back({{"algorithm", r.algorithm},
                     {"correct_pct", r.eval.correct_pct()},
                     {"incorrect_pct", r.eval.incorrect_pct()},
                     {"kappa", r.eval.kappa()},
                     {"mae", r.eval.mean_absolute_error()},
                     {"rmse", r.eval.root_mean_squared_error()},
                     {"rae_pct", r.eval.relative_absolute_error_pct()},
                     {"rrse_pct", r.eval.root_relative_squared_error_pct()},
                     {"build_seconds", r.build_seconds},
                     {"confusion", r.eval.confusion()},
                     {"classes", classes},
                     {"weighted", statistics_json(ml::weighted_class_statistics(r.eval))}});
    }
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  if (args.weka) {
    const char* title = test         ? ml::kWekaTestSetTitle
                        : args.split ? ml::kWekaTestSplitTitle
                                     : ml::kWekaCrossValidationTitle;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      std::cout << (i > 0 ? "\n" : "") << "=== " << rows[i].algorithm << " ===\n\n"
                << ml::weka_evaluation_text(rows[i].eval, title);
    }
    return 0;
  }
  std::printf("%s: %zu instances, %zu attributes, class '%s'; %s\n\n", args.data.c_str(),
              data.num_rows(), data.num_attributes(), data.class_attribute().name.c_str(),
              protocol.c_str());
  std::printf("%-9s %10s %12s %7s %7s %7s %9s %9s %10s\n", "algorithm", "correct_%", "incorrect_%",
              "kappa", "mae", "rmse", "rae_%", "rrse_%", "build_s");
  for (const Row& r : rows) {
    std::printf("%-9s %10.4f %12.4f %7.4f %7.4f %7.4f %9.4f %9.4f %10.6f\n", r.algorithm.c_str(),
                r.eval.correct_pct(), r.eval.incorrect_pct(), r.eval.kappa(),
                r.eval.mean_absolute_error(), r.eval.root_mean_squared_error(),
                r.eval.relative_absolute_error_pct(), r.eval.root_relative_squared_error_pct(),
                r.build_seconds);
  }
  for (const Row& r : rows) {
    std::printf("\n=== %s ===\n%s\n%s\n%s", r.algorithm.c_str(), r.eval.summary_text().c_str(),
                r.eval.confusion_text().c_str(), r.eval.class_details_text().c_str());
  }
  return 0;
}

int tree(const MlArguments& args) {
  ml::J48 j48(args.j48);
  j48.train(read_with_class(args.data, args));
  std::cout << j48.to_string();
  return 0;
}

int train(const MlArguments& args) {
  const ml::Dataset data = read_with_class(args.data, args);
  auto model = make(args.algorithm, args);
  model->train(data);
  model->save(args.model);
  std::cout << "trained " << args.algorithm << " on " << data.num_rows() << " instances of "
            << args.data << ", saved " << args.model << '\n';
  return 0;
}

int predict(const MlArguments& args) {
  const auto model = ml::load_classifier(args.model);
  const ml::Dataset data = ml::conform_to(model->header(), ml::read_dataset(args.data), args.data);
  const auto& labels = model->header().class_attribute().values;
  nlohmann::json out = nlohmann::json::array();
  if (!args.json)
    std::printf("%6s %-24s %-24s %s\n", "inst#", "actual", "predicted", "probability");
  for (std::size_t i = 0; i < data.num_rows(); ++i) {
    const auto dist = model->distribution(data.rows[i]);
    const std::size_t p = model->predict(data.rows[i]);
    const int actual = data.class_of(i);
    const std::string actual_name = actual < 0 ? "?" : labels[static_cast<std::size_t>(actual)];
    if (args.json) {
      out.push_back({{"instance", i + 1},
                     {"actual", actual_name},
                     {"predicted", labels[p]},
                     {"distribution", dist}});
    } else {
      std::printf("%6zu %-24s %-24s %.4f\n", i + 1, actual_name.c_str(), labels[p].c_str(),
                  dist[p]);
    }
  }
  if (args.json) std::cout << out.dump(2) << '\n';
  return 0;
}

}  // namespace

Command add_ml_command(CLI::App& app) {
  auto args = std::make_shared<MlArguments>();
  CLI::App* ml = app.add_subcommand(
      "ml",
      "Learning tier: evaluate J48, Naive Bayes, SVM, logistic regression and MLP as Weka "
      "does; print the J48 tree; train and apply models");
  ml->require_subcommand(1);

  CLI::App* ev = ml->add_subcommand(
      "evaluate",
      "Table 2 figures (correct %, incorrect %, Kappa, MAE, RMSE, RAE %, RRSE %) "
      "and build times, per algorithm");
  ev->add_option("data", args->data, "Data set (.arff or .csv)")
      ->required()
      ->transform(existing_data_file());
  ev->add_option("--algorithms", args->algorithms, "Comma-separated: j48, nb, svm, logistic, mlp")
      ->capture_default_str();
  ev->add_option("--folds", args->folds, "Cross-validation folds")
      ->capture_default_str()
      ->check(CLI::Range(2, 1000000));
  ev->add_option("--seed", args->seed, "Seed of the fold assignment (Weka's -s)")
      ->capture_default_str();
  auto* test = ev->add_option("--test", args->test, "Separate test set instead of CV")
                   ->transform(existing_data_file());
  ev->add_option("--split", args->split, "Percentage split (train %) instead of CV")
      ->check(CLI::Range(0.0, 100.0))
      ->excludes(test);
  auto* json = ev->add_flag("--json", args->json, "JSON list of objects instead of text");
  ev->add_flag("--weka", args->weka,
               "Weka 3.8's layout for each algorithm: summary, detailed accuracy by class (TP "
               "and FP rate, precision, recall, F-measure, MCC, ROC and PRC area), confusion "
               "matrix")
      ->excludes(json);

  CLI::App* tr = ml->add_subcommand("tree", "Print the J48 pruned tree in Weka's layout");
  tr->add_option("data", args->data, "Data set (.arff or .csv)")
      ->required()
      ->transform(existing_data_file());
  tr->add_option("-C,--confidence", args->j48.confidence, "Pruning confidence (Weka's -C)")
      ->capture_default_str()
      ->check(CLI::Range(1e-6, 0.5));
  tr->add_option("-M,--min-obj", args->j48.min_num_obj,
                 "Minimum instances in two branches of a split (Weka's -M)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e9));
  tr->add_flag(
      "-U,--unpruned", [args](std::int64_t) { args->j48.prune = false; }, "No pruning (Weka's -U)");
  tr->add_flag(
      "-S,--no-subtree-raising", [args](std::int64_t) { args->j48.subtree_raising = false; },
      "No subtree raising (Weka's -S)");

  CLI::App* tn = ml->add_subcommand("train", "Train a classifier and save it to a model file");
  tn->add_option("data", args->data, "Data set (.arff or .csv)")
      ->required()
      ->transform(existing_data_file());
  tn->add_option("-a,--algorithm", args->algorithm, "j48, nb, svm, logistic or mlp")
      ->capture_default_str();
  tn->add_option("-o,--out", args->model, "Model file to write")->required();

  for (CLI::App* cmd : {ev, tr, tn}) {
    cmd->add_option("-c,--class", args->class_attribute,
                    "The class attribute: first, last or its number from 1 (Weka's -c)")
        ->capture_default_str();
  }

  // The MLP's settings (Weka's -H, -L, -M, -N) and the SVM's, for evaluate and train.
  for (CLI::App* cmd : {ev, tn}) {
    cmd->add_option("--svm-c", args->svm.c, "SVM soft-margin cost")
        ->capture_default_str()
        ->check(CLI::Range(1e-9, 1e9));
    cmd->add_flag("--svm-probability", args->svm.probability,
                  "SVM class distributions from LIBSVM's probability estimates (Platt scaling) "
                  "instead of one-vs-one vote shares");
    cmd->add_option("--mlp-hidden", args->mlp_hidden,
                    "MLP hidden layers, units each, comma-separated (default (attributes + "
                    "classes) / 2 in one layer)");
    cmd->add_option("--mlp-rate", args->mlp.learning_rate, "MLP learning rate")
        ->capture_default_str()
        ->check(CLI::Range(1e-9, 10.0));
    cmd->add_option("--mlp-momentum", args->mlp.momentum, "MLP momentum")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1.0));
    cmd->add_option("--mlp-epochs", args->mlp.epochs, "MLP training epochs")
        ->capture_default_str()
        ->check(CLI::Range(1, 100000000));
    cmd->add_option("--mlp-batch", args->mlp.batch_size,
                    "MLP rows per weight update (1: Weka's online updates)")
        ->capture_default_str()
        ->check(CLI::Range(1, 100000000));
  }

  CLI::App* pr = ml->add_subcommand("predict", "Apply a saved model to a data set");
  pr->add_option("model", args->model, "Model file from `ml train`")
      ->required()
      ->transform(existing_data_file());
  pr->add_option("data", args->data, "Data set with the model's attributes")
      ->required()
      ->transform(existing_data_file());
  pr->add_flag("--json", args->json, "JSON list of predictions");

  return {ml, [args, ev, tr, tn, pr]() {
            if (ev->parsed()) return evaluate(*args);
            if (tr->parsed()) return tree(*args);
            if (tn->parsed()) return train(*args);
            if (pr->parsed()) return predict(*args);
            return 2;
          }};
}

}  // namespace faultbench::app
