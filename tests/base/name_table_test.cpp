#include <gtest/gtest.h>

#include "base/name_table.hpp"

namespace imp {
namespace {

enum class Fruit { apple, pear, plum };
constexpr NamedValue<Fruit> kFruits[] = {{"apple", Fruit::apple}, {"pear", Fruit::pear}, {"plum", Fruit::plum}};

TEST(NameTable, ParsingNamingAndListingComeFromOneTable) {
    EXPECT_EQ(value_named<Fruit>(kFruits, "pear"), Fruit::pear);
    EXPECT_EQ(value_named<Fruit>(kFruits, "Pear"), std::nullopt);
    EXPECT_EQ(name_of<Fruit>(kFruits, Fruit::plum), "plum");
    EXPECT_EQ(names_in<Fruit>(kFruits), (std::vector<std::string>{"apple", "pear", "plum"}));
    EXPECT_EQ(joined_names<Fruit>(kFruits), "apple, pear, plum");
}

}  // namespace
}  // namespace imp
