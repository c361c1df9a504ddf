#include "palpate/control/contact_null_space.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace palpate::control {
namespace {

// A C string, so that a check that passes builds no std::string (update()
// and project() allocate nothing).
void require(bool condition, const char* what) {
  if (!condition) throw std::invalid_argument(std::string("ContactNullSpace: ") + what);
}

/// Relative to the largest pivot: what round-off leaves of a dependent row.
constexpr double kRelativePivotTolerance = 1e-12;

/// P A Pᵀ = L D Lᵀ for the symmetric positive semidefinite A (k × k, lower
/// triangle read), in place: L unit lower triangular below the diagonal, D
/// on it, P the row swaps i ↔ transpositions[i] in order of i. Diagonal
/// pivoting on the largest remaining |D|, as Eigen's LDLT, which reallocates
/// whenever k changes. temp: size ≥ k.
void ldlt_in_place(Eigen::Ref<Eigen::MatrixXd> A, std::vector<int>& transpositions, Eigen::Ref<Eigen::VectorXd> temp) {
  const Eigen::Index k = A.rows();
  for (Eigen::Index j = 0; j < k; ++j) {
    Eigen::Index biggest = 0;
    A.diagonal().tail(k - j).cwiseAbs().maxCoeff(&biggest);
    biggest += j;
    transpositions[j] = static_cast<int>(biggest);
    if (biggest != j) {  // swap j and biggest symmetrically, in the lower triangle
      A.row(j).head(j).swap(A.row(biggest).head(j));
      A.col(j).tail(k - biggest - 1).swap(A.col(biggest).tail(k - biggest - 1));
      std::swap(A(j, j), A(biggest, biggest));
      for (Eigen::Index i = j + 1; i < biggest; ++i) std::swap(A(i, j), A(biggest, i));
    }
    const Eigen::Index below = k - j - 1;
    if (j > 0) {
      temp.head(j) = A.diagonal().head(j).cwiseProduct(A.row(j).head(j).transpose());
      A(j, j) -= A.row(j).head(j).dot(temp.head(j));
      if (below > 0) A.col(j).tail(below).noalias() -= A.bottomLeftCorner(below, j) * temp.head(j);
    }
    // A zero pivot of a semidefinite A has a zero column below it.
    if (below > 0 && A(j, j) != 0.0) A.col(j).tail(below) /= A(j, j);
  }
}

}  // namespace

ContactNullSpace::ContactNullSpace(int m, int max_rows, double damping)
    : m_(m),
      max_rows_(max_rows),
      damping_(damping),
      M_llt_(m),
      J_C_(Eigen::MatrixXd::Zero(std::max(max_rows, 1), m)),
      M_inv_J_T_(Eigen::MatrixXd::Zero(m, std::max(max_rows, 1))),
      A_(Eigen::MatrixXd::Zero(std::max(max_rows, 1), std::max(max_rows, 1))),
      transpositions_(std::max(max_rows, 1), 0),
      ldlt_temp_(std::max(max_rows, 1)),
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

  auto A = A_.topLeftCorner(k_, k_);
  A.noalias() = J_C * M_inv_J_T;
  const double mean_diagonal = A.trace() / k_;
  A.diagonal().array() += damping_ * mean_diagonal;
  ldlt_in_place(A, transpositions_, ldlt_temp_);

  // Pivots (D of the factor) at or below this are treated as zero; they
  // scale with A's diagonal.
  const auto D = A.diagonal();
  const double pivot_tolerance = kRelativePivotTolerance * std::max(mean_diagonal, D.cwiseAbs().maxCoeff());
  for (Eigen::Index i = 0; i < k_; ++i)
    if (std::abs(D[i]) > pivot_tolerance) ++rank_;

  // Λ (J_C M⁻¹) = Pᵀ L⁻ᵀ D⁺ L⁻¹ P (M⁻¹ J_Cᵀ)ᵀ.
  auto X = lambda_J_M_inv_.topRows(k_);
  X = M_inv_J_T.transpose();
  for (int i = 0; i < k_; ++i)
    if (transpositions_[i] != i) X.row(i).swap(X.row(transpositions_[i]));
  A.triangularView<Eigen::UnitLower>().solveInPlace(X);
  for (Eigen::Index i = 0; i < k_; ++i) {
    if (std::abs(D[i]) > pivot_tolerance) {
      X.row(i) /= D[i];
    } else {
      X.row(i).setZero();
    }
  }
  A.transpose().triangularView<Eigen::UnitUpper>().solveInPlace(X);
  for (int i = k_ - 1; i >= 0; --i)
    if (transpositions_[i] != i) X.row(i).swap(X.row(transpositions_[i]));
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
