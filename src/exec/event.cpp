#include "workcell/exec/event.hpp"

#include <string_view>

#include "workcell/overloaded.hpp"

namespace workcell::exec {

std::string_view typeName(const Event& event) {
  return std::visit(
      Overloaded{
          [](const EpisodeStarted&) -> std::string_view { return "episode_start"; },
          [](const EpisodeEnded&) -> std::string_view { return "episode_end"; },
          [](const TaskStarted&) -> std::string_view { return "start"; },
          [](const TaskFinished&) -> std::string_view { return "finish"; },
          [](const TaskFailed&) -> std::string_view { return "fail"; },
          [](const Message&) -> std::string_view { return "message"; },
          [](const GroupStarted&) -> std::string_view { return "group_start"; },
          [](const GroupEnded&) -> std::string_view { return "group_end"; },
          [](const AllocatorFailed&) -> std::string_view { return "allocator_fail"; },
          [](const Allocated&) -> std::string_view { return "allocate"; },
          [](const MujocoWarning&) -> std::string_view { return "mujoco_warning"; },
          [](const SpeedChanged& e) -> std::string_view {
            switch (e.kind) {
              case SpeedChanged::Kind::kStop: return "stop";
              case SpeedChanged::Kind::kResume: return "resume";
              case SpeedChanged::Kind::kSlowdown: break;
            }
            return "slowdown";
          },
          [](const ZoneChanged& e) -> std::string_view {
            switch (e.kind) {
              case ZoneChanged::Kind::kEnter: return "enter_zone";
              case ZoneChanged::Kind::kLeave: return "leave_zone";
              case ZoneChanged::Kind::kWait: break;
            }
            return "wait_zone";
          },
          [](const SteppedBack&) -> std::string_view { return "step_back"; },
      },
      event.what);
}

}  // namespace workcell::exec
