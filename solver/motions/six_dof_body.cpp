#include "solver/motions/six_dof_body.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "shared/error.hpp"
#include "shared/euler_angles.hpp"
#include "solver/motions/kinematics.hpp"

namespace towtank::motions {

SixDofBody::SixDofBody(std::string name, RigidBodyProperties body, std::array<DofSpec, 6> dofs, MotionState initial,
                       CoefficientSet integrator, double gravity, std::vector<LinearSpring> springs)
    : name_(std::move(name)), body_(body), dofs_(std::move(dofs)), set_(integrator), gravity_(gravity),
      springs_(std::move(springs)), eta_start_(initial.eta) {
  check_rigid_body(body_, name_);
  for (int d = 0; d < 6; ++d)
    if (dofs_[d].mode == DofMode::Prescribed && !dofs_[d].motion)
      throw InputError("body '" + name_ + "': " + kDofNames[d] + " is prescribed but has no motion");
  for (const LinearSpring& s : springs_)
    if (s.dof < 0 || s.dof > 5) throw InputError("body '" + name_ + "': a spring acts on degree of freedom " + std::to_string(s.dof));
  current_ = held(initial.time, initial);
  current_.eta_ddot = acceleration(current_, {});
  history_.push_front(current_);
}

MotionState SixDofBody::held(double t, const MotionState& guess) const {
  MotionState s = guess;
  s.time = t;
  for (int d = 0; d < 6; ++d) {
    if (dofs_[d].mode == DofMode::Fixed) {
      s.eta[d] = eta_start_[d];
      s.eta_dot[d] = s.eta_ddot[d] = 0;
    } else if (dofs_[d].mode == DofMode::Prescribed) {
      s.eta[d] = dofs_[d].motion->value(t);
      s.eta_dot[d] = dofs_[d].motion->rate(t);
      s.eta_ddot[d] = dofs_[d].motion->acceleration(t);
    }
  }
  return s;
}

Vector6d SixDofBody::acceleration(const MotionState& s, const BodyLoads& loads) const {
  const Matrix6d jinv = j_inverse(s.eta);
  const Vector6d nu = jinv * s.eta_dot;
  const Matrix6d m = body_.mass_matrix();
  const Eigen::Matrix3d j1t = jinv.topLeftCorner<3, 3>();
  Vector6d tau = body_.weight(s.eta, gravity_);
  tau.head<3>() += j1t * loads.force_earth + loads.force_ship;
  tau.tail<3>() += j1t * loads.moment_earth + loads.moment_ship;
  const Matrix6d a = jinv.transpose() * m * jinv;
  Vector6d b = jinv.transpose() * (tau - body_.coriolis(nu) - m * (j_inverse_rate(s.eta, s.eta_dot) * s.eta_dot));
  for (const LinearSpring& k : springs_) b[k.dof] += -k.stiffness * (s.eta[k.dof] - k.rest) - k.damping * s.eta_dot[k.dof];

  std::vector<int> free;
  Vector6d acc = Vector6d::Zero();
  for (int d = 0; d < 6; ++d) {
    if (dofs_[d].mode == DofMode::Predicted) free.push_back(d);
    else acc[d] = dofs_[d].mode == DofMode::Prescribed ? dofs_[d].motion->acceleration(s.time) : 0.0;
  }
  if (free.empty()) return acc;
  const int nf = static_cast<int>(free.size());
  Eigen::MatrixXd aff(nf, nf);
  Eigen::VectorXd rhs(nf);
  for (int r = 0; r < nf; ++r) {
    rhs[r] = b[free[r]];
    for (int d = 0; d < 6; ++d)
      if (dofs_[d].mode != DofMode::Predicted) rhs[r] -= a(free[r], d) * acc[d];
    for (int c = 0; c < nf; ++c) aff(r, c) = a(free[r], free[c]);
  }
  const Eigen::VectorXd x = aff.ldlt().solve(rhs);
  for (int r = 0; r < nf; ++r) acc[free[r]] = x[r];
  return acc;
}

void SixDofBody::predict(double dt) {
  if (!(dt > 0)) throw std::invalid_argument("SixDofBody::predict: time step must be positive");
  dt_ = dt;
  current_ = held(history_[0].time + dt, motions::predict(set_, history_, dt));
}

double SixDofBody::correct(const BodyLoads& loads) {
  if (dt_ <= 0) throw std::logic_error("SixDofBody::correct before predict");
  const Vector6d acc = acceleration(current_, loads);
  const MotionState next = held(current_.time, motions::correct(set_, history_, dt_, acc));
  const double change = (next.eta - current_.eta).cwiseAbs().maxCoeff();
  current_ = next;
  return change;
}

void SixDofBody::accept() {
  history_.push_front(current_);
  if (history_.size() > 3) history_.pop_back();
  dt_ = 0;
}

RigidTransform SixDofBody::placement() const {
  const Vector6d& e = current_.eta;
  return body_placement((e.head<3>() - eta_start_.head<3>()).eval(), EulerAngles{e[3], e[4], e[5]}, body_.centre_of_rotation);
}

bool SixDofBody::all_held() const {
  return std::none_of(dofs_.begin(), dofs_.end(), [](const DofSpec& d) { return d.mode == DofMode::Predicted; });
}

RigidTransform SixDofBody::held_placement(double t) const {
  if (!all_held()) throw std::logic_error("SixDofBody::held_placement: body '" + name_ + "' has predicted degrees of freedom");
  const Vector6d e = held(t, current_).eta;
  return body_placement((e.head<3>() - eta_start_.head<3>()).eval(), EulerAngles{e[3], e[4], e[5]}, body_.centre_of_rotation);
}

Vector6d SixDofBody::ship_velocity() const { return j_inverse(current_.eta) * current_.eta_dot; }

namespace {
constexpr double kCheckpointVersion = 1;
void put(std::vector<double>& r, const MotionState& s) {
  r.push_back(s.time);
  for (const Vector6d* v : {&s.eta, &s.eta_dot, &s.eta_ddot}) r.insert(r.end(), v->data(), v->data() + 6);
}
MotionState take(const std::vector<double>& r, std::size_t& at) {
  MotionState s;
  s.time = r.at(at++);
  for (Vector6d* v : {&s.eta, &s.eta_dot, &s.eta_ddot})
    for (int d = 0; d < 6; ++d) (*v)[d] = r.at(at++);
  return s;
}
}  // namespace

std::vector<double> SixDofBody::checkpoint() const {
  std::vector<double> r = {kCheckpointVersion, static_cast<double>(set_), static_cast<double>(history_.size())};
  r.insert(r.end(), eta_start_.data(), eta_start_.data() + 6);
  for (const MotionState& s : history_) put(r, s);
  return r;
}

void SixDofBody::restore(const std::vector<double>& r) {
  if (r.size() < 9 || r[0] != kCheckpointVersion || r[1] != static_cast<double>(set_))
    throw InputError("body '" + name_ + "': the motion checkpoint does not belong to this body's integrator (" +
                     to_string(set_) + ", record version " + std::to_string(kCheckpointVersion) + ")");
  const auto levels = static_cast<std::size_t>(r[2]);
  if (levels < 1 || levels > 3 || r.size() != 9 + levels * 19)
    throw InputError("body '" + name_ + "': the motion checkpoint is damaged (" + std::to_string(r.size()) + " numbers)");
  for (int d = 0; d < 6; ++d) eta_start_[d] = r[3 + d];
  std::size_t at = 9;
  history_.clear();
  for (std::size_t l = 0; l < levels; ++l) history_.push_back(take(r, at));
  current_ = history_[0];
  dt_ = 0;
}

}  // namespace towtank::motions
