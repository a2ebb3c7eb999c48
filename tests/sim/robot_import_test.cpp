// Import tests: filled in by the change that adds them
#include <gtest/gtest.h>
