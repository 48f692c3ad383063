#include "ml/weka_text.h"

#include <charconv>
#include <climits>
#include <cmath>
#include <string_view>

#include "ml/class_statistics.h"
#include "ml/j48.h"

namespace faultbench::ml {

namespace {

// Java's "%-W.3f", or "?" for an undefined figure, left-aligned in `width`.
std::string left_fixed3(double value, std::size_t width) {
  std::string s = std::isnan(value) ? "?" : java_fixed(value, 3);
  if (s.size() < width) s.append(width - s.size(), ' ');
  return s;
}

// The row of one class or of the weighted averages, in Weka's column widths.
std::string details_row(const ClassStatistics& s) {
  return left_fixed3(s.tp_rate, 9) + left_fixed3(s.fp_rate, 9) + left_fixed3(s.precision, 11) +
         left_fixed3(s.recall, 9) + left_fixed3(s.f_measure, 11) + left_fixed3(s.mcc, 9) +
         left_fixed3(s.roc_area, 10) + left_fixed3(s.prc_area, 10);
}

// Evaluation.num2ShortID: a class's letters (a..z, then aa, ab, ...), right-aligned in `width`.
std::string short_id(int num, int width) {
  std::string id(static_cast<std::size_t>(std::max(width, 0)), ' ');
  for (int i = width - 1; i >= 0; --i) {
    id[static_cast<std::size_t>(i)] = static_cast<char>('a' + num % 26);
    num = num / 26 - 1;
    if (num < 0) break;
  }
  return id;
}

// Java's (int) of a double: truncation, with -infinity (log of 0) the smallest int.
int java_int(double x) {
  if (std::isnan(x)) return 0;
  if (x <= static_cast<double>(INT_MIN)) return INT_MIN;
  if (x >= static_cast<double>(INT_MAX)) return INT_MAX;
  return static_cast<int>(x);
}

}  // namespace

std::string java_fixed(double value, int decimals) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "Infinity" : "-Infinity";
  // The shortest digits that read back as the double, as Java's FloatingDecimal gives them.
  char buf[64];
  const auto result =
      std::to_chars(buf, buf + sizeof buf, std::fabs(value), std::chars_format::scientific);
  const std::string_view text(buf, static_cast<std::size_t>(result.ptr - buf));
  const std::size_t e = text.find('e');
  std::string digits;
  for (char c : text.substr(0, e)) {
    if (c != '.') digits.push_back(c);
  }
  int exponent = 0;
  std::from_chars(text.data() + e + 1 + (text[e + 1] == '+' ? 1 : 0), text.data() + text.size(),
                  exponent);
  int point = exponent + 1;  // digits before the decimal point
  if (point < 1) {
    digits.insert(0, static_cast<std::size_t>(1 - point), '0');
    point = 1;
  }
  const std::size_t keep = static_cast<std::size_t>(point) + static_cast<std::size_t>(decimals);
  if (digits.size() > keep) {
    const bool up = digits[keep] >= '5';  // half-up on the first digit dropped
    digits.resize(keep);
    for (std::size_t i = keep; up && i-- > 0;) {
      if (digits[i] != '9') {
        ++digits[i];
        break;
      }
      digits[i] = '0';
      if (i == 0) {
        digits.insert(0, 1, '1');
        ++point;
      }
    }
  } else {
    digits.append(keep - digits.size(), '0');
  }
  if (decimals > 0) digits.insert(static_cast<std::size_t>(point), 1, '.');
  if (std::signbit(value)) digits.insert(0, 1, '-');
  return digits;
}

std::string weka_aligned(double value, int width, int decimals) {
  std::string temp = weka_decimal(value, decimals);
  if (decimals >= width || temp.find('E') != std::string::npos ||
      temp.find('e') != std::string::npos) {
    return temp;
  }
  std::string out(static_cast<std::size_t>(width), ' ');
  std::size_t dot = temp.size();
  if (decimals > 0) {
    const std::size_t found = temp.find('.');
    if (found != std::string::npos) {
      dot = found;
      out[static_cast<std::size_t>(width - decimals - 1)] = '.';
    }
  }
  int offset = width - decimals - static_cast<int>(dot);
  if (decimals > 0) --offset;
  if (offset < 0) return temp;
  for (std::size_t i = 0; i < dot; ++i) out[static_cast<std::size_t>(offset) + i] = temp[i];
  for (std::size_t i = dot + 1; i < temp.size(); ++i) {
    out[static_cast<std::size_t>(offset) + i] = temp[i];
  }
  return out;
}

std::string weka_summary_text(const Evaluation& eval, const std::string& title) {
  std::string s = title + "\n";
  if (eval.total_weight() > 0) {
    const auto line = [&](const char* label, double value, const char* unit = "") {
      s.append(label).append(weka_aligned(value, 12, 4)).append(unit).append("\n");
    };
    s.append("Correctly Classified Instances     ")
        .append(weka_aligned(eval.correct(), 12, 4))
        .append("     ")
        .append(weka_aligned(eval.correct_pct(), 12, 4))
        .append(" %\n");
    s.append("Incorrectly Classified Instances   ")
        .append(weka_aligned(eval.incorrect(), 12, 4))
        .append("     ")
        .append(weka_aligned(eval.incorrect_pct(), 12, 4))
        .append(" %\n");
    line("Kappa statistic                    ", eval.kappa());
    line("Mean absolute error                ", eval.mean_absolute_error());
    line("Root mean squared error            ", eval.root_mean_squared_error());
    line("Relative absolute error            ", eval.relative_absolute_error_pct(), " %");
    line("Root relative squared error        ", eval.root_relative_squared_error_pct(), " %");
  }
  if (eval.unclassified() > 0) {
    s.append("UnClassified Instances             ")
        .append(weka_aligned(eval.unclassified(), 12, 4))
        .append("     ")
        .append(weka_aligned(100.0 * eval.unclassified() / eval.total_weight(), 12, 4))
        .append(" %\n");
  }
  s.append("Total Number of Instances          ")
      .append(weka_aligned(eval.total_weight(), 12, 4))
      .append("\n");
  if (eval.missing_class() > 0) {
    s.append("Ignored Class Unknown Instances            ")
        .append(weka_aligned(eval.missing_class(), 12, 4))
        .append("\n");
  }
  return s;
}

std::string weka_class_details_text(const Evaluation& eval) {
  std::string s =
      "=== Detailed Accuracy By Class ===\n\n"
      "                 TP Rate  FP Rate  Precision  Recall   F-Measure  MCC      ROC Area  "
      "PRC Area  Class\n";
  for (std::size_t c = 0; c < eval.num_classes(); ++c) {
    s +=
        "                 " + details_row(class_statistics(eval, c)) + eval.class_names()[c] + "\n";
  }
  s += "Weighted Avg.    " + details_row(weighted_class_statistics(eval)) + "\n";
  return s;
}

std::string weka_matrix_text(const Evaluation& eval) {
  const auto& m = eval.confusion();
  const int n = static_cast<int>(eval.num_classes());
  double max_value = 0.0;
  bool fractional = false;
  for (const auto& row : m) {
    for (double v : row) {
      double current = v < 0 ? v * -10.0 : v;
      max_value = std::max(max_value, current);
      // Weka's test, as it is: a positive fractional part of at least 0.01.
      const double fraction = current - std::nearbyint(current);
      if (fraction > 0.0 && std::log(fraction) / std::log(10.0) >= -2.0) fractional = true;
    }
  }
  const int width =
      1 + std::max(java_int(std::log(max_value) / std::log(10.0) + (fractional ? 3 : 0)),
                   java_int(std::log(static_cast<double>(n)) / std::log(26.0)));
  std::string s = "=== Confusion Matrix ===\n\n";
  for (int i = 0; i < n; ++i) {
    s += ' ';
    s += short_id(i, fractional ? width - 3 : width);
    if (fractional) s += "   ";
  }
  s += "   <-- classified as\n";
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      s += ' ';
      s += weka_aligned(m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)], width,
                        fractional ? 2 : 0);
    }
    s +=
        " | " + short_id(i, width) + " = " + eval.class_names()[static_cast<std::size_t>(i)] + "\n";
  }
  return s;
}

std::string weka_evaluation_text(const Evaluation& eval, const std::string& title) {
  return weka_summary_text(eval, title) + "\n\n" + weka_class_details_text(eval) + "\n\n" +
         weka_matrix_text(eval);
}

}  // namespace faultbench::ml
