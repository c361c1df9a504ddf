#include "palpate/core/tactile_cloud_recorder.hpp"

#include "palpate/core/cloud_io.hpp"

namespace palpate::core {

TactileCloudRecorder::TactileCloudRecorder(std::vector<std::filesystem::path> outputs) : outputs_(std::move(outputs)) {}

void TactileCloudRecorder::record(const StepRecord& step) {
  if (step.taxel_skin) {
    cloud_.samples.insert(cloud_.samples.end(), step.taxel_samples.begin(), step.taxel_samples.end());
    return;
  }
  for (const Contact& contact : step.contacts)
    cloud_.samples.push_back(TactileSample{contact.position, contact.normal, contact.force_N, step.t_s, contact.link});
}

void TactileCloudRecorder::finish() {
  for (const std::filesystem::path& output : outputs_) write_cloud(cloud_, output);
}

void TactileCloudRecorder::reserve(std::size_t samples) { cloud_.samples.reserve(samples); }

void TactileCloudRecorder::begin(long long steps) {
  if (steps > 0) reserve(cloud_.samples.size() + static_cast<std::size_t>(steps));
}

}  // namespace palpate::core
