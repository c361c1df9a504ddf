#pragma once
// The dynamically consistent null space of a set of contact rows (docs/ARCHITECTURE.md,
// Control): with the stacked rows J_C (k × m) and the mass matrix M (m × m),
//   N_Cᵀ = I − J_Cᵀ Λ J_C M⁻¹,   Λ = (J_C M⁻¹ J_Cᵀ + ε I)⁺,
// so that a torque projected by N_Cᵀ gives no acceleration along the rows:
// J_C M⁻¹ N_Cᵀ x = 0. Λ is a pseudo-inverse (pivots below a relative
// tolerance are dropped), so rows that are dependent — more rows than the
// joints they act on, as with tangential rows — still project exactly; ε
// (default 0) damps the inverse for those who want it.
//
// m is the number of joints the projection acts on: all of the robot's, or a
// contiguous block of them (the hand's, with the arm held by its own
// position controller). Workspaces are sized at construction for up to
// max_rows rows: update() and project() allocate nothing.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <vector>

namespace palpate::control {

class ContactNullSpace {
 public:
  /// m joints, at most max_rows rows; m > 0, max_rows ≥ 0. damping = ε ≥ 0,
  /// relative to the mean diagonal of J_C M⁻¹ J_Cᵀ.
  ContactNullSpace(int m, int max_rows, double damping = 0.0);

  /// Factors M (m × m, symmetric positive definite) and takes the rows J_C
  /// (k × m, k ≤ max_rows; k = 0 gives N_Cᵀ = I). Throws std::invalid_argument
  /// on wrong sizes or a mass matrix that is not positive definite.
  void update(const Eigen::Ref<const Eigen::MatrixXd>& M, const Eigen::Ref<const Eigen::MatrixXd>& J_C);

  /// out = N_Cᵀ x (size m each; out may not alias x).
  void project(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> out) const;

  /// N_Cᵀ as a matrix (m × m).
  void projector_transpose(Eigen::Ref<Eigen::MatrixXd> N_T) const;

  /// Λ J_C M⁻¹ (rows() × m) from the last update: N_Cᵀ = I − J_Cᵀ (Λ J_C M⁻¹).
  [[nodiscard]] Eigen::Block<const Eigen::MatrixXd> lambda_J_M_inv() const { return lambda_J_M_inv_.topRows(k_); }

  [[nodiscard]] int m() const { return m_; }
  [[nodiscard]] int rows() const { return k_; }
  /// The number of independent rows found in the last update (≤ rows()).
  [[nodiscard]] int rank() const { return rank_; }

 private:
  int m_;
  int max_rows_;
  double damping_;
  int k_ = 0;
  int rank_ = 0;
  Eigen::LLT<Eigen::MatrixXd> M_llt_;
  /// J_C, max_rows × m (the first k rows used).
  Eigen::MatrixXd J_C_;
  /// M⁻¹ J_Cᵀ, m × max_rows (the first k columns used).
  Eigen::MatrixXd M_inv_J_T_;
  /// J_C M⁻¹ J_Cᵀ + ε I in its top-left k × k block, then its LDLᵀ factor
  /// (with the row swaps in transpositions_, and scratch).
  Eigen::MatrixXd A_;
  std::vector<int> transpositions_;
  Eigen::VectorXd ldlt_temp_;
  /// Λ J_C M⁻¹, max_rows × m (the first k rows used).
  Eigen::MatrixXd lambda_J_M_inv_;
  mutable Eigen::VectorXd row_values_;
};

}  // namespace palpate::control
