#pragma once
// The processes of an MPI job (mpirun -np N palpate sweep … --mpi), for a
// sweep shared among machines: MPI is started on construction and finalized
// on destruction, and only the few collective steps a sweep needs are here.

namespace palpate::experiment {

class MpiWorld {
 public:
  MpiWorld();
  ~MpiWorld();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  /// The sum of `value` over every process, on every process.
  [[nodiscard]] long sum(long value) const;
  /// Process 0's `value`, on every process.
  [[nodiscard]] bool first_process_value(bool value) const;
  /// Ends every process of the job with `exit_code`: for a failure of this
  /// process alone, which the others would wait for at their next collective step.
  [[noreturn]] void abort(int exit_code) const;

 private:
  int rank_ = 0;
  int size_ = 1;
};

/// Thrown by a process whose failure another process has already reported:
/// main() exits with `exit_code` and prints nothing.
struct ReportedByAnotherProcess {
  int exit_code = 1;
};

}  // namespace palpate::experiment
