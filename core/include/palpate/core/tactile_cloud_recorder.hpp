#pragma once
// A StepRecorder that keeps every sensed contact as a TactileSample (or, with
// a taxel skin, every taxel sample of the step) and, at finish(), writes the
// cloud to the files it was given (write_cloud: .pcd/.ply).

#include <filesystem>
#include <vector>

#include "palpate/core/step_recorder.hpp"
#include "palpate/core/tactile_cloud.hpp"

namespace palpate::core {

class TactileCloudRecorder final : public StepRecorder {
 public:
  /// `outputs`: files written at finish(), each atomically; may be empty
  /// (then the cloud is only kept in memory).
  explicit TactileCloudRecorder(std::vector<std::filesystem::path> outputs = {});

  /// Reserves a sample per step to come (contacts per step are not known
  /// ahead; beyond that the samples grow geometrically).
  void begin(long long steps) override;
  /// Appends one sample per contact (t_s from the step), or the step's taxel
  /// samples when StepRecord::taxel_skin is set. Allocation is amortized:
  /// reserve() for a run of known length.
  void record(const StepRecord& step) override;
  void finish() override;

  /// Reserves room for `samples` samples.
  void reserve(std::size_t samples);
  /// Everything recorded so far.
  [[nodiscard]] const TactileCloud& cloud() const { return cloud_; }

 private:
  std::vector<std::filesystem::path> outputs_;
  TactileCloud cloud_;
};

}  // namespace palpate::core
