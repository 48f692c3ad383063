#pragma once
// A data set as Weka holds one: typed attributes, rows of doubles (NaN is missing), one weight per
// row and a class attribute. Nominal and string values are stored as indexes into the attribute's
// value list; dates as milliseconds since 1970-01-01 UTC, as Weka stores them.

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace faultbench::ml {

// The kinds of attribute ARFF declares.
enum class AttributeType { kNumeric, kNominal, kString, kDate };

// One column: its name, kind, and (nominal, string) its values in declaration order.
struct Attribute {
  std::string name;
  AttributeType type = AttributeType::kNumeric;
  std::vector<std::string> values;  // nominal labels, or the string values seen so far
  std::string date_format;          // Java SimpleDateFormat pattern (date attributes)

  bool is_numeric() const {
    return type == AttributeType::kNumeric || type == AttributeType::kDate;
  }
  bool is_nominal() const { return type == AttributeType::kNominal; }
  // The index of a nominal or string value, or nullopt when it is not declared.
  std::optional<std::size_t> index_of(std::string_view value) const;
};

// The marker of a missing value in a row.
inline constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();
// True when a cell holds the missing marker.
inline bool is_missing(double v) { return std::isnan(v); }

// A table of instances with a class attribute (by default the last one, as Weka's command line).
struct Dataset {
  std::string relation;
  std::vector<Attribute> attributes;
  std::vector<std::vector<double>> rows;  // rows[i][a]: value of attribute a in instance i
  std::vector<double> weights;            // one per row, 1 unless the file says otherwise
  std::size_t class_index = 0;

  std::size_t num_rows() const { return rows.size(); }
  std::size_t num_attributes() const { return attributes.size(); }
  const Attribute& class_attribute() const { return attributes[class_index]; }
  // Number of class values (nominal class).
  std::size_t num_classes() const { return class_attribute().values.size(); }
  // Appends a row with weight 1 (or the given weight).
  void add_row(std::vector<double> row, double weight = 1.0);
  // An empty data set with the same header (attributes, relation, class index).
  Dataset empty_copy() const;
  // The row's class as an index, or -1 when the class is missing.
  int class_of(std::size_t row) const;
};

// Checks that the data set can train a classifier: a nominal class with at least one value, and
// only numeric, date or nominal inputs. Throws base::InputError naming `what` otherwise.
void require_classifiable(const Dataset& data, const std::string& what);

// Checks that `other` has the same attributes (names, kinds, nominal values) as `header`, so that
// a model trained on one applies to the other. Throws base::InputError naming `what` otherwise.
void require_same_header(const Dataset& header, const Dataset& other, const std::string& what);

// `other` laid out as `header`: the same attributes by name and kind, its nominal values
// re-indexed to the header's (CSV files declare values in order of appearance, so two files of
// one kind may list them differently). Throws base::InputError naming `what` and the attribute
// or value that does not fit.
Dataset conform_to(const Dataset& header, const Dataset& other, const std::string& what);

}  // namespace faultbench::ml
