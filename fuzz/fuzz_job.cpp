// libFuzzer target: a job file as bytes -> workcell::job::parseJob. JobError is expected; anything else
// (a YAML exception that was not turned into a JobError, a crash) escapes and libFuzzer reports it.
#include <cstdint>
#include <string>

#include "workcell/job/job.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)workcell::job::parseJob(text, "fuzz.yaml");
  } catch (const workcell::job::JobError&) {
  }
  return 0;
}
