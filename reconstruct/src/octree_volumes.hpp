#pragma once
// Measuring an OctoMap tree inside a box, and quiet .bt I/O; private to
// reconstruct/ (shared by the recorder and the reader of .bt files).

#include <fcntl.h>
#include <octomap/OcTree.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include <iostream>
#include <sstream>

#include "palpate/reconstruct/occupancy.hpp"

namespace palpate::reconstruct {

/// Sums the parts of the tree's leaves (pruned ones are larger cubes) that lie
/// inside `box`, by state; occupied_bounds covers every occupied leaf, in the
/// box or not.
[[nodiscard]] OccupancyVolumes measure_tree(const octomap::OcTree& tree, const Eigen::AlignedBox3d& box);

/// Reads an OctoMap binary file (.bt, or a run directory holding
/// occupancy.bt). Throws core::InputError naming the file when it is missing,
/// not an OctoMap binary file, truncated or corrupt.
[[nodiscard]] std::unique_ptr<octomap::OcTree> read_occupancy_file(const std::filesystem::path& map_path);

/// OctoMap's binary reader reports errors on std::cerr and, through its
/// OCTOMAP_ERROR macro, with fprintf on stderr; palpate reports to its caller
/// instead (one line), so both are muted meanwhile: std::cerr's buffer, and
/// file descriptor 2 pointed at /dev/null.
class MutedStdErr {
 public:
  MutedStdErr() : saved_(std::cerr.rdbuf(sink_.rdbuf())) {
    std::fflush(stderr);
    saved_fd_ = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
      ::dup2(null, STDERR_FILENO);
      ::close(null);
    }
  }
  ~MutedStdErr() {
    std::fflush(stderr);
    if (saved_fd_ >= 0) {
      ::dup2(saved_fd_, STDERR_FILENO);
      ::close(saved_fd_);
    }
    std::cerr.rdbuf(saved_);
  }
  MutedStdErr(const MutedStdErr&) = delete;
  MutedStdErr& operator=(const MutedStdErr&) = delete;

 private:
  std::ostringstream sink_;
  std::streambuf* saved_;
  int saved_fd_ = -1;
};

}  // namespace palpate::reconstruct
