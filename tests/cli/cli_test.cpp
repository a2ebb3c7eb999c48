// End-to-end tests of the workcell command line: exit codes, messages and the files it writes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../support/run_command.hpp"
#include <tinyxml2.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using Result = workcell::testing::CommandResult;
using workcell::testing::readFile;

Result workcell(const std::string& args) { return workcell::testing::runCommand(std::string(WORKCELL_BIN) + " " + args); }

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("workcell_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "job");
    std::ofstream(dir_ / "job" / "job.yaml") << R"(job: small
workers:
  - {name: r1, kind: robot}
  - {name: h1, kind: human}
tasks:
  - {name: t1, duration: {r1: 10, h1: 12}}
  - {name: t2, duration: {r1: 5, h1: 4}}
  - {name: t3, duration: {r1: 7}}
groups:
  - [t1, t2, t3]
)";
  }
  void TearDown() override { fs::remove_all(dir_); }
  // quotes a path for the shell (built up in steps: GCC 12 warns falsely on "'" + s + "'")
  static std::string q(const fs::path& p) {
    std::string s = "'";
    s += p.string();
    s += '\'';
    return s;
  }
  fs::path dir_;
};

// Tests that tree check accepts a good file and names its trees, and export round-trips through check.
TEST_F(CliTest, TreeCheckAndExport) {
  ASSERT_EQ(workcell("tree build " + q(dir_ / "job")).code, 0);
  auto check = workcell("tree check " + q(dir_ / "job" / "tree.xml"));
  EXPECT_EQ(check.code, 0) << check.out;
  EXPECT_THAT(check.out, HasSubstr("BehaviorTree Job"));
  EXPECT_THAT(check.out, HasSubstr("BehaviorTree PAH"));
  auto exported = workcell("tree export " + q(dir_ / "job" / "tree.xml"));
  ASSERT_EQ(exported.code, 0);
  std::ofstream(dir_ / "exported.xml") << exported.out;
  EXPECT_EQ(workcell("tree check " + q(dir_ / "exported.xml")).code, 0);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(exported.out.c_str()), tinyxml2::XML_SUCCESS);
  EXPECT_NE(doc.RootElement()->FirstChildElement("TreeNodesModel"), nullptr);
}

// Tests that a broken tree file exits 2 with FILE:LINE: and the reason.
TEST_F(CliTest, TreeCheckRejectsBrokenFile) {
  std::ofstream(dir_ / "bad.xml") << "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"M\">\n<Sequence>\n<Nope/>\n"
                                     "</Sequence></BehaviorTree></root>";
  auto r = workcell("tree check " + q(dir_ / "bad.xml"));
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.out, HasSubstr((dir_ / "bad.xml").string() + ":4: unknown node type 'Nope'"));
}

// Tests that run writes events, summary and Gantt that agree: the Gantt's bars are the summary's tasks.
TEST_F(CliTest, RunWritesConsistentOutputs) {
  auto r = workcell("run " + q(dir_ / "job") + " --policy binary --out " + q(dir_ / "out"));
  ASSERT_EQ(r.code, 0) << r.out;
  const auto summary = nlohmann::json::parse(readFile(dir_ / "out" / "summary.json"));
  for (const char* key : {"job", "policy", "executor", "solver", "seed", "makespan", "tasks", "workers", "solves",
                          "solve_time_ms"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  EXPECT_EQ(summary["policy"], "binary");
  ASSERT_EQ(summary["tasks"].size(), 3u);

  // every line of events.jsonl is an object with t and type, in time order
  std::istringstream events(readFile(dir_ / "out" / "events.jsonl"));
  double last = 0;
  int lines = 0;
  for (std::string line; std::getline(events, line); ++lines) {
    const auto e = nlohmann::json::parse(line);
    ASSERT_TRUE(e.contains("t") && e.contains("type"));
    EXPECT_GE(e["t"].get<double>(), last);
    last = e["t"].get<double>();
  }
  EXPECT_GT(lines, 5);

  tinyxml2::XMLDocument svg;
  ASSERT_EQ(svg.LoadFile((dir_ / "out" / "gantt.svg").c_str()), tinyxml2::XML_SUCCESS);
  std::map<std::string, std::pair<std::string, double>> bars;
  std::function<void(const tinyxml2::XMLElement*)> walk = [&](const tinyxml2::XMLElement* e) {
    if (e->Attribute("data-task") != nullptr) {
      bars[e->Attribute("data-task")] = {e->Attribute("data-worker"), e->DoubleAttribute("data-start")};
    }
    for (auto* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) walk(c);
  };
  walk(svg.RootElement());
  ASSERT_EQ(bars.size(), summary["tasks"].size());
  for (const auto& t : summary["tasks"]) {
    const auto& bar = bars.at(t["task"].get<std::string>());
    EXPECT_EQ(bar.first, t["worker"].get<std::string>());
    EXPECT_DOUBLE_EQ(bar.second, t["start"].get<double>());
  }
}

// Tests that compare prints one row per policy and writes compare.csv and a stacked Gantt.
TEST_F(CliTest, CompareWritesTableAndStackedGantt) {
  auto r = workcell("compare " + q(dir_ / "job") + " --policies none,binary,remaining --out " + q(dir_ / "cmp"));
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* p : {"none", "binary", "remaining"}) EXPECT_THAT(r.out, HasSubstr(p));
  std::istringstream csv(readFile(dir_ / "cmp" / "compare.csv"));
  std::vector<std::string> rows;
  for (std::string line; std::getline(csv, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], "job,policy,seed,executor,solver,status,makespan,solves,idle_r1,idle_h1");
  EXPECT_THAT(rows[1], ::testing::StartsWith("small,none,0,nominal,auto,success,"));
  const std::string svg = readFile(dir_ / "cmp" / "gantt.svg");
  for (const char* p : {"policy: none", "policy: binary", "policy: remaining"}) EXPECT_THAT(svg, HasSubstr(p));
}

// Tests that a bad job file exits 2 with FILE:LINE: key path, and leaves no output folder.
TEST_F(CliTest, BadJobLeavesNoOutput) {
  std::ofstream(dir_ / "job" / "job.yaml", std::ios::app) << "  - [t9]\n";
  auto r = workcell("run " + q(dir_ / "job") + " --out " + q(dir_ / "out"));
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.out, HasSubstr("job.yaml:11: groups[1][0]: unknown task 't9'"));
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// Tests that a tree naming a task the job lacks is rejected with the tree file and line.
TEST_F(CliTest, TreeReferencingUnknownTask) {
  std::ofstream(dir_ / "job" / "tree.xml") << R"(<root BTCPP_format="4"><BehaviorTree ID="Job">
<RoleAllocator tasks="t1;t7"><SubTree ID="PAH" task="t1"/><SubTree ID="PAH" task="t7"/></RoleAllocator>
</BehaviorTree></root>)";
  auto r = workcell("run " + q(dir_ / "job") + " --out " + q(dir_ / "out"));
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.out, HasSubstr("tree.xml:2: unknown task 't7'"));
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

#ifdef WORKCELL_HAS_SERVE
// Tests that serve checks its arguments before it listens: a bind beyond loopback without a token, a
// worker who is not a human, a bad speed; each a usage error naming the flag, with nothing written.
TEST_F(CliTest, ServeRejectsBadArgumentsBeforeListening) {
  const std::string job = q(dir_ / "job");
  const std::string out = " --out " + q(dir_ / "out") + " --port 0 --linger 0";
  auto open = workcell("serve " + job + " --bind 0.0.0.0" + out);
  EXPECT_EQ(open.code, 2);
  EXPECT_THAT(open.out, HasSubstr("--token"));
  auto robot = workcell("serve " + job + " --human r1" + out);
  EXPECT_EQ(robot.code, 2);
  EXPECT_THAT(robot.out, HasSubstr("--human: 'r1' is not a human worker"));
  EXPECT_THAT(robot.out, HasSubstr("h1"));
  auto twice = workcell("serve " + job + " --human h1,h1" + out);
  EXPECT_EQ(twice.code, 2);
  EXPECT_THAT(twice.out, HasSubstr("named twice"));
  EXPECT_EQ(workcell("serve " + job + " --speed 0" + out).code, 2);
  EXPECT_EQ(workcell("serve " + job + " --speed nan" + out).code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// Tests that serve without a person at the page runs the episode at its pace and writes what run writes.
TEST_F(CliTest, ServeWritesTheOutputsOfRun) {
  auto r = workcell("serve " + q(dir_ / "job") + " --out " + q(dir_ / "out") + " --port 0 --speed 500 --linger 0");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("serving small at http://127.0.0.1:"));
  auto plain = workcell("run " + q(dir_ / "job") + " --out " + q(dir_ / "run"));
  ASSERT_EQ(plain.code, 0);
  for (const char* f : {"events.jsonl", "summary.json", "gantt.svg"}) EXPECT_TRUE(fs::exists(dir_ / "out" / f)) << f;
  // paced or not, the same episode: the tree is ticked at the same times
  EXPECT_EQ(readFile(dir_ / "out" / "events.jsonl"), readFile(dir_ / "run" / "events.jsonl"));
}
#endif

// Tests that bad arguments exit 2 with CLI11's message.
TEST_F(CliTest, BadArguments) {
  auto r = workcell("run " + q(dir_ / "job") + " --policy sometimes");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.out, HasSubstr("--policy"));
  EXPECT_EQ(workcell("compare " + q(dir_ / "job") + " --policies none,often").code, 2);
  EXPECT_EQ(workcell("frobnicate").code, 2);
  // executors are the registry's, checked by the episode library: the message lists them
  r = workcell("run " + q(dir_ / "job") + " --executor quantum");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.out, HasSubstr("--executor: 'quantum' is not available in this build; expected one of: nominal"));
  EXPECT_EQ(workcell("optimum " + q(dir_ / "job") + " --seed -1").code, 2);
  EXPECT_EQ(workcell("run --help").code, 0);
}

// Tests that the shipped jobs pass tree check and run with every policy.
TEST(ShippedJobsTest, PaperJobRunsUnderEveryPolicy) {
  const fs::path out = fs::temp_directory_path() / "workcell_cli_paper";
  fs::remove_all(out);
  for (const char* p : {"none", "binary", "remaining"}) {
    auto r = workcell(std::string("run ") + WORKCELL_JOBS_DIR "/paper-table2 --policy " + p + " --force --out " + out.string());
    EXPECT_EQ(r.code, 0) << r.out;
  }
  EXPECT_EQ(workcell(std::string("tree check ") + WORKCELL_JOBS_DIR "/paper-table2/tree.xml").code, 0);
  EXPECT_EQ(workcell(std::string("tree check ") + WORKCELL_JOBS_DIR "/kitting/tree.xml").code, 0);
  // the reference's job has no physics workcell: asking for one is a clear error before anything runs
  auto physics = workcell(std::string("run ") + WORKCELL_JOBS_DIR "/paper-table2 --executor physics --force --out " + out.string());
  EXPECT_EQ(physics.code, 2);
#ifdef WORKCELL_HAS_SIM
  EXPECT_THAT(physics.out, HasSubstr("needs a mount"));
#else
  EXPECT_THAT(physics.out, HasSubstr("'physics' is not available in this build"));
#endif
  fs::remove_all(out);
}

}  // namespace

namespace {

// Tests that bench alloc runs a reduced sweep with both solvers and writes a well-formed CSV and SVG.
TEST(BenchAllocTest, ReducedSweepWritesCsvAndSvg) {
  const fs::path out = fs::temp_directory_path() / "workcell_bench_alloc_test";
  fs::remove_all(out);
  auto r = workcell("bench alloc --sizes 1,3 --reps 2 --solver all --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("slope"));
  EXPECT_THAT(r.out, HasSubstr("within 20%"));
  std::istringstream csv(readFile(out / "alloc.csv"));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "experiment,n,solver,reps,mean_ms,min_ms,max_ms,solves");
  int rows = 0;
  for (std::string line; std::getline(csv, line); ++rows) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 8u) << line;
    EXPECT_TRUE(cells[2] == "lsap" || cells[2] == "glpk");
    EXPECT_EQ(cells[3], "2");
    EXPECT_GT(std::stod(cells[4]), 0);
    EXPECT_LE(std::stod(cells[5]), std::stod(cells[4]));
    EXPECT_GE(std::stod(cells[6]), std::stod(cells[4]));
    EXPECT_GE(std::stoi(cells[7]), 1);
  }
  EXPECT_EQ(rows, 3 * 2 * 2);
  tinyxml2::XMLDocument svg;
  ASSERT_EQ(svg.LoadFile((out / "alloc.svg").c_str()), tinyxml2::XML_SUCCESS);
  EXPECT_THAT(readFile(out / "alloc.svg"), HasSubstr("parallel (glpk)"));
  fs::remove_all(out);
}

}  // namespace

#ifdef WORKCELL_HAS_SIM
namespace {

// Tests that robot check prints what a job would get of a model, writes the converted model and its
// meshes only into new files, and refuses a broken model or bad arguments with exit 2.
TEST_F(CliTest, RobotCheckPrintsAndWritesTheConvertedModel) {
  const std::string root = WORKCELL_ROOT_DIR;
  const Result arm7 = workcell("robot check " + root + "/models/arm7.urdf --tool flange --samples 500");
  ASSERT_EQ(arm7.code, 0) << arm7.out;
  EXPECT_THAT(arm7.out, HasSubstr("degrees of freedom: 7"));
  EXPECT_THAT(arm7.out, HasSubstr("chain: base_link"));
  EXPECT_THAT(arm7.out, HasSubstr("gripper: workcell (driven fingers"));
  EXPECT_THAT(arm7.out, HasSubstr("reach (500 sampled joint configurations)"));
  // without --tool, the end of the URDF's arm chain: our arm's flange
  const Result guessed = workcell("robot check " + root + "/models/arm7.urdf --samples 10");
  ASSERT_EQ(guessed.code, 0) << guessed.out;
  EXPECT_THAT(guessed.out, HasSubstr("tool: flange (the end of the chain"));

  const std::string ur5 = root + "/tests/fixtures/robots/ur_description";
  const fs::path out = dir_ / "ur5.xml";
  const std::string cmd = "robot check " + ur5 + "/urdf/ur5.urdf --tool tool0 --package ur_description=" + ur5 +
                          " --samples 200 --mjcf " + q(out);
  const Result first = workcell(cmd);
  ASSERT_EQ(first.code, 0) << first.out;
  EXPECT_THAT(first.out, HasSubstr("degrees of freedom: 6"));
  EXPECT_THAT(first.out, HasSubstr("shoulder_pan_joint"));
  EXPECT_THAT(first.out, HasSubstr("is COLLADA"));  // the .dae visuals fell back, and it says so
  ASSERT_TRUE(fs::is_regular_file(out));
  int meshes = 0;
  for (const auto& e : fs::directory_iterator(dir_)) meshes += e.path().extension() == ".stl" ? 1 : 0;
  EXPECT_GE(meshes, 6);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile(out.c_str()), tinyxml2::XML_SUCCESS);
  EXPECT_NE(doc.FirstChildElement("mujoco"), nullptr);
  // a second run refuses to write over the first, which stays as it was
  const std::string before = readFile(out);
  const Result second = workcell(cmd);
  EXPECT_EQ(second.code, 2) << second.out;
  EXPECT_THAT(second.out, HasSubstr("exists"));
  EXPECT_EQ(readFile(out), before);

  // a mesh package that is not given: the message names the URDF, the link and the URI
  const Result missing = workcell("robot check " + ur5 + "/urdf/ur5.urdf --tool tool0");
  EXPECT_EQ(missing.code, 2) << missing.out;
  EXPECT_THAT(missing.out, HasSubstr("ur5.urdf"));
  EXPECT_THAT(missing.out, HasSubstr("package://ur_description"));
  // bad arguments
  EXPECT_EQ(workcell("robot check " + root + "/models/arm7.urdf --tool nowhere").code, 2);
  EXPECT_EQ(workcell("robot check " + root + "/tests/fixtures/robots/mjcf-job/arm7.xml").code, 2);  // MJCF: --tool needed
  EXPECT_EQ(workcell("robot check " + root + "/models/arm7.urdf --tool flange --gripper claw").code, 2);
  EXPECT_EQ(workcell("robot check " + root + "/models/arm7.urdf --tool flange --package nonsense").code, 2);
  EXPECT_EQ(workcell("robot check " + root + "/models/arm7.urdf --tool flange --tcp-offset 0,nan,0").code, 2);
  EXPECT_EQ(workcell("robot check " + root + "/jobs/kitting/job.yaml --tool flange").code, 2);
}
}  // namespace
#endif
