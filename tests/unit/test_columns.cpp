// The log's columns: each source's names and values given together, in the order the sources were added.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "gazelab/loop/columns.hpp"

namespace gazelab {
namespace {

TEST(Columns, EachSourcesValuesFollowItsNamesInOrder) {
  Columns columns;
  double a = 1.0;
  columns.add("a", [&] { return a; });
  columns.add({"b_x", "b_y"}, [](std::vector<double>& out) { out.insert(out.end(), {2.0, 3.0}); });
  columns.add(std::vector<std::string>{}, [](std::vector<double>& out) { out.push_back(99.0); });  // no names: none
  EXPECT_EQ(columns.names(), (std::vector<std::string>{"a", "b_x", "b_y"}));
  std::vector<double> row{7.0};
  columns.fill(row);
  EXPECT_EQ(row, (std::vector<double>{1.0, 2.0, 3.0}));
  a = 4.0;  // values are read at each fill
  columns.fill(row);
  EXPECT_EQ(row, (std::vector<double>{4.0, 2.0, 3.0}));
}

TEST(Columns, ASourceThatGivesTooFewValuesIsRefusedByName) {
  Columns columns;
  columns.add("a", [] { return 1.0; });
  columns.add({"b_x", "b_y"}, [](std::vector<double>& out) { out.push_back(2.0); });
  std::vector<double> row;
  try {
    columns.fill(row);
    FAIL() << "a short source must be refused";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "log columns from b_x: 1 values for 2 names");
  }
}

}  // namespace
}  // namespace gazelab
