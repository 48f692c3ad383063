#include "ml/input_encoding.h"

#include <cmath>

#include "base/check.h"
#include "ml/internal/model_io.h"

namespace faultbench::ml {

void InputEncoder::fit(const Dataset& data, Scaling scaling) {
  const std::size_t atts = data.num_attributes();
  fill_.assign(atts, 0.0);
  columns_.clear();
  for (std::size_t a = 0; a < atts; ++a) {
    if (a == data.class_index) continue;
    const Attribute& att = data.attributes[a];
    if (att.is_numeric()) {
      double sum = 0.0, weight = 0.0;
      for (std::size_t i = 0; i < data.num_rows(); ++i) {
        if (data.class_of(i) < 0 || is_missing(data.rows[i][a])) continue;
        sum += data.weights[i] * data.rows[i][a];
        weight += data.weights[i];
      }
      fill_[a] = weight > 0 ? sum / weight : 0.0;
      columns_.push_back(Column{a, -1.0, 0.0, 1.0});
    } else {
      std::vector<double> counts(att.values.size(), 0.0);
      for (std::size_t i = 0; i < data.num_rows(); ++i) {
        if (data.class_of(i) >= 0 && !is_missing(data.rows[i][a])) {
          counts[static_cast<std::size_t>(data.rows[i][a])] += data.weights[i];
        }
      }
      std::size_t mode = 0;
      for (std::size_t v = 1; v < counts.size(); ++v) {
        if (counts[v] > counts[mode]) mode = v;
      }
      fill_[a] = static_cast<double>(mode);
      if (att.values.size() == 2) {
        columns_.push_back(Column{a, 1.0, 0.0, 1.0});
      } else {
        for (std::size_t v = 0; v < att.values.size(); ++v) {
          columns_.push_back(Column{a, static_cast<double>(v), 0.0, 1.0});
        }
      }
    }
  }
  // Scaling from the filled, unscaled columns.
  std::vector<double> raw(columns_.size());
  std::vector<double> lo(columns_.size(), INFINITY), hi(columns_.size(), -INFINITY);
  std::vector<double> sum(columns_.size(), 0.0), sum_sq(columns_.size(), 0.0);
  double weight = 0.0;
  for (std::size_t i = 0; i < data.num_rows(); ++i) {
    if (data.class_of(i) < 0) continue;
    encode(data.rows[i], raw.data());
    const double w = data.weights[i];
    weight += w;
    for (std::size_t c = 0; c < raw.size(); ++c) {
      lo[c] = std::min(lo[c], raw[c]);
      hi[c] = std::max(hi[c], raw[c]);
      sum[c] += w * raw[c];
      sum_sq[c] += w * raw[c] * raw[c];
    }
  }
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    Column& col = columns_[c];
    const double range = hi[c] - lo[c];
    if (weight <= 0 || !(range > 0)) {
      // A constant column carries no information: it encodes as 0.
      col.offset = weight > 0 ? lo[c] : 0.0;
      col.scale = 0.0;
      continue;
    }
    switch (scaling) {
      case Scaling::kUnit:
        col.offset = lo[c];
        col.scale = 1.0 / range;
        break;
      case Scaling::kSymmetric:
        col.offset = (hi[c] + lo[c]) / 2;
        col.scale = 2.0 / range;
        break;
      case Scaling::kStandard: {
        const double mean = sum[c] / weight;
        const double var =
            std::max(0.0, sum_sq[c] / weight - mean * mean) * weight / std::max(weight - 1.0, 1.0);
        col.offset = mean;
        col.scale = var > 0 ? 1.0 / std::sqrt(var) : 0.0;
        break;
      }
    }
  }
}

void InputEncoder::encode(const std::vector<double>& row, double* out) const {
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    const Column& col = columns_[c];
    double v = row[col.attribute];
    if (is_missing(v)) v = fill_[col.attribute];
    if (col.value >= 0) v = v == col.value ? 1.0 : 0.0;
    out[c] = (v - col.offset) * col.scale;
  }
}

Eigen::MatrixXd InputEncoder::encode_all(const Dataset& data, std::vector<int>* classes,
                                         std::vector<double>* weights) const {
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < data.num_rows(); ++i) {
    if (data.class_of(i) >= 0) rows.push_back(i);
  }
  // Row-major scratch per row, then one column-major matrix.
  Eigen::MatrixXd x(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(width()));
  std::vector<double> buf(width());
  classes->clear();
  weights->clear();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    encode(data.rows[rows[r]], buf.data());
    for (std::size_t c = 0; c < buf.size(); ++c) {
      x(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = buf[c];
    }
    classes->push_back(data.class_of(rows[r]));
    weights->push_back(data.weights[rows[r]]);
  }
  return x;
}

void InputEncoder::write(std::ostream& out) const {
  out << internal::model_line("fill", fill_) << '\n';
  out << internal::model_line("columns", {static_cast<double>(columns_.size())}) << '\n';
  for (const Column& c : columns_) {
    out << internal::model_line("column",
                                {static_cast<double>(c.attribute), c.value, c.offset, c.scale})
        << '\n';
  }
}

void InputEncoder::read(internal::ModelReader& in, const Dataset& header) {
  fill_ = in.numbers("fill", static_cast<long>(header.num_attributes()));
  const std::size_t n = in.count("columns");
  columns_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const auto v = in.numbers("column", 4);
    if (v[0] < 0 || v[0] >= static_cast<double>(header.num_attributes()) ||
        v[0] == static_cast<double>(header.class_index)) {
      in.fail("bad input column");
    }
    columns_.push_back(Column{static_cast<std::size_t>(v[0]), v[1], v[2], v[3]});
  }
}

}  // namespace faultbench::ml
