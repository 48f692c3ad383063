#pragma once
// An evaluation printed as Weka 3.8 prints it, so a Weka user can diff the two: the summary
// (Evaluation.toSummaryString), the per-class details with TP and FP rate, precision, recall,
// F-measure, MCC, ROC and PRC area and their weighted averages (toClassDetailsString), and the
// confusion matrix (toMatrixString), with Weka's number formats: Utils.doubleToString's
// decimal-aligned columns, Java's "%-9.3f" (half-up rounding of the shortest decimal form) and
// "?" for an undefined figure.

#include <string>

#include "ml/evaluation.h"

namespace faultbench::ml {

// The headings Weka's Explorer gives each protocol.
inline constexpr const char* kWekaCrossValidationTitle =
    "=== Stratified cross-validation ===\n=== Summary ===\n";
inline constexpr const char* kWekaTestSetTitle =
    "=== Evaluation on test set ===\n=== Summary ===\n";
inline constexpr const char* kWekaTestSplitTitle =
    "=== Evaluation on test split ===\n=== Summary ===\n";

// The summary under `title`, then the detailed accuracy by class, then the confusion matrix.
std::string weka_evaluation_text(const Evaluation& eval, const std::string& title);

// The three parts alone.
std::string weka_summary_text(const Evaluation& eval, const std::string& title);
std::string weka_class_details_text(const Evaluation& eval);
std::string weka_matrix_text(const Evaluation& eval);

// Utils.doubleToString(value, width, afterDecimalPoint): rounded to that many decimals, trailing
// zeros dropped, and placed so the decimal point falls at the same column of `width`.
std::string weka_aligned(double value, int width, int decimals);

// Java's String.format("%.Nf", value): the shortest decimal form of the double rounded half-up
// to `decimals` places ("Infinity", "-Infinity" and "NaN" as Java spells them).
std::string java_fixed(double value, int decimals);

}  // namespace faultbench::ml
