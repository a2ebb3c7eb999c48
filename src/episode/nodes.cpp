#include "workcell/episode/nodes.hpp"

#include <tinyxml2.h>

#include "workcell/bt/errors.hpp"
#include "workcell/bt/xml_writer.hpp"
#include "workcell/episode/agent_handler.hpp"
#include "workcell/episode/role_allocator.hpp"
#include "workcell/episode/run.hpp"
#include "workcell/episode/task_action.hpp"

namespace workcell::episode {

// Derived so that each branch's status reaches the subtree's parent unchanged:
// - robot: AgentHandler succeeds, the inner Fallback succeeds, the Inverter fails, so the outer Fallback
//   moves on to the Sequence, whose AgentHandler succeeds again and whose RobotTask decides the result;
// - human: AgentHandler fails, so the inner Fallback runs the inverted HumanCommunication. Its SUCCESS
//   becomes FAILURE, then SUCCESS through the outer Inverter, and ends the outer Fallback with SUCCESS.
//   Its FAILURE comes out as FAILURE of the inner branch, so the outer Fallback tries the Sequence, whose
//   AgentHandler fails: the subtree fails. RUNNING passes through every node unchanged.
const char* const kPahTreeXml = R"(<root BTCPP_format="4">
  <BehaviorTree ID="PAH">
    <Fallback name="pah">
      <Inverter>
        <Fallback name="human_branch">
          <AgentHandler name="is_robot" task="{task}"/>
          <Inverter>
            <HumanCommunication name="tell_human" task="{task}"/>
          </Inverter>
        </Fallback>
      </Inverter>
      <Sequence name="robot_branch">
        <AgentHandler name="is_robot" task="{task}"/>
        <RobotTask name="robot_task" task="{task}"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="PAH">
      <input_port name="task" type="std::string">the task this handler runs</input_port>
    </SubTree>
  </TreeNodesModel>
</root>)";

namespace {

// a literal task port must name a task of the job
void checkTask(const bt::NodeConfig& config, const job::Job* job, const std::string& port) {
  if (job == nullptr) return;
  for (const auto& p : config.input_ports) {
    if (p.name != port || bt::isBlackboardPointer(p.value)) continue;
    std::vector<std::string_view> names = port == "tasks" ? bt::splitString(p.value, ';')
                                                          : std::vector<std::string_view>{p.value};
    for (auto name : names) {
      if (!name.empty() && job->findTask(name) == nullptr) {
        throw bt::RuntimeError("unknown task '" + std::string(name) + "': the job " + job->name +
                               " has no such task (" + job->file.string() + ")");
      }
    }
  }
}

}  // namespace

void registerWorkcellNodes(bt::Factory& factory, EpisodeContext* context, const job::Job* job) {
  bt::NodeManifest ra;
  ra.type = bt::NodeType::kControl;
  ra.id = "RoleAllocator";
  ra.ports = RoleAllocator::providedPorts();
  ra.description = "allocates its children's tasks to workers by solving a MILP each tick";
  factory.registerBuilder(ra, [context, job](const std::string& name, bt::NodeConfig config) {
    checkTask(config, job, "tasks");
    return std::make_unique<RoleAllocator>(name, std::move(config), context);
  });

  bt::NodeManifest ah;
  ah.type = bt::NodeType::kCondition;
  ah.id = "AgentHandler";
  ah.ports = AgentHandler::providedPorts();
  ah.description = "SUCCESS when the task's worker is a robot, FAILURE when a human";
  factory.registerBuilder(ah, [context, job](const std::string& name, bt::NodeConfig config) {
    checkTask(config, job, "task");
    return std::make_unique<AgentHandler>(name, std::move(config), context);
  });

  for (auto [id, kind] : {std::pair{"RobotTask", job::WorkerKind::kRobot},
                          std::pair{"HumanCommunication", job::WorkerKind::kHuman}}) {
    bt::NodeManifest m;
    m.type = bt::NodeType::kAction;
    m.id = id;
    m.ports = TaskAction::providedPorts();
    m.description = kind == job::WorkerKind::kRobot ? "runs the task's motion primitives on the allocated robot"
                                                    : "tells the allocated person the task and waits until done";
    factory.registerBuilder(m, [context, job, k = kind](const std::string& name, bt::NodeConfig config) {
      checkTask(config, job, "task");
      return std::make_unique<TaskAction>(name, std::move(config), context, k);
    });
  }
  factory.registerBehaviorTreeFromText(kPahTreeXml, "<workcell PAH>");
}

std::string standardTreeXml(const job::Job& job) {
  bt::TreeDocument doc = standardTree(job);
  // the PAH definition travels with the file, and the writer adds the model of every node type it uses,
  // so Groot2 opens the file as it is
  doc.trees.push_back(bt::parseTreeText(kPahTreeXml, "<workcell PAH>").trees.front());
  bt::Factory factory;
  registerWorkcellNodes(factory, nullptr);
  return bt::writeDocumentXml(doc, factory);
}

}  // namespace workcell::episode
