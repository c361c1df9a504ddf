#pragma once
// taxels.json: the taxel layout of a run's skin (sim::TactileSkin::taxels()),
// so that a cloud's `taxel` field can be traced to where the taxel sits on
// its link.

#include <filesystem>
#include <span>

#include "palpate/sim/robot_model.hpp"
#include "palpate/sim/tactile_skin.hpp"

namespace palpate::experiment {

/// Writes `file` atomically: `pitch_m`, `faces` (palm or all),
/// `compression_m`, `min_move_m` (the sensor's taxel settings) and `taxels`,
/// in index order (TactileSample::taxel), each `{link, link_name, p_link,
/// n_link}`: the model link index and name, the taxel's centre on the link's
/// surface (link frame, m) and its outward unit normal (link frame).
void write_taxel_layout(const std::filesystem::path& file, const sim::RobotModel& robot,
                        const sim::SensorModel& sensor, std::span<const sim::Taxel> taxels);

}  // namespace palpate::experiment
