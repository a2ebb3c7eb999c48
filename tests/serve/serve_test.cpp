// The live board, the live executor and the HTTP API of `workcell serve`.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <httplib.h>

#include <atomic>
#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "workcell/episode/run.hpp"
#include "workcell/job/job.hpp"
#include "workcell/serve/live_board.hpp"
#include "workcell/serve/live_executor.hpp"
#include "workcell/serve/server.hpp"

namespace {

using workcell::serve::HumanReport;
using workcell::serve::LiveBoard;
using workcell::serve::LiveExecutor;
using Json = nlohmann::json;
using ::testing::HasSubstr;

workcell::job::Job paperJob() { return workcell::job::loadJob(std::string(WORKCELL_JOBS_DIR) + "/paper-table2"); }

// Tests that a report is taken only for a task given to a person at the browser, once.
TEST(LiveBoardTest, TakesOneReportPerWaitingTask) {
  const auto job = paperJob();
  LiveBoard board(job, {"w4"});
  EXPECT_EQ(board.report("zz", {}).value().status, 404);
  EXPECT_EQ(board.report("a1", {}).value().status, 409);  // nobody waits for a1's report
  board.waitForPerson("a2", "w4", 0, 16);
  const Json state = Json::parse(board.stateJson());
  ASSERT_EQ(state["waiting"].size(), 1U);
  EXPECT_EQ(state["waiting"][0]["task"], "a2");
  EXPECT_EQ(state["waiting"][0]["worker"], "w4");
  EXPECT_EQ(state["waiting"][0]["nominal"], 16.0);
  EXPECT_FALSE(board.hasReport());
  EXPECT_FALSE(board.report("a2", {true, "dropped the part"}).has_value());
  EXPECT_TRUE(board.hasReport());
  EXPECT_EQ(board.report("a2", {}).value().status, 409);  // reported already
  const auto taken = board.takeReport("a2");
  ASSERT_TRUE(taken.has_value());
  EXPECT_TRUE(taken->failed);
  EXPECT_EQ(taken->reason, "dropped the part");
  EXPECT_FALSE(board.takeReport("a2").has_value());
  workcell::episode::RunResult ended;
  ended.success = true;
  board.finish(ended);
  EXPECT_EQ(board.report("a2", {}).value().status, 409);  // the episode has ended
}

// Tests that the task table follows the event log: a start, then a finish or a fail.
TEST(LiveBoardTest, TaskTableFollowsTheLog) {
  const auto job = paperJob();
  LiveBoard board(job, {});
  workcell::exec::EventLog log;
  log.add(0, workcell::exec::GroupStarted{"group1", {"a1"}});
  log.add(0, workcell::exec::TaskStarted{"a1", "w2", 13.0, "x"});
  log.add(2, workcell::exec::TaskStarted{"a3", "w1", 10.0, "x"});
  log.add(13, workcell::exec::TaskFinished{"a1", "w2", 13.0});
  log.add(14, workcell::exec::TaskFailed{"a3", "w1", 12.0, "dropped"});
  board.absorb(log);
  board.setTime(14);
  const Json state = Json::parse(board.stateJson());
  EXPECT_EQ(state["events"], 5);
  const auto& tasks = state["tasks"];
  EXPECT_EQ(tasks[0]["task"], "a1");
  EXPECT_EQ(tasks[0]["state"], "done");
  EXPECT_EQ(tasks[0]["start"], 0.0);
  EXPECT_EQ(tasks[0]["end"], 13.0);
  EXPECT_EQ(tasks[1]["state"], "pending");
  EXPECT_TRUE(tasks[1]["worker"].is_null());
  EXPECT_EQ(tasks[2]["state"], "failed");
  EXPECT_EQ(tasks[2]["reason"], "dropped");
  const auto gantt = board.gantt();
  ASSERT_EQ(gantt.bars.size(), 2U);
  EXPECT_TRUE(gantt.bars[1].failed);
  EXPECT_EQ(gantt.group_starts, std::vector<double>{0.0});
  EXPECT_EQ(board.eventsFrom(3).size(), 2U);
  // the events as events.jsonl writes them
  EXPECT_EQ(board.eventsFrom(3)[0], R"({"t":13.0,"type":"finish","task":"a1","worker":"w2","measured":13.0})");
  EXPECT_TRUE(board.eventsFrom(9).empty());
}

// answers every task the person is given, as a person at the page would, until the episode ends
void answerAll(LiveBoard& board, const std::atomic<bool>& over, const std::string& failing = "") {
  while (!over.load()) {
    const Json state = Json::parse(board.stateJson());
    for (const auto& w : state["waiting"]) {
      const std::string task = w["task"];
      board.report(task, task == failing ? HumanReport{true, "the jig is broken"} : HumanReport{});
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

workcell::episode::RunResult liveRun(const workcell::job::Job& job, LiveBoard& board, const std::string& failing = "") {
  workcell::episode::RunSpec spec;
  spec.job = &job;
  spec.executor = "nominal";
  spec.time_limit = workcell::episode::defaultTimeLimit(job);
  spec.wrap = [&](std::unique_ptr<workcell::exec::Executor> inner) -> std::unique_ptr<workcell::exec::Executor> {
    return std::make_unique<LiveExecutor>(job, std::move(inner), board, 2000.0, spec.time_limit);
  };
  std::atomic<bool> over{false};
  std::thread person([&] { answerAll(board, over, failing); });
  auto r = workcell::episode::run(spec);
  over = true;
  person.join();
  return r;
}

// Tests that a person at the page finishes the paper job: their tasks end when they report, the
// others take their nominal times, and every task is done.
TEST(LiveExecutorTest, PersonAtThePageFinishesTheJob) {
  const auto job = paperJob();
  LiveBoard board(job, {"w4"});
  const auto r = liveRun(job, board);
  ASSERT_TRUE(r.success) << r.failure();
  int mine = 0;
  for (const auto& t : r.tasks) {
    EXPECT_FALSE(t.failed) << t.task;
    if (t.worker == "w4") {
      ++mine;
      // reported within moments of real time, at 2000x: far sooner than the nominal time
      EXPECT_LT(t.measured, job.findTask(t.task)->duration.at("w4")) << t.task;
    } else {
      EXPECT_DOUBLE_EQ(t.measured, job.findTask(t.task)->duration.at(t.worker)) << t.task;
    }
  }
  EXPECT_GT(mine, 0);
  // the board followed the whole episode
  board.absorb(r.events);
  const Json state = Json::parse(board.stateJson());
  for (const auto& t : state["tasks"]) EXPECT_EQ(t["state"], "done") << t["task"];
}

// Tests that a failure the person reports fails the task with their reason.
TEST(LiveExecutorTest, ReportedFailureCarriesTheReason) {
  const auto job = paperJob();
  LiveBoard board(job, {"w4"});
  const auto r = liveRun(job, board, "a2");  // the first task w4 is given in the paper job
  ASSERT_FALSE(r.success);
  bool found = false;
  for (const auto& t : r.tasks) {
    if (t.task != "a2") continue;
    found = true;
    EXPECT_EQ(t.worker, "w4");
    EXPECT_TRUE(t.failed);
    EXPECT_EQ(t.reason, "the jig is broken");
  }
  EXPECT_TRUE(found);
}

// Tests that the pace holds: 2 simulated seconds at 20x take about 0.1 s of real time, not less.
TEST(LiveExecutorTest, KeepsThePace) {
  const auto job = paperJob();
  LiveBoard board(job, {});
  auto inner = workcell::episode::defaultRegistry().make("nominal", {job, 0});
  LiveExecutor live(job, std::move(inner), board, 20.0, 1000);
  const auto start = std::chrono::steady_clock::now();
  live.advanceTo(2.0);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(wall, 0.095);
  EXPECT_DOUBLE_EQ(live.clock().now(), 2.0);
  EXPECT_THAT(board.stateJson(), HasSubstr("\"t\":2.0"));
}

// the status of an answer; -1 when none came (so a broken connection fails the test, not crashes it)
int status(const httplib::Result& res) { return res ? res->status : -1; }

// Tests that an episode whose person never reports ends at its time limit, as run's would, and does not
// wait for ever.
TEST(LiveExecutorTest, PersonWhoNeverReportsMeetsTheTimeLimit) {
  const auto job = paperJob();
  LiveBoard board(job, {"w4"});
  workcell::episode::RunSpec spec;
  spec.job = &job;
  spec.executor = "nominal";
  spec.time_limit = 30;
  spec.wrap = [&](std::unique_ptr<workcell::exec::Executor> inner) -> std::unique_ptr<workcell::exec::Executor> {
    return std::make_unique<LiveExecutor>(job, std::move(inner), board, 1000.0, spec.time_limit);
  };
  const auto r = workcell::episode::run(spec);
  EXPECT_FALSE(r.success);
  ASSERT_FALSE(r.failures.empty());
  EXPECT_EQ(r.failures.front().kind, workcell::episode::FailureKind::kTimeLimit);
  EXPECT_DOUBLE_EQ(r.failures.front().t, 30.0);
}

// Tests that a person's task the tree halts is no longer offered at the page, and a late report is refused.
TEST(LiveExecutorTest, HaltedTaskLeavesThePage) {
  const auto job = paperJob();
  LiveBoard board(job, {"w4"});
  auto inner = workcell::episode::defaultRegistry().make("nominal", {job, 0});
  LiveExecutor live(job, std::move(inner), board, 100.0, 1000);
  ASSERT_FALSE(live.start("a2", "w4").has_value());
  EXPECT_EQ(Json::parse(board.stateJson())["waiting"].size(), 1U);
  live.halt("a2");
  EXPECT_TRUE(Json::parse(board.stateJson())["waiting"].empty());
  EXPECT_EQ(board.report("a2", {}).value().status, 409);
  const auto p = live.progress("a2");
  EXPECT_EQ(p.state, workcell::exec::TaskState::kFailed);
  EXPECT_EQ(p.reason, "halted");
}

class ServerTest : public ::testing::Test {
 protected:
  ServerTest() : job_(paperJob()), board_(job_, {"w4"}) {}
  std::unique_ptr<workcell::serve::Server> serve(const std::string& bind, const std::string& token = "") {
    workcell::serve::ServerOptions o;
    o.bind = bind;
    o.port = 0;
    o.token = token;
    auto s = std::make_unique<workcell::serve::Server>(board_, o);
    s->start();
    return s;
  }
  static Json error(const httplib::Result& res) {
    EXPECT_TRUE(res);
    if (!res) return {};
    EXPECT_EQ(res->get_header_value("Content-Type"), "application/json");
    Json j = Json::parse(res->body, nullptr, false);
    EXPECT_TRUE(j.contains("error")) << res->body;
    return j;
  }
  workcell::job::Job job_;
  LiveBoard board_;
};

// Tests the API's answers to good and bad requests: JSON errors with 4xx codes, never a crash.
TEST_F(ServerTest, AnswersBadRequestsWithJsonErrors) {
  auto server = serve("127.0.0.1");
  httplib::Client c("127.0.0.1", server->port());
  auto state = c.Get("/api/state");
  ASSERT_TRUE(state);
  EXPECT_EQ(status(state), 200);
  EXPECT_EQ(Json::parse(state->body)["job"], "paper-table2");
  auto page = c.Get("/");
  ASSERT_TRUE(page);
  EXPECT_THAT(page->body, HasSubstr("<script src=\"app.js\">"));
  EXPECT_EQ(status(c.Get("/app.js")), 200);
  EXPECT_EQ(status(c.Get("/style.css")), 200);
  auto svg = c.Get("/api/gantt.svg");
  EXPECT_THAT(svg->body, HasSubstr("<svg"));

  auto unknown = c.Post("/api/human/zz", R"({"status":"done"})", "application/json");
  EXPECT_EQ(status(unknown), 404);
  EXPECT_THAT(error(unknown)["error"].get<std::string>(), HasSubstr("no task named 'zz'"));
  auto malformed = c.Post("/api/human/a2", R"({"status":"done")", "application/json");
  EXPECT_EQ(status(malformed), 400);
  EXPECT_THAT(error(malformed)["error"].get<std::string>(), HasSubstr("not JSON"));
  auto bad_status = c.Post("/api/human/a2", R"({"status":"finished"})", "application/json");
  EXPECT_EQ(status(bad_status), 400);
  error(bad_status);
  auto no_reason = c.Post("/api/human/a2", R"({"status":"failed"})", "application/json");
  EXPECT_EQ(status(no_reason), 400);
  EXPECT_THAT(error(no_reason)["error"].get<std::string>(), HasSubstr("reason"));
  auto extra = c.Post("/api/human/a2", R"({"status":"done","duration":3})", "application/json");
  EXPECT_EQ(status(extra), 400);
  auto not_json = c.Post("/api/human/a2", R"({"status":"done"})", "text/plain");
  EXPECT_EQ(status(not_json), 415);
  error(not_json);
  auto not_waiting = c.Post("/api/human/a2", R"({"status":"done"})", "application/json");
  EXPECT_EQ(status(not_waiting), 409);
  error(not_waiting);
  auto huge = c.Post("/api/human/a2", std::string(100 * 1024, ' '), "application/json");
  EXPECT_TRUE(status(huge) == 413 || status(huge) == -1) << status(huge);  // or the connection is cut
  auto bad_from = c.Get("/api/events?from=-1");
  EXPECT_EQ(status(bad_from), 400);
  auto no_frame = c.Get("/api/frame.png");
  EXPECT_EQ(status(no_frame), 404);
  error(no_frame);
  auto elsewhere = c.Get("/etc/passwd");
  EXPECT_EQ(status(elsewhere), 404);
  error(elsewhere);
  // bytes that are not UTF-8, in the path, the task and the query: answered, never a crash
  auto bad_bytes = c.Get("/%FF");
  EXPECT_EQ(status(bad_bytes), 404);
  error(bad_bytes);
  EXPECT_EQ(status(c.Post("/api/human/%FF%FE", R"({"status":"done"})", "application/json")), 404);
  EXPECT_EQ(status(c.Get("/api/events?from=%FF")), 400);
  EXPECT_EQ(status(c.Get("/api/state")), 200);  // still up

  board_.waitForPerson("a2", "w4", 0, 16);
  auto ok = c.Post("/api/human/a2", R"({"status":"done"})", "application/json");
  EXPECT_EQ(status(ok), 200);
  EXPECT_TRUE(board_.takeReport("a2").has_value());
}

// Tests that a loopback server without a token refuses a Host of another name (a page of another site
// reaching it through DNS rebinding).
TEST_F(ServerTest, LoopbackRefusesForeignHost) {
  auto server = serve("127.0.0.1");
  httplib::Client c("127.0.0.1", server->port());
  auto res = c.Get("/api/state", {{"Host", "attacker.example"}});
  EXPECT_EQ(status(res), 403);
  error(res);
}

// Tests that a bind other than loopback needs a token, and that every request must then carry it.
TEST_F(ServerTest, NonLoopbackBindNeedsTheToken) {
  workcell::serve::ServerOptions o;
  o.bind = "0.0.0.0";
  o.port = 0;
  EXPECT_THROW(workcell::serve::Server(board_, o), std::invalid_argument);

  auto server = serve("0.0.0.0", "s3cret");
  httplib::Client c("127.0.0.1", server->port());
  auto missing = c.Get("/api/state");
  EXPECT_EQ(status(missing), 401);
  error(missing);
  auto wrong = c.Get("/api/state", {{"Authorization", "Bearer guess"}});
  EXPECT_EQ(status(wrong), 403);
  auto post = c.Post("/api/human/a2", R"({"status":"done"})", "application/json");
  EXPECT_EQ(status(post), 401);
  EXPECT_EQ(status(c.Get("/api/state", {{"Authorization", "Bearer s3cret"}})), 200);
  EXPECT_EQ(status(c.Get("/api/state?token=s3cret")), 200);
  // the page itself holds no data and loads without it, then sends the token with every request
  EXPECT_EQ(status(c.Get("/")), 200);
  EXPECT_EQ(status(c.Get("/app.js")), 200);
  EXPECT_EQ(status(c.Get("/style.css")), 200);
  EXPECT_EQ(status(c.Get("/api/gantt.svg")), 401);
  EXPECT_EQ(status(c.Get("/api/events")), 401);
}

// Tests which addresses count as loopback.
TEST(ServerAddressTest, Loopback) {
  EXPECT_TRUE(workcell::serve::isLoopback("127.0.0.1"));
  EXPECT_TRUE(workcell::serve::isLoopback("127.1.2.3"));
  EXPECT_TRUE(workcell::serve::isLoopback("localhost"));
  EXPECT_TRUE(workcell::serve::isLoopback("::1"));
  EXPECT_FALSE(workcell::serve::isLoopback("0.0.0.0"));
  EXPECT_FALSE(workcell::serve::isLoopback("127.0.0.1.evil.com"));
  EXPECT_FALSE(workcell::serve::isLoopback("192.168.1.10"));
  EXPECT_FALSE(workcell::serve::isLoopback(""));
}

}  // namespace
