#include "palpate/experiment/taxel_layout_file.hpp"

#include <nlohmann/json.hpp>
#include <string>

#include "palpate/core/atomic_file.hpp"

namespace palpate::experiment {

void write_taxel_layout(const std::filesystem::path& file, const sim::RobotModel& robot,
                        const sim::SensorModel& sensor, std::span<const sim::Taxel> taxels) {
  nlohmann::json list = nlohmann::json::array();
  for (const sim::Taxel& taxel : taxels)
    list.push_back({{"link", taxel.link},
                    {"link_name", robot.links[static_cast<std::size_t>(taxel.link)].name},
                    {"p_link", {taxel.p_link.x(), taxel.p_link.y(), taxel.p_link.z()}},
                    {"n_link", {taxel.n_link.x(), taxel.n_link.y(), taxel.n_link.z()}}});
  const nlohmann::json root = {{"pitch_m", sensor.taxel_pitch_m},
                               {"faces", std::string(sim::taxel_faces_name(sensor.taxel_faces))},
                               {"compression_m", sensor.taxel_compression_m},
                               {"min_move_m", sensor.taxel_min_move_m},
                               {"taxels", list}};
  core::write_file_atomically(file, [&](std::ostream& out) { out << root.dump(1) << '\n'; });
}

}  // namespace palpate::experiment
