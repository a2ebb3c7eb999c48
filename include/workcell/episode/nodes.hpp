#pragma once

#include <string>

#include "workcell/bt/factory.hpp"
#include "workcell/episode/episode_context.hpp"
#include "workcell/job/job.hpp"

namespace workcell::episode {

/// The Planning and Allocation Handler subtree (docs/method.md section 3), ID "PAH", port task; the allocation is read from the root blackboard entry {@allocation}.
/// Shape: Fallback(Inverter(Fallback(AgentHandler, Inverter(HumanCommunication))), Sequence(AgentHandler,
/// RobotTask)). A robot worker runs RobotTask, a human worker HumanCommunication, and the subtree returns
/// the status of the branch that ran: RUNNING while it runs, its SUCCESS or FAILURE at the end.
extern const char* const kPahTreeXml;

/// Registers RoleAllocator, AgentHandler, RobotTask and HumanCommunication and the PAH subtree. With a null
/// context the nodes can be built and checked but not ticked; with a job, task names are checked too.
void registerWorkcellNodes(bt::Factory& factory, EpisodeContext* context, const job::Job* job = nullptr);

/// The standard tree of a job: a Sequence of one RoleAllocator per group, each over one PAH per task.
std::string standardTreeXml(const job::Job& job);

}  // namespace workcell::episode
