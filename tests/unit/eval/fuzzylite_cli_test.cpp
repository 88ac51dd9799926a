#include <gtest/gtest.h>
TEST(FuzzyliteCli, Placeholder) { GTEST_SKIP() << "todo"; }
