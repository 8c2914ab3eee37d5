// docs/language.md documents every core builtin with its exact signature.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "eval/builtins.hpp"

namespace imp {
namespace {

TEST(LanguageDocs, ListEveryCoreBuiltinWithItsSignature) {
    std::ifstream in(std::string(IMP_SOURCE_DIR) + "/docs/language.md");
    ASSERT_TRUE(in) << "docs/language.md is missing";
    std::stringstream text;
    text << in.rdbuf();
    const std::string docs = text.str();
    for (const char* category : {"math", "fields", "vectors", "output", "lists", "strings"}) {
        auto builtins = default_builtins().list(category);
        EXPECT_FALSE(builtins.empty()) << category;
        for (const Builtin* b : builtins)
            EXPECT_NE(docs.find("`" + b->signature + "`"), std::string::npos)
                << "docs/language.md does not show `" << b->signature << "`";
    }
}

}  // namespace
}  // namespace imp
