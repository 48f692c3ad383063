#include "ml/csv.h"

#include <gtest/gtest.h>

#include <sstream>

#include "base/error.h"
#include "tests/ml/text_datasets.h"

namespace faultbench::ml {
namespace {

using test_data::csv_text;

TEST(Csv, InfersNumericAndNominalColumnsWithMissingValues) {
  const Dataset d = csv_text("speed,\"fault label\",x\n0.5,none,1\n?,lidar,\n2e-1,\"none\",3\n");
  ASSERT_EQ(d.num_attributes(), 3u);
  EXPECT_EQ(d.attributes[0].type, AttributeType::kNumeric);
  EXPECT_EQ(d.attributes[1].type, AttributeType::kNominal);
  EXPECT_EQ(d.attributes[1].name, "fault label");
  EXPECT_EQ(d.attributes[1].values, (std::vector<std::string>{"none", "lidar"}));
  EXPECT_EQ(d.attributes[2].type, AttributeType::kNumeric);
  ASSERT_EQ(d.num_rows(), 3u);
  EXPECT_TRUE(is_missing(d.rows[1][0]));
  EXPECT_TRUE(is_missing(d.rows[1][2]));
  EXPECT_EQ(d.rows[2][0], 0.2);
  EXPECT_EQ(d.rows[2][1], 0.0);
  EXPECT_EQ(d.class_index, 2u);
}

// Quotes as the telemetry recorder writes them (RFC 4180): doubled inside a quoted cell.
TEST(Csv, QuotedCellsDoubleTheirQuotes) {
  const Dataset d = csv_text(
      "%time,field.header.frame_id,x\n1,\"os1,sensor\",2\n"
      "2,\"say \"\"hi\"\" C:\\tmp\",3\n");
  ASSERT_EQ(d.num_rows(), 2u);
  EXPECT_EQ(d.attributes[0].name, "%time");
  EXPECT_EQ(d.attributes[1].values, (std::vector<std::string>{"os1,sensor", "say \"hi\" C:\\tmp"}));
}

// Two CSV files of one kind list their nominal values in different orders: a test set is
// conformed to the training header by label.
TEST(Csv, TestSetsConformToTheTrainingHeaderByLabel) {
  const Dataset train = csv_text("x,fault\n1,none\n2,lidar\n");
  const Dataset test = csv_text("x,fault\n3,lidar\n4,none\n5,?\n");
  const Dataset t = conform_to(train, test, "test.csv");
  EXPECT_EQ(t.attributes[1].values, train.attributes[1].values);
  EXPECT_EQ(t.rows[0][1], 1.0);
  EXPECT_EQ(t.rows[1][1], 0.0);
  EXPECT_TRUE(is_missing(t.rows[2][1]));
  const Dataset unknown = csv_text("x,fault\n3,imu\n");
  try {
    conform_to(train, unknown, "test.csv");
    FAIL();
  } catch (const base::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "test.csv: attribute 'fault' has the value 'imu', which the model does not know");
  }
}

TEST(CsvBadInput, ShortAndLongRowsNameFileAndLine) {
  try {
    csv_text("a,b\n1,2\n\n3\n");
    FAIL();
  } catch (const base::InputError& e) {
    EXPECT_STREQ(e.what(), "t.csv:4: 1 values, expected 2");
  }
  try {
    csv_text("a,b\n1,2,3\n");
    FAIL();
  } catch (const base::InputError& e) {
    EXPECT_STREQ(e.what(), "t.csv:2: 3 values, expected 2");
  }
}

TEST(CsvBadInput, HeaderFaults) {
  EXPECT_THROW(csv_text(""), base::InputError);
  EXPECT_THROW(csv_text("a,,b\n1,2,3\n"), base::InputError);
  EXPECT_THROW(csv_text("a,a\n1,2\n"), base::InputError);
  EXPECT_THROW(csv_text("a,b\n1,\"2\n"), base::InputError);
}

TEST(CsvBadInput, UnknownExtension) { EXPECT_THROW(read_dataset("data.xlsx"), base::InputError); }

}  // namespace
}  // namespace faultbench::ml
