#include "ml/dataset.h"

#include <utility>

#include "base/check.h"
#include "base/error.h"

namespace faultbench::ml {

std::optional<std::size_t> Attribute::index_of(std::string_view value) const {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i] == value) return i;
  }
  return std::nullopt;
}

void Dataset::add_row(std::vector<double> row, double weight) {
  FB_CHECK(row.size() == attributes.size());
  rows.push_back(std::move(row));
  weights.push_back(weight);
}

Dataset Dataset::empty_copy() const {
  Dataset d;
  d.relation = relation;
  d.attributes = attributes;
  d.class_index = class_index;
  return d;
}

int Dataset::class_of(std::size_t row) const {
  const double v = rows[row][class_index];
  return is_missing(v) ? -1 : static_cast<int>(v);
}

void require_classifiable(const Dataset& data, const std::string& what) {
  if (data.attributes.empty() || data.class_index >= data.attributes.size()) {
    throw base::InputError(what + ": the data set has no class attribute");
  }
  const Attribute& cls = data.class_attribute();
  if (!cls.is_nominal() || cls.values.empty()) {
    throw base::InputError(what + ": the class attribute '" + cls.name +
                           "' must be nominal with at least one value");
  }
  for (std::size_t a = 0; a < data.attributes.size(); ++a) {
    if (data.attributes[a].type == AttributeType::kString) {
      throw base::InputError(what + ": attribute '" + data.attributes[a].name +
                             "' is a string; classifiers take numeric, date or nominal inputs");
    }
  }
}

void require_same_header(const Dataset& header, const Dataset& other, const std::string& what) {
  if (header.attributes.size() != other.attributes.size()) {
    throw base::InputError(what + ": " + std::to_string(other.attributes.size()) +
                           " attributes, the model expects " +
                           std::to_string(header.attributes.size()));
  }
  for (std::size_t a = 0; a < header.attributes.size(); ++a) {
    const Attribute& x = header.attributes[a];
    const Attribute& y = other.attributes[a];
    const bool same = x.name == y.name && x.is_numeric() == y.is_numeric() &&
                      (!x.is_nominal() || x.values == y.values);
    if (!same) {
      throw base::InputError(what + ": attribute " + std::to_string(a + 1) + " ('" + y.name +
                             "') differs from the model's ('" + x.name + "')");
    }
  }
  if (header.class_index != other.class_index) {
    throw base::InputError(what + ": the class attribute differs from the model's");
  }
}

Dataset conform_to(const Dataset& header, const Dataset& other, const std::string& what) {
  if (header.attributes.size() != other.attributes.size()) {
    throw base::InputError(what + ": " + std::to_string(other.attributes.size()) +
                           " attributes, the model expects " +
                           std::to_string(header.attributes.size()));
  }
  const std::size_t n = header.attributes.size();
  std::vector<std::vector<double>> remap(n);  // per nominal attribute: other's index -> header's
  for (std::size_t a = 0; a < n; ++a) {
    const Attribute& x = header.attributes[a];
    const Attribute& y = other.attributes[a];
    if (x.name != y.name || x.is_numeric() != y.is_numeric() || x.is_nominal() != y.is_nominal()) {
      throw base::InputError(what + ": attribute " + std::to_string(a + 1) + " ('" + y.name +
                             "') differs from the model's ('" + x.name + "')");
    }
    if (!x.is_nominal()) continue;
    for (const std::string& v : y.values) {
      const auto i = x.index_of(v);
      if (!i) {
        throw base::InputError(what + ": attribute '" + y.name + "' has the value '" + v +
                               "', which the model does not know");
      }
      remap[a].push_back(static_cast<double>(*i));
    }
  }
  Dataset out = header.empty_copy();
  out.relation = other.relation;
  for (std::size_t r = 0; r < other.num_rows(); ++r) {
    std::vector<double> row = other.rows[r];
    for (std::size_t a = 0; a < n; ++a) {
      if (!remap[a].empty() && !is_missing(row[a]))
        row[a] = remap[a][static_cast<std::size_t>(row[a])];
    }
    out.add_row(std::move(row), other.weights[r]);
  }
  return out;
}

}  // namespace faultbench::ml
