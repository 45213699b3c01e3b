#include <gtest/gtest.h>
TEST(Cli, Placeholder) { EXPECT_TRUE(true); }
