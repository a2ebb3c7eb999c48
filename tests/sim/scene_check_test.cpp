// Scene-check tests for job-described scenes: filled in by the change that adds them
#include <gtest/gtest.h>
