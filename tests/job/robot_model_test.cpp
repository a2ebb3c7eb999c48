// The keys of a job that bring robots and a scene of the user's own: packages, scene, workers[].model.
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "workcell/job/job.hpp"

namespace workcell::job {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// a job folder with a robot model, a package root and a scene file
class RobotModelJobTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("workcell_robot_model_job_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "job");
    fs::create_directories(dir_ / "robots" / "ur_description" / "urdf");
    std::ofstream(dir_ / "robots" / "ur_description" / "urdf" / "ur5.urdf") << "<robot name=\"ur5\"/>";
    std::ofstream(dir_ / "job" / "cell.xml") << "<mujoco/>";
  }
  void TearDown() override { fs::remove_all(dir_); }

  // job.yaml text with the workers given, written and loaded; the error message when it fails
  Job load(const std::string& head, const std::string& workers, std::string* error = nullptr) {
    const std::string text = "job: byo\n" + head + "workers:\n" + workers +
                             "tasks:\n  - name: move_it\n    duration: {left: 5}\n    primitives:\n"
                             "      - {type: pick, part: box}\ngroups:\n  - [move_it]\n";
    std::ofstream(dir_ / "job" / "job.yaml") << text;
    try {
      return loadJob(dir_ / "job");
    } catch (const JobError& e) {
      if (error == nullptr) throw;
      *error = e.what();
    }
    return Job{};
  }

  std::string errorOf(const std::string& head, const std::string& workers) {
    std::string error;
    load(head, workers, &error);
    EXPECT_FALSE(error.empty()) << workers;
    return error;
  }

  fs::path dir_;
};

// Tests that paths are resolved against the job folder and every key is read.
TEST_F(RobotModelJobTest, ReadsModelPackagesAndScene) {
  const Job job = load("packages: {ur_description: ../robots/ur_description}\nscene: [cell.xml, default]\n",
                       "  - name: left\n    kind: robot\n    mount: [0, 0, 0.75, 90]\n"
                       "    model: {urdf: ../robots/ur_description/urdf/ur5.urdf, tool: tool0, tcp_offset: [0, 0, 0.1],"
                       " base: base_link, gripper: own, fingers: [f1, f2]}\n");
  ASSERT_EQ(job.packages.size(), 1u);
  EXPECT_EQ(job.packages.at("ur_description"), (dir_ / "robots" / "ur_description").lexically_normal());
  ASSERT_EQ(job.scene.size(), 2u);
  EXPECT_EQ(job.scene[0], (dir_ / "job" / "cell.xml").lexically_normal());
  EXPECT_TRUE(job.scene[1].empty());  // the shipped workcell
  EXPECT_EQ(job.scene_sources[0].line, 3);
  const Worker& w = job.workers.at(0);
  ASSERT_TRUE(w.model.has_value());
  EXPECT_EQ(w.model->urdf, (dir_ / "robots" / "ur_description" / "urdf" / "ur5.urdf").lexically_normal());
  EXPECT_EQ(w.model->tool, "tool0");
  EXPECT_EQ(w.model->base, "base_link");
  EXPECT_EQ(w.model->gripper, Gripper::kOwn);
  EXPECT_EQ(w.model->fingers, (std::vector<std::string>{"f1", "f2"}));
  ASSERT_TRUE(w.model->tcp_offset.has_value());
  EXPECT_DOUBLE_EQ((*w.model->tcp_offset)[2], 0.1);
  EXPECT_EQ(w.model->source.line, 8);
}

// Tests that each wrong model key is an error at its line, naming the key and what was expected.
TEST_F(RobotModelJobTest, WrongModelKeysNameTheLine) {
  const std::string robot = "  - name: left\n    kind: robot\n    mount: [0, 0, 0.75, 90]\n";
  EXPECT_THAT(errorOf("", robot + "    model: {urdf: missing.urdf, tool: tool0}\n"),
              AllOf(HasSubstr("job.yaml:6:"), HasSubstr("workers[0].model.urdf"), HasSubstr("missing.urdf"),
                    HasSubstr("is not a file")));
  EXPECT_THAT(errorOf("", robot + "    model: {tool: tool0}\n"), HasSubstr("expected urdf: FILE or mjcf: FILE"));
  EXPECT_THAT(errorOf("", robot + "    model: {urdf: cell.xml, mjcf: cell.xml, tool: t}\n"),
              HasSubstr("both urdf and mjcf"));
  EXPECT_THAT(errorOf("", robot + "    model: {urdf: cell.xml}\n"), HasSubstr("workers[0].model.tool: missing"));
  EXPECT_THAT(errorOf("", robot + "    model: {urdf: cell.xml, tool: t, gripper: claw}\n"),
              AllOf(HasSubstr("workers[0].model.gripper"), HasSubstr("found 'claw'")));
  EXPECT_THAT(errorOf("", robot + "    model: {urdf: cell.xml, tool: t, gripper: own}\n"),
              HasSubstr("workers[0].model.fingers: missing"));
  EXPECT_THAT(errorOf("", robot + "    model: {urdf: cell.xml, tool: t, fingers: [a]}\n"),
              HasSubstr("fingers are for gripper: own"));
  EXPECT_THAT(errorOf("", robot + "    model: {urdf: cell.xml, tool: t, tcp_offset: [0, 0, 5]}\n"),
              HasSubstr("within 1 m"));
  EXPECT_THAT(errorOf("", robot + "    model: {urdf: cell.xml, tool: t, tool_link: x}\n"),
              HasSubstr("tool_link"));
  EXPECT_THAT(errorOf("", "  - name: left\n    kind: human\n    model: {urdf: cell.xml, tool: t}\n"),
              HasSubstr("only a robot has a model"));
}

// Tests that a scene or package entry that names nothing is an error at its line.
TEST_F(RobotModelJobTest, WrongSceneAndPackagesNameTheLine) {
  const std::string robot = "  - name: left\n    kind: robot\n";
  EXPECT_THAT(errorOf("scene: [cell.xml, nowhere.xml]\n", robot),
              AllOf(HasSubstr("job.yaml:2:"), HasSubstr("scene[1]"), HasSubstr("nowhere.xml")));
  EXPECT_THAT(errorOf("scene: []\n", robot), HasSubstr("expected a list of MJCF files"));
  EXPECT_THAT(errorOf("packages: {ur_description: ../nowhere}\n", robot),
              AllOf(HasSubstr("packages.ur_description"), HasSubstr("is not a folder")));
  EXPECT_THAT(errorOf("packages: [a, b]\n", robot), HasSubstr("packages"));
}

// Tests that a robot without a gripper is not given a step that needs one.
TEST_F(RobotModelJobTest, NoGripperRefusesPicks) {
  EXPECT_THAT(errorOf("", "  - name: left\n    kind: robot\n    model: {urdf: cell.xml, tool: t, gripper: none}\n"),
              AllOf(HasSubstr("job.yaml:10:"), HasSubstr("primitives[0]"), HasSubstr("gripper: none"), HasSubstr("pick step")));
}

}  // namespace
}  // namespace workcell::job
