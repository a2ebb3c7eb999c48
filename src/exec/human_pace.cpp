#include "workcell/exec/human_pace.hpp"

#include <cmath>

#include "workcell/hash.hpp"

namespace workcell::exec {

namespace {

// SplitMix64's finaliser: a bijection of 64-bit words that mixes every input bit into every output bit
std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// a double in (0, 1] from the top 53 bits
double unit(std::uint64_t bits) { return (static_cast<double>(bits >> 11) + 1.0) * 0x1.0p-53; }

}  // namespace

double humanNormal(std::uint64_t seed, std::string_view task, std::string_view worker, int repetition) {
  // FNV-1a of the names, so that the draw depends on the text, not on where the string lives
  std::uint64_t h = mix(seed);
  h = mix(h ^ fnv1a64(task));
  h = mix(h ^ fnv1a64(worker));
  h = mix(h ^ static_cast<std::uint64_t>(static_cast<std::uint32_t>(repetition)));
  const double u1 = unit(mix(h ^ 1)), u2 = unit(mix(h ^ 2));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

double humanPace(const job::Worker& worker, const job::Task& task, std::uint64_t seed, double worked_seconds,
                 int repetition) {
  double pace = 1;
  const double spread = task.spread.value_or(worker.spread);
  if (spread > 0) pace *= std::exp(spread * humanNormal(seed, task.name, worker.name, repetition));
  pace *= 1 + worker.fatigue * worked_seconds / 3600;
  if (worker.learning > 0) pace *= std::pow(static_cast<double>(repetition), -worker.learning);
  return pace;
}

}  // namespace workcell::exec
