#include "parse_test_util.hpp"
