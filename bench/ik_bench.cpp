// IK benchmark: filled in by the change that adds it
#include <benchmark/benchmark.h>
BENCHMARK_MAIN();
