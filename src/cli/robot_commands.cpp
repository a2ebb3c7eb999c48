#include "robot_commands.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "guard.hpp"
#include "workcell/job/robot_rules.hpp"
#include "workcell/robot/report.hpp"
#include "workcell/sim/physics_executor.hpp"
#include "workcell/sim/scene.hpp"

namespace workcell::cli {

namespace {

namespace fs = std::filesystem;

struct RobotOptions {
  std::string model;
  std::string tool;
  std::string base;
  std::vector<double> tcp_offset;
  std::vector<double> tcp_rpy;
  std::string gripper = "workcell";
  std::vector<std::string> fingers;
  std::vector<std::string> packages;
  std::string out;
  int samples = 4000;
};

// X,Y,Z or ROLL,PITCH,YAW as given on the command line; checked for their count here, for their range by
// the model rules
job::Vec3 triple(const std::vector<double>& values, const std::string& message) {
  if (values.size() != 3) throw std::invalid_argument(message);
  return {values[0], values[1], values[2]};
}

// the gripper and its fingers, as the model rules allow them
void setGripper(const RobotOptions& o, robot::RobotModelSpec& spec) {
  const std::optional<job::Gripper> gripper = job::gripperNamed(o.gripper);
  if (!gripper) throw std::invalid_argument("--gripper: expected workcell, own or none, found '" + o.gripper + "'");
  spec.gripper = sim::gripperMode(*gripper);
  switch (job::fingersFit(*gripper, !o.fingers.empty())) {
    case job::FingersFit::kMissing:
      throw std::invalid_argument("--fingers: missing; --gripper own drives the model's finger joints");
    case job::FingersFit::kNotOwn:
      throw std::invalid_argument("--fingers: only with --gripper own");
    case job::FingersFit::kFits:
      break;
  }
  if (const auto k = job::repeatedFinger(o.fingers)) {
    throw std::invalid_argument("--fingers: '" + o.fingers[*k] + "' is listed twice");
  }
  spec.fingers = o.fingers;
}

robot::RobotModelSpec specOf(const RobotOptions& o) {
  robot::RobotModelSpec spec;
  const auto format = job::modelFormatOf(o.model);
  if (!format) throw std::invalid_argument("MODEL: '" + o.model + "' is neither a .urdf nor an MJCF .xml file");
  (*format == job::ModelFormat::kUrdf ? spec.urdf : spec.mjcf) = o.model;
  spec.tool = o.tool;
  spec.base = o.base;
  if (!o.tcp_offset.empty()) {
    spec.tcp_offset = triple(o.tcp_offset, "--tcp-offset: expected X,Y,Z in metres");
    if (!job::tcpOffsetFits(spec.tcp_offset)) {
      throw std::invalid_argument("--tcp-offset: expected X,Y,Z within 1 m of the tool frame");
    }
  }
  if (!o.tcp_rpy.empty()) {
    spec.tcp_rpy = triple(o.tcp_rpy, "--tcp-rpy: expected ROLL,PITCH,YAW in degrees");
    if (!job::tcpRpyFits(spec.tcp_rpy)) {
      throw std::invalid_argument("--tcp-rpy: expected ROLL,PITCH,YAW in degrees, each within 360");
    }
  }
  setGripper(o, spec);
  for (const auto& p : o.packages) {
    const auto eq = p.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == p.size()) {
      throw std::invalid_argument("--package: expected NAME=FOLDER, found '" + p + "'");
    }
    spec.packages[p.substr(0, eq)] = p.substr(eq + 1);
  }
  return spec;
}

// writes bytes to path through a temporary file in the same folder, never over an existing file
void writeNew(const fs::path& path, const std::string& bytes) {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(path, ec))) {
    throw std::invalid_argument("--mjcf: '" + path.string() + "' exists; workcell writes only new files");
  }
  const fs::path tmp = path.parent_path() / ("." + path.filename().string() + ".workcell-tmp");
  {
    // created exclusively: a file or link of that name that workcell did not make is left alone
    std::FILE* out = std::fopen(tmp.c_str(), "wbx");
    if (out == nullptr) {
      throw std::invalid_argument("--mjcf: cannot create '" + tmp.string() + "' (" +
                                  (fs::exists(fs::symlink_status(tmp, ec)) ? "it exists" : "no permission") +
                                  "); workcell writes only new files");
    }
    const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), out) == bytes.size();
    if (std::fclose(out) != 0 || !ok) {
      fs::remove(tmp, ec);
      throw std::runtime_error("cannot write '" + tmp.string() + "'");
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot write '" + path.string() + "'");
  }
}

// the converted document and the meshes it names, beside it
void writeModel(const robot::RobotReport& report, const fs::path& out) {
  const fs::path dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  if (!fs::is_directory(dir)) throw std::invalid_argument("--mjcf: the folder '" + dir.string() + "' does not exist");
  for (const auto& f : report.robot.files) {
    const fs::path p = dir / f.name;
    if (p.filename() == out.filename()) {
      throw std::invalid_argument("--mjcf: '" + out.string() + "' is the name of one of the model's mesh files");
    }
    std::error_code ec;
    if (fs::exists(fs::symlink_status(p, ec))) {
      throw std::invalid_argument("--mjcf: the mesh file '" + p.string() + "' exists; workcell writes only new files");
    }
  }
  if (fs::exists(fs::symlink_status(out))) {
    throw std::invalid_argument("--mjcf: '" + out.string() + "' exists; workcell writes only new files");
  }
  // all or nothing: what this run wrote goes again when a later file cannot be written
  std::vector<fs::path> written;
  try {
    for (const auto& f : report.robot.files) {
      writeNew(dir / f.name, f.content);
      written.push_back(dir / f.name);
    }
    writeNew(out, report.mjcf);
  } catch (...) {
    std::error_code ec;
    for (const auto& p : written) fs::remove(p, ec);
    throw;
  }
}

int checkRobotCommand(const RobotOptions& o) {
  robot::RobotModelSpec spec = specOf(o);
  if (spec.tool.empty()) {
    // without --tool, the end of the URDF's arm; an MJCF model must name it
    try {
      spec.tool = robot::defaultToolLink(spec);
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(e.what());
    }
    if (spec.tool.empty()) throw std::invalid_argument("--tool: missing; expected the body the tool centre point sits on in " + o.model);
    std::cout << "tool: " << spec.tool << " (the end of the chain; --tool names another)\n";
  }
  robot::RobotReport report;
  try {
    report = robot::checkRobot(spec, sim::modelsDir(), o.samples);
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::runtime_error& e) {
    // a broken model is bad input
    throw std::invalid_argument(std::string(e.what()));
  }
  std::cout << robot::formatRobotReport(report);
  if (!o.out.empty()) {
    writeModel(report, o.out);
    std::cout << "wrote " << o.out;
    if (!report.robot.files.empty()) std::cout << " and " << report.robot.files.size() << " mesh files beside it";
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

void addRobotCommands(CLI::App& app) {
  auto* robot = app.add_subcommand("robot", "Check robot models (URDF or MJCF) before a job uses them");
  robot->require_subcommand(1);
  auto* check = robot->add_subcommand(
      "check", "Import a robot arm and print its chain, limits, mass, tool frame and reach");
  auto o = std::make_shared<RobotOptions>();
  check->add_option("MODEL", o->model, "a URDF (.urdf) or MJCF (.xml) file")->required()->check(CLI::ExistingFile);
  check->add_option("--tool", o->tool,
                    "the flange or hand link the tool centre point sits on (URDF default: the end of the arm's chain)");
  check->add_option("--base", o->base, "the first link of the chain (default: the root link)");
  check->add_option("--tcp-offset", o->tcp_offset, "X,Y,Z of the tool centre point in the tool frame, metres")
      ->delimiter(',')
      ->check(finiteNumber());
  check->add_option("--tcp-rpy", o->tcp_rpy, "ROLL,PITCH,YAW of the tool centre point's frame in the tool frame, degrees")
      ->delimiter(',')
      ->check(finiteNumber());
  check->add_option("--gripper", o->gripper, "workcell (the shipped gripper), own (the model's fingers) or none")
      ->capture_default_str();
  check->add_option("--fingers", o->fingers, "with --gripper own: the model's finger joints")->delimiter(',');
  check->add_option("--package", o->packages, "NAME=FOLDER, the root of package://NAME/... (repeatable)");
  check->add_option("--mjcf", o->out, "write the converted model to this new file (its meshes beside it)");
  check->add_option("--samples", o->samples, "joint configurations sampled for the reach")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  check->callback([o] { guarded([&] { return checkRobotCommand(*o); }); });
}

}  // namespace workcell::cli
