#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "workcell/job/job.hpp"

namespace workcell::cli {

/// A CLI11 check that the value is a finite number (CLI11's ranges let NaN through).
const CLI::Validator& finiteNumber();

/// The job folder's own name: outputs are named after it, never after a name written inside the job.
std::string folderName(const job::Job& job);

}  // namespace workcell::cli
