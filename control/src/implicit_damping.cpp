#include "palpate/control/implicit_damping.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace palpate::control {
namespace {

/// Solves C c = d in place (C, k × k, is overwritten) by Gaussian elimination
/// with partial pivoting: Eigen's PartialPivLU reallocates whenever k changes.
void solve_in_place(Eigen::Ref<Eigen::MatrixXd> C, Eigen::Ref<Eigen::VectorXd> d) {
  const Eigen::Index k = C.rows();
  for (Eigen::Index j = 0; j < k; ++j) {
    Eigen::Index pivot = 0;
    C.col(j).tail(k - j).cwiseAbs().maxCoeff(&pivot);
    pivot += j;
    if (pivot != j) {
      C.row(j).swap(C.row(pivot));
      std::swap(d[j], d[pivot]);
    }
    if (C(j, j) == 0.0) throw std::runtime_error("ImplicitDamping: the projected system is singular");
    const Eigen::Index below = k - j - 1;
    C.col(j).tail(below) /= C(j, j);
    C.bottomRightCorner(below, below).noalias() -= C.col(j).tail(below) * C.row(j).tail(below);
    d.tail(below) -= d[j] * C.col(j).tail(below);
  }
  C.triangularView<Eigen::Upper>().solveInPlace(d);
}

}  // namespace

ImplicitDamping::ImplicitDamping(int m, int max_rows)
    : max_rows_(std::max(max_rows, 0)),
      no_rows_(0, m),
      K_(Eigen::MatrixXd::Zero(m, m)),
      K_llt_(m),
      K_inv_J_T_(Eigen::MatrixXd::Zero(m, std::max(max_rows_, 1))),
      W_(Eigen::MatrixXd::Zero(std::max(max_rows_, 1), m)),
      C_(Eigen::MatrixXd::Zero(std::max(max_rows_, 1), std::max(max_rows_, 1))),
      w_(Eigen::VectorXd::Zero(m)),
      c_(Eigen::VectorXd::Zero(std::max(max_rows_, 1))) {}

void ImplicitDamping::solve(const Eigen::Ref<const Eigen::MatrixXd>& M, const Eigen::Ref<const Eigen::MatrixXd>& B,
                            const Eigen::Ref<const Eigen::VectorXd>& rhs, double dt, Eigen::Ref<Eigen::VectorXd> tau) {
  solve_projected(M, B, no_rows_, no_rows_, rhs, dt, tau);
}

void ImplicitDamping::solve_projected(const Eigen::Ref<const Eigen::MatrixXd>& M,
                                      const Eigen::Ref<const Eigen::MatrixXd>& B,
                                      const Eigen::Ref<const Eigen::MatrixXd>& J,
                                      const Eigen::Ref<const Eigen::MatrixXd>& V,
                                      const Eigen::Ref<const Eigen::VectorXd>& projected_rhs, double dt,
                                      Eigen::Ref<Eigen::VectorXd> tau) {
  const Eigen::Index m = K_.rows(), k = J.rows();
  if (M.rows() != m || M.cols() != m || B.rows() != m || B.cols() != m || J.cols() != m || V.rows() != k ||
      V.cols() != m || k > max_rows_ || projected_rhs.size() != m || tau.size() != m)
    throw std::invalid_argument("ImplicitDamping::solve_projected: wrong sizes");
  // (I + dt P B M⁻¹) M = K − Jᵀ W with K = M + dt B (symmetric positive
  // definite) and W = dt V B (k × m): τ = M w with (K − Jᵀ W) w = P (x − B q̇),
  // and by the Woodbury identity
  //   w = w₀ + K⁻¹ Jᵀ (I − W K⁻¹ Jᵀ)⁻¹ W w₀,   w₀ = K⁻¹ P (x − B q̇),
  // one m × m Cholesky factor and a k × k solve, where the m × m system
  // itself took three m³ products and an LU factor.
  K_ = M;
  K_.noalias() += dt * B;
  K_llt_.compute(K_);
  if (K_llt_.info() != Eigen::Success)
    throw std::runtime_error("ImplicitDamping: M + dt B is not positive definite");
  w_ = projected_rhs;
  K_llt_.solveInPlace(w_);
  if (k > 0) {
    auto K_inv_J_T = K_inv_J_T_.leftCols(k);
    K_inv_J_T = J.transpose();
    K_llt_.solveInPlace(K_inv_J_T);
    auto W = W_.topRows(k);
    W.noalias() = dt * (V * B);
    auto C = C_.topLeftCorner(k, k);
    C.setIdentity();
    C.noalias() -= W * K_inv_J_T;
    auto c = c_.head(k);
    c.noalias() = W * w_;
    solve_in_place(C, c);
    w_.noalias() += K_inv_J_T * c;
  }
  tau.noalias() = M * w_;
}

}  // namespace palpate::control
