#pragma once

// The person of the physics workcell: body and proxy, walk planner and skill runner.
#include "workcell/human/body.hpp"
#include "workcell/human/floor_map.hpp"
#include "workcell/human/skill_runner.hpp"
#include "workcell/human/walk_planner.hpp"

namespace workcell::sim {

// the scene builder still names these in sim; they live in workcell::human
using human::humanToMjcf;
using human::humanWeldsMjcf;
namespace human_contact_bits = human::human_contact_bits;

}  // namespace workcell::sim
