#include <gtest/gtest.h>
TEST(FuzzyliteLibrary, Placeholder) { GTEST_SKIP() << "todo"; }
