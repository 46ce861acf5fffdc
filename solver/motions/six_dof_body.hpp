#pragma once
// One body's motion: each of its six degrees of freedom fixed, prescribed or predicted (any
// mixture), with the rigid-body equations (Eq. 39) solved for the predicted ones.
//
// With d(eta)/dt = J nu (Eqs. 36-37) the equations of motion in the generalized coordinates eta
// are, multiplying Eq. (39) by J^-T (virtual power: tau . nu = (J^-T tau) . d(eta)/dt),
//   A d2(eta)/dt2 = b + Q_c,   A = J^-T M_RB J^-1,
//   b = J^-T [tau - C_RB(nu) nu - M_RB d(J^-1)/dt d(eta)/dt] + Q_springs,
// where Q_c, the generalized force of the rig that holds the fixed and prescribed degrees of
// freedom, acts only on those. So the predicted set F follows from
//   A_FF eta''_F = b_F - A_FK eta''_K,
// with eta''_K the known accelerations of the held set K. tau holds the fluid loads (earth frame,
// turned into the ship frame by J1^-1: Eqs. 42-43), the propeller loads and the weight.
// Springs and dampers act on one generalized coordinate each: Q_i = -k (eta_i - rest) - c eta_i'.
//
// In the solver's nonlinear loop (Figure 4): predict() once per step, correct(loads) once per
// nonlinear iteration with that iteration's loads, accept() when the step is done.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "shared/rigid_transform.hpp"
#include "solver/motions/predictor_corrector.hpp"
#include "solver/motions/prescribed_motion.hpp"
#include "solver/motions/rigid_body.hpp"

namespace towtank::motions {

enum class DofMode { Fixed, Prescribed, Predicted };

struct DofSpec {
  DofMode mode = DofMode::Fixed;
  std::shared_ptr<const PrescribedMotion> motion;  // Prescribed only
};

struct LinearSpring {
  int dof = 0;
  double stiffness = 0;
  double damping = 0;
  double rest = 0;
};

class SixDofBody {
 public:
  SixDofBody(std::string name, RigidBodyProperties body, std::array<DofSpec, 6> dofs, MotionState initial,
             CoefficientSet integrator, double gravity, std::vector<LinearSpring> springs = {});

  const std::string& name() const { return name_; }
  const RigidBodyProperties& body() const { return body_; }
  const MotionState& state() const { return current_; }
  CoefficientSet integrator() const { return set_; }

  // d2(eta)/dt2 at `s` under `loads`: known for held degrees of freedom, from the equations of
  // motion for predicted ones.
  Vector6d acceleration(const MotionState& s, const BodyLoads& loads) const;

  void predict(double dt);                  // Eq. (44); prescribed and fixed degrees of freedom exact
  double correct(const BodyLoads& loads);   // Eq. (45); returns the largest change of eta it made
  void accept();                            // the step is done: it joins the history

  // Where the body is: ship-frame points to earth frame (x_e = J1 (x_s - x_rot) + x_rot + eta1),
  // eta1 the displacement of the centre of rotation from where it starts.
  RigidTransform placement() const;
  // Where the body is at time t when none of its degrees of freedom is predicted (a prescribed
  // motion: each fixed or a function of time), without stepping; std::logic_error otherwise.
  RigidTransform held_placement(double t) const;
  bool all_held() const;
  Vector6d ship_velocity() const;

  // Restart: the state and history as numbers, and back; a restored body continues bit for bit.
  std::vector<double> checkpoint() const;
  void restore(const std::vector<double>& record);

 private:
  MotionState held(double t, const MotionState& guess) const;  // fixed and prescribed values at t
  std::string name_;
  RigidBodyProperties body_;
  std::array<DofSpec, 6> dofs_;
  CoefficientSet set_;
  double gravity_;
  std::vector<LinearSpring> springs_;
  Vector6d eta_start_;
  MotionHistory history_;  // accepted levels, most recent first (at most 3)
  MotionState current_;    // the level being computed (after predict) or the last accepted one
  double dt_ = 0;
};

// Integrates a body with loads from a function of its state, iterating the corrector until
// the change of eta is below `tolerance` (at most `max_iterations` per step).
template <typename LoadsOfState>
void integrate(SixDofBody& body, double dt, int steps, LoadsOfState loads, double tolerance = 1e-13, int max_iterations = 50) {
  for (int n = 0; n < steps; ++n) {
    body.predict(dt);
    for (int it = 0; it < max_iterations; ++it)
      if (body.correct(loads(body.state())) < tolerance) break;
    body.accept();
  }
}

}  // namespace towtank::motions
