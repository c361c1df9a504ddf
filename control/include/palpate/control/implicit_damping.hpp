#pragma once
// Velocity feedback integrated implicitly over one control period. A torque
// τ = x − B q̇ with damping matrix B, evaluated instead at the velocity it
// produces by the end of the step, q̇ + dt M⁻¹ τ, solves
//   (I + dt P B M⁻¹) τ = P (x − B q̇)
// (P = I, or the null-space projector N_Cᵀ when τ is to be projected; τ then
// stays in P's range). Explicit damping is unstable once dt·B/M nears 2,
// which the Allegro's phalanges and the arm's last joint reach at 1 kHz with
// gains of 0.01–1 N·m·s/rad.

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace palpate::control {

class ImplicitDamping {
 public:
  /// For m joints and projectors of rank up to max_rows (ImplicitDamping::solve_projected);
  /// the workspace is sized once.
  explicit ImplicitDamping(int m, int max_rows = 0);

  /// τ for P = I: solve_projected without rows.
  void solve(const Eigen::Ref<const Eigen::MatrixXd>& M, const Eigen::Ref<const Eigen::MatrixXd>& B,
             const Eigen::Ref<const Eigen::VectorXd>& rhs, double dt, Eigen::Ref<Eigen::VectorXd> tau);

  /// τ for the low-rank P = I − Jᵀ V: J and V are k × m with k ≤ max_rows
  /// (the projector N_Cᵀ = I − J_Cᵀ Λ J_C M⁻¹ has J = J_C, V = Λ J_C M⁻¹;
  /// ContactNullSpace::lambda_J_M_inv). M: the joints' mass matrix (m × m);
  /// B: m × m, symmetric positive semidefinite; projected_rhs = P (x − B q̇); dt > 0.
  /// Throws std::runtime_error when M + dt B is not positive definite or the
  /// system is singular.
  void solve_projected(const Eigen::Ref<const Eigen::MatrixXd>& M, const Eigen::Ref<const Eigen::MatrixXd>& B,
                       const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::MatrixXd>& V,
                       const Eigen::Ref<const Eigen::VectorXd>& projected_rhs, double dt,
                       Eigen::Ref<Eigen::VectorXd> tau);

 private:
  int max_rows_;
  /// J and V of P = I (0 × m).
  Eigen::MatrixXd no_rows_;
  // solve_projected: K = M + dt B and its factor; K⁻¹ Jᵀ (m × max_rows),
  // dt V B (max_rows × m), the k × k correction, and vectors.
  Eigen::MatrixXd K_;
  Eigen::LLT<Eigen::MatrixXd> K_llt_;
  Eigen::MatrixXd K_inv_J_T_, W_, C_;
  Eigen::VectorXd w_, c_;
};

}  // namespace palpate::control
