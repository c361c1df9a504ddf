#pragma once
// Velocity feedback integrated implicitly over one control period. A torque
// τ = x − B q̇ with damping matrix B, evaluated instead at the velocity it
// produces by the end of the step, q̇ + dt M⁻¹ τ, solves
//   (I + dt P B M⁻¹) τ = P (x − B q̇)
// (P = I, or the null-space projector N_Cᵀ when τ is to be projected; τ then
// stays in P's range). Explicit damping is unstable once dt·B/M nears 2,
// which the Allegro's phalanges and the arm's last joint reach at 1 kHz with
// gains of 0.01–1 N·m·s/rad (BULLET-NOTES).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

namespace palpate::control {

class ImplicitDamping {
 public:
  /// For m joints; the workspace is sized once.
  explicit ImplicitDamping(int m);

  /// τ for P = I. M_factor: the Cholesky factor of the joints' mass matrix
  /// (m × m); B: m × m; rhs = x − B q̇; dt > 0.
  void solve(const Eigen::LLT<Eigen::MatrixXd>& M_factor, const Eigen::Ref<const Eigen::MatrixXd>& B,
             const Eigen::Ref<const Eigen::VectorXd>& rhs, double dt, Eigen::Ref<Eigen::VectorXd> tau);

  /// τ for P = P_matrix (m × m); projected_rhs = P (x − B q̇).
  void solve_projected(const Eigen::LLT<Eigen::MatrixXd>& M_factor, const Eigen::Ref<const Eigen::MatrixXd>& P_matrix,
                       const Eigen::Ref<const Eigen::MatrixXd>& B, const Eigen::Ref<const Eigen::VectorXd>& projected_rhs,
                       double dt, Eigen::Ref<Eigen::VectorXd> tau);

 private:
  Eigen::MatrixXd M_inv_B_, S_;
  Eigen::PartialPivLU<Eigen::MatrixXd> S_lu_;
};

}  // namespace palpate::control
