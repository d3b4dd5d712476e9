// split_csv_line (csv.hpp): fields between commas, empty fields kept where
// they stand, including a trailing one (a DEM summary's last column is empty
// for a compression), so that every row of a table has the header's width.
#include "impact/support/csv.hpp"

#include <gtest/gtest.h>

namespace impact {
namespace {

using Fields = std::vector<std::string>;

TEST(CsvLine, FieldsAndEmptyFields) {
  EXPECT_EQ(split_csv_line("a,b,c"), (Fields{"a", "b", "c"}));
  EXPECT_EQ(split_csv_line("a,,c"), (Fields{"a", "", "c"}));
  EXPECT_EQ(split_csv_line("a,b,"), (Fields{"a", "b", ""}));
  EXPECT_EQ(split_csv_line(",,"), (Fields{"", "", ""}));
  EXPECT_EQ(split_csv_line("one"), (Fields{"one"}));
  EXPECT_EQ(split_csv_line(""), Fields{});
}

}  // namespace
}  // namespace impact
