// N-DoF arm tests: filled in by the change that adds them
#include <gtest/gtest.h>
