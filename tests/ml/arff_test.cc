#include "ml/arff.h"

#include <gtest/gtest.h>

#include <limits>
#include <sstream>
#include <string>

#include "base/error.h"
#include "tests/ml/text_datasets.h"

namespace faultbench::ml {
namespace {

using test_data::arff_text;

// The message of the InputError that parsing `text` throws, or "" when it does not throw.
std::string error_of(const std::string& text) {
  try {
    arff_text(text);
  } catch (const base::InputError& e) {
    return e.what();
  }
  return "";
}

constexpr const char* kWeather = R"(% a comment line
@RELATION 'weather test'
@attribute outlook {sunny, overcast, 'rainy day'}
@attribute "temp C" numeric   % trailing comment
@attribute humidity REAL
@attribute note string
@attribute seen date "yyyy-MM-dd HH:mm"
@attribute play {yes,no}

@data
sunny,85,85,'hello, world','2024-02-29 12:30',no
overcast,?,86,x,?,yes % comment after a row
'rainy day',-7.5e1,?,x,'1970-01-01 00:00',yes,{0.5}
)";

TEST(Arff, ReadsAllAttributeKindsMissingValuesAndWeights) {
  const Dataset d = arff_text(kWeather);
  EXPECT_EQ(d.relation, "weather test");
  ASSERT_EQ(d.num_attributes(), 6u);
  EXPECT_EQ(d.attributes[0].values, (std::vector<std::string>{"sunny", "overcast", "rainy day"}));
  EXPECT_EQ(d.attributes[1].name, "temp C");
  EXPECT_EQ(d.attributes[3].type, AttributeType::kString);
  EXPECT_EQ(d.attributes[4].type, AttributeType::kDate);
  EXPECT_EQ(d.class_index, 5u);
  ASSERT_EQ(d.num_rows(), 3u);
  EXPECT_EQ(d.rows[2][0], 2.0);
  EXPECT_EQ(d.rows[2][1], -75.0);
  EXPECT_TRUE(is_missing(d.rows[1][1]));
  EXPECT_TRUE(is_missing(d.rows[2][2]));
  EXPECT_EQ(d.attributes[3].values[static_cast<std::size_t>(d.rows[0][3])], "hello, world");
  EXPECT_EQ(d.rows[1][3], d.rows[2][3]);  // the same string value shares its index
  // 2024-02-29 12:30 UTC is 1709209800 s after the epoch.
  EXPECT_EQ(d.rows[0][4], 1709209800000.0);
  EXPECT_EQ(d.rows[2][4], 0.0);
  EXPECT_EQ(d.weights, (std::vector<double>{1.0, 1.0, 0.5}));
  EXPECT_EQ(d.class_of(0), 1);
}

TEST(Arff, WrittenFileReadsBackIdentically) {
  const Dataset d = arff_text(kWeather);
  std::ostringstream out;
  write_arff(d, out);
  const Dataset e = arff_text(out.str());
  ASSERT_EQ(e.num_attributes(), d.num_attributes());
  for (std::size_t a = 0; a < d.num_attributes(); ++a) {
    EXPECT_EQ(e.attributes[a].name, d.attributes[a].name);
    EXPECT_EQ(e.attributes[a].type, d.attributes[a].type);
    EXPECT_EQ(e.attributes[a].values, d.attributes[a].values);
  }
  ASSERT_EQ(e.num_rows(), d.num_rows());
  for (std::size_t r = 0; r < d.num_rows(); ++r) {
    for (std::size_t a = 0; a < d.num_attributes(); ++a) {
      if (is_missing(d.rows[r][a])) {
        EXPECT_TRUE(is_missing(e.rows[r][a]));
      } else {
        EXPECT_EQ(e.rows[r][a], d.rows[r][a]) << r << "," << a;
      }
    }
  }
  EXPECT_EQ(e.weights, d.weights);
  EXPECT_NE(out.str().find("@attribute 'temp C' numeric"), std::string::npos);
  EXPECT_NE(out.str().find("'2024-02-29 12:30'"), std::string::npos);
}

// Lidar ranges can be infinite: written as Java spells them, so that Weka reads them.
TEST(Arff, InfinitiesAreWrittenAsJavaSpellsThem) {
  const Dataset d =
      arff_text("@relation r\n@attribute range numeric\n@data\ninf\n-Infinity\n0.5\n");
  std::ostringstream out;
  write_arff(d, out);
  EXPECT_NE(out.str().find("@data\nInfinity\n-Infinity\n0.5\n"), std::string::npos) << out.str();
  const Dataset e = arff_text(out.str());
  EXPECT_EQ(e.rows[0][0], std::numeric_limits<double>::infinity());
  EXPECT_EQ(e.rows[1][0], -std::numeric_limits<double>::infinity());
}

TEST(Arff, GlassDataSetHas214InstancesAndSevenDeclaredClasses) {
  const Dataset d = read_arff(FAULTBENCH_SOURCE_DIR "/ml/data/glass.arff");
  EXPECT_EQ(d.num_rows(), 214u);
  EXPECT_EQ(d.num_attributes(), 10u);
  EXPECT_EQ(d.num_classes(), 7u);
  EXPECT_EQ(d.attributes[7].name, "Ba");
  EXPECT_EQ(d.class_attribute().values[1], "build wind non-float");
}

TEST(ArffBadInput, ShortRowNamesFileAndLine) {
  const std::string e =
      error_of("@relation r\n@attribute a numeric\n@attribute b {x,y}\n@data\n1,x\n2\n");
  EXPECT_EQ(e, "t.arff:6: 1 values, expected 2");
}

TEST(ArffBadInput, UnknownNominalValueNamesColumnAndLine) {
  const std::string e =
      error_of("@relation r\n@attribute a numeric\n@attribute b {x,y}\n@data\n1,z\n");
  EXPECT_EQ(e, "t.arff:5: column 2 ('b'): 'z' is not one of its nominal values");
}

TEST(ArffBadInput, NonNumberInNumericColumn) {
  const std::string e =
      error_of("@relation r\n@attribute a numeric\n@attribute b {x,y}\n@data\n1.5x,y\n");
  EXPECT_EQ(e, "t.arff:5: column 1 ('a'): '1.5x' is not a number");
}

// Weka's sparse rows: indexes from 0, what is left out is 0 (a nominal attribute's first value),
// `?` missing, quoted values and a trailing weight as in dense rows; the same data written dense
// read the same.
TEST(Arff, SparseRowsReadAsTheirDenseForm) {
  const Dataset sparse = arff_text(
      "@relation r\n@attribute a numeric\n@attribute b {x,y,'z w'}\n@attribute c numeric\n"
      "@attribute d string\n@data\n"
      "0,x,0,first\n"
      "{0 1.5, 1 y, 3 'a, b'}\n"
      "{1 'z w', 2 ?}\n");
  ASSERT_EQ(sparse.num_rows(), 3u);
  EXPECT_EQ(sparse.rows[1][0], 1.5);
  EXPECT_EQ(sparse.rows[1][1], 1.0);  // y
  EXPECT_EQ(sparse.rows[1][2], 0.0);  // left out
  EXPECT_EQ(sparse.attributes[3].values[static_cast<std::size_t>(sparse.rows[1][3])], "a, b");
  EXPECT_EQ(sparse.rows[2][0], 0.0);
  EXPECT_EQ(sparse.rows[2][1], 2.0);  // 'z w'
  EXPECT_TRUE(is_missing(sparse.rows[2][2]));
  EXPECT_EQ(sparse.attributes[3].values[static_cast<std::size_t>(sparse.rows[2][3])], "first");
  EXPECT_EQ(error_of("@relation r\n@attribute a numeric\n@attribute b {x,y}\n@data\n"
                     "{1 y, 0 2}\n"),
            "t.arff:5: sparse row: attribute index 0 after 1; indexes must increase");
  const Dataset weighted =
      arff_text("@relation r\n@attribute a numeric\n@attribute b {x,y}\n@data\n{}\n{1 y}, {2.5}\n");
  ASSERT_EQ(weighted.num_rows(), 2u);
  EXPECT_EQ(weighted.rows[0], (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(weighted.weights[0], 1.0);
  EXPECT_EQ(weighted.rows[1], (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(weighted.weights[1], 2.5);
  const Dataset dense =
      arff_text("@relation r\n@attribute a numeric\n@attribute b {x,y}\n@data\n0,x\n0,y,{2.5}\n");
  EXPECT_EQ(dense.rows, weighted.rows);
  EXPECT_EQ(dense.weights, weighted.weights);
}

TEST(ArffBadInput, SparseRowFaultsNameTheLineAndWhat) {
  const std::string h = "@relation r\n@attribute a numeric\n@attribute b {x,y}\n@data\n";
  EXPECT_EQ(error_of(h + "{2 1}\n"),
            "t.arff:5: sparse row: attribute index 2 is out of range (0 to 1)");
  EXPECT_EQ(error_of(h + "{0 1, 1 y\n"), "t.arff:5: sparse row: no closing '}'");
  EXPECT_EQ(error_of(h + "{0}\n"), "t.arff:5: sparse row: attribute index 0 has no value");
  EXPECT_EQ(error_of(h + "{a 1}\n"),
            "t.arff:5: sparse row: expected an attribute index (from 0) at character 2");
  EXPECT_EQ(error_of(h + "{1 q}\n"),
            "t.arff:5: column 2 ('b'): 'q' is not one of its nominal values");
  EXPECT_EQ(error_of(h + "{0 1} x\n"),
            "t.arff:5: sparse row: after its closing '}' only an instance weight ({w}) may come");
  EXPECT_EQ(error_of("@relation r\n@attribute s string\n@attribute b {x,y}\n@data\n{1 y}\n"),
            "t.arff:5: sparse row: string attribute 's' is left out (value 0) before any of its "
            "values was given");
}

TEST(ArffBadInput, HeaderFaults) {
  EXPECT_EQ(error_of("@relation r\n@attribute a blob\n@data\n"),
            "t.arff:2: unknown type 'blob' of attribute 'a'");
  EXPECT_EQ(error_of("@relation r\n@attribute a numeric\n"), "t.arff:2: no @data section");
  EXPECT_EQ(error_of("@relation r\n@attribute a numeric\n@attribute a numeric\n@data\n"),
            "t.arff:3: attribute 'a' repeated");
  EXPECT_EQ(error_of("@relation r\n@attribute a {x,y\n@data\n"),
            "t.arff:2: nominal values of 'a' lack a '}'");
  EXPECT_EQ(error_of("@relation r\n@attribute d date\n@data\n'2020-13-01T00:00:00'\n"),
            "t.arff:4: column 1 ('d'): '2020-13-01T00:00:00' is not a date of format "
            "'yyyy-MM-dd'T'HH:mm:ss'");
  EXPECT_EQ(error_of("@relation r\n@attribute s string\n@data\n'open\n"),
            "t.arff:4: unterminated quote");
}

TEST(ArffBadInput, MissingFileIsNamed) {
  EXPECT_THROW(read_arff("/nonexistent/x.arff"), base::InputError);
}

}  // namespace
}  // namespace faultbench::ml
