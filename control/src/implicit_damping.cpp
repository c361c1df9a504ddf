#include "palpate/control/implicit_damping.hpp"

#include <stdexcept>

namespace palpate::control {

ImplicitDamping::ImplicitDamping(int m)
    : M_inv_B_(Eigen::MatrixXd::Zero(m, m)), S_(Eigen::MatrixXd::Zero(m, m)), S_lu_(m) {}

void ImplicitDamping::solve(const Eigen::LLT<Eigen::MatrixXd>& M_factor, const Eigen::Ref<const Eigen::MatrixXd>& B,
                            const Eigen::Ref<const Eigen::VectorXd>& rhs, double dt, Eigen::Ref<Eigen::VectorXd> tau) {
  // B M⁻¹ = (M⁻¹ B)ᵀ, as B and M are symmetric.
  M_inv_B_ = B;
  M_factor.solveInPlace(M_inv_B_);
  S_.setIdentity();
  S_.noalias() += dt * M_inv_B_.transpose();
  S_lu_.compute(S_);
  tau = S_lu_.solve(rhs);
}

void ImplicitDamping::solve_projected(const Eigen::LLT<Eigen::MatrixXd>& M_factor,
                                      const Eigen::Ref<const Eigen::MatrixXd>& P_matrix,
                                      const Eigen::Ref<const Eigen::MatrixXd>& B,
                                      const Eigen::Ref<const Eigen::VectorXd>& projected_rhs, double dt,
                                      Eigen::Ref<Eigen::VectorXd> tau) {
  M_inv_B_ = B;
  M_factor.solveInPlace(M_inv_B_);
  S_.setIdentity();
  S_.noalias() += dt * (P_matrix * M_inv_B_.transpose());
  S_lu_.compute(S_);
  tau = S_lu_.solve(projected_rhs);
}

}  // namespace palpate::control
