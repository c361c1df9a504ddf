#include "palpate/control/contact_null_space.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace palpate::control {
namespace {

// A C string, so that a check that passes builds no std::string (update()
// and project() allocate nothing).
void require(bool condition, const char* what) {
  if (!condition) throw std::invalid_argument(std::string("ContactNullSpace: ") + what);
}

/// Relative to the largest pivot: what round-off leaves of a dependent row.
constexpr double kRelativePivotTolerance = 1e-12;

}  // namespace

ContactNullSpace::ContactNullSpace(int m, int max_rows, double damping)
    : m_(m),
      max_rows_(max_rows),
      damping_(damping),
      M_llt_(m),
      J_C_(Eigen::MatrixXd::Zero(std::max(max_rows, 1), m)),
      M_inv_J_T_(Eigen::MatrixXd::Zero(m, std::max(max_rows, 1))),
      A_padded_(Eigen::MatrixXd::Identity(std::max(max_rows, 1), std::max(max_rows, 1))),
      A_ldlt_(std::max(max_rows, 1)),
      lambda_J_M_inv_(Eigen::MatrixXd::Zero(std::max(max_rows, 1), m)),
      row_values_(std::max(max_rows, 1)) {
  require(m > 0, "m must be positive");
  require(max_rows >= 0, "max_rows must not be negative");
  require(damping >= 0.0, "damping must not be negative");
}

void ContactNullSpace::update(const Eigen::Ref<const Eigen::MatrixXd>& M,
                              const Eigen::Ref<const Eigen::MatrixXd>& J_C) {
  require(M.rows() == m_ && M.cols() == m_, "M must be m x m");
  require(J_C.cols() == m_ && J_C.rows() <= max_rows_, "J_C must be k x m with k <= max_rows");
  M_llt_.compute(M);
  if (M_llt_.info() != Eigen::Success) throw std::invalid_argument("ContactNullSpace: M is not positive definite");
  k_ = static_cast<int>(J_C.rows());
  rank_ = 0;
  if (k_ == 0) return;

  J_C_.topRows(k_) = J_C;
  auto M_inv_J_T = M_inv_J_T_.leftCols(k_);
  M_inv_J_T = J_C.transpose();
  M_llt_.solveInPlace(M_inv_J_T);

  A_padded_.setIdentity();
  auto A = A_padded_.topLeftCorner(k_, k_);
  A.noalias() = J_C * M_inv_J_T;
  const double mean_diagonal = A.trace() / k_;
  A.diagonal().array() += damping_ * mean_diagonal;
  A_ldlt_.compute(A_padded_);

  // Pivots of the padding are 1; those of A scale with its diagonal.
  const auto D = A_ldlt_.vectorD();
  pivot_tolerance_ = kRelativePivotTolerance * std::max(mean_diagonal, D.cwiseAbs().maxCoeff());
  for (Eigen::Index i = 0; i < D.size(); ++i)
    if (std::abs(D[i]) > pivot_tolerance_) ++rank_;
  rank_ -= max_rows_ - k_;

  // Λ (J_C M⁻¹) = Pᵀ L⁻ᵀ D⁺ L⁻¹ P (M⁻¹ J_Cᵀ)ᵀ on the padded system: the padding
  // rows of the right-hand side are zero and stay zero.
  auto X = lambda_J_M_inv_.topRows(max_rows_);
  X.setZero();
  X.topRows(k_) = M_inv_J_T.transpose();
  X = A_ldlt_.transpositionsP() * X;
  A_ldlt_.matrixL().solveInPlace(X);
  for (Eigen::Index i = 0; i < D.size(); ++i) {
    if (std::abs(D[i]) > pivot_tolerance_) {
      X.row(i) /= D[i];
    } else {
      X.row(i).setZero();
    }
  }
  A_ldlt_.matrixU().solveInPlace(X);
  X = A_ldlt_.transpositionsP().transpose() * X;
}

void ContactNullSpace::project(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> out) const {
  require(x.size() == m_ && out.size() == m_, "x and out must have size m");
  out = x;
  if (k_ == 0) return;
  auto lambda_y = row_values_.head(k_);
  lambda_y.noalias() = lambda_J_M_inv_.topRows(k_) * x;
  out.noalias() -= J_C_.topRows(k_).transpose() * lambda_y;
}

void ContactNullSpace::projector_transpose(Eigen::Ref<Eigen::MatrixXd> N_T) const {
  require(N_T.rows() == m_ && N_T.cols() == m_, "N_T must be m x m");
  N_T.setIdentity();
  if (k_ > 0) N_T.noalias() -= J_C_.topRows(k_).transpose() * lambda_J_M_inv_.topRows(k_);
}

}  // namespace palpate::control
