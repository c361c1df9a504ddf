#pragma once
// Measuring an OctoMap tree inside a box, and quiet .bt I/O; private to
// reconstruct/ (shared by the recorder and the reader of .bt files).

#include <octomap/OcTree.h>

#include <iostream>
#include <sstream>

#include "palpate/reconstruct/occupancy.hpp"

namespace palpate::reconstruct {

/// Sums the parts of the tree's leaves (pruned ones are larger cubes) that lie
/// inside `box`, by state; occupied_bounds covers every occupied leaf, in the
/// box or not.
[[nodiscard]] OccupancyVolumes measure_tree(const octomap::OcTree& tree, const Eigen::AlignedBox3d& box);

/// OctoMap's binary reader reports errors on std::cerr; palpate reports to its
/// caller instead (one line), so std::cerr is muted meanwhile.
class MutedStdErr {
 public:
  MutedStdErr() : saved_(std::cerr.rdbuf(sink_.rdbuf())) {}
  ~MutedStdErr() { std::cerr.rdbuf(saved_); }
  MutedStdErr(const MutedStdErr&) = delete;
  MutedStdErr& operator=(const MutedStdErr&) = delete;

 private:
  std::ostringstream sink_;
  std::streambuf* saved_;
};

}  // namespace palpate::reconstruct
