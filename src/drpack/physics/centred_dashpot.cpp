#include "drpack/physics/centred_dashpot.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace drpack {

namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

struct Accelerations {
  Vec3 linear, angular;
};

Eigen::Matrix3d skew(const Vec3& n) {
  Eigen::Matrix3d s;
  s << 0.0, -n.z, n.y, n.z, 0.0, -n.x, -n.y, n.x, 0.0;
  return s;  // s w = n x w
}

// The contact point moves at u = v - arm (n x w), and the dashpot's force is -D u with
// D = eta_n n n^T + eta_s (I - n n^T); its torque is arm n x F. So C = J^T D J with J = [I, -arm N]
// (N w = n x w), which D N = N D = eta_s N makes [[D, -arm eta_s N], [arm eta_s N, arm^2 eta_s (I - n n^T)]].
void add_contact(Matrix6& c, const WallDashpot& k) {
  const Eigen::Vector3d n(k.normal.x, k.normal.y, k.normal.z);
  const Eigen::Matrix3d nn = n * n.transpose();
  const Eigen::Matrix3d tangential = Eigen::Matrix3d::Identity() - nn;
  const Eigen::Matrix3d spin = k.arm * k.shear_eta * skew(k.normal);
  c.topLeftCorner<3, 3>() += k.normal_eta * nn + k.shear_eta * tangential;
  c.topRightCorner<3, 3>() -= spin;
  c.bottomLeftCorner<3, 3>() += spin;
  c.bottomRightCorner<3, 3>() += k.arm * k.arm * k.shear_eta * tangential;
}

// One contact in closed form, in its own frame. Along the normal: (m + dt/2 eta_n) a_n = b_n; the
// twist about the normal is undamped. In the tangent plane the contact point's acceleration
// u = a_t - arm n x alpha obeys m a_t = b_t - k u and I alpha_t = tau_t - k arm n x u (k = dt/2
// eta_s), so u (1 + k/m + k arm^2/I) = b_t/m - arm n x tau/I, and a_t and alpha_t follow.
Accelerations one_contact(const WallDashpot& c, double mass, double inertia, const Vec3& b_force,
                          const Vec3& b_torque, double half_dt) {
  const Vec3& n = c.normal;
  const double k = half_dt * c.shear_eta;
  const double b_n = dot(b_force, n), tau_n = dot(b_torque, n);
  const Vec3 b_t = b_force - n * b_n, tau_t = b_torque - n * tau_n;
  const Vec3 u = (b_t * (1.0 / mass) - cross(n, b_torque) * (c.arm / inertia)) *
                 (1.0 / (1.0 + k / mass + k * c.arm * c.arm / inertia));
  const Vec3 a = (b_t - u * k) * (1.0 / mass) + n * (b_n / (mass + half_dt * c.normal_eta));
  const Vec3 alpha = (tau_t - cross(n, u) * (k * c.arm)) * (1.0 / inertia) + n * (tau_n / inertia);
  return {a, alpha};
}

// Several contacts (an edge, a corner): the 6 x 6 system.
Accelerations several_contacts(std::span<const WallDashpot> contacts, double mass, double inertia,
                               const Vec3& b_force, const Vec3& b_torque, double half_dt) {
  Matrix6 c = Matrix6::Zero();
  for (const WallDashpot& k : contacts) add_contact(c, k);
  Matrix6 a = half_dt * c;
  a.diagonal() += (Vector6() << mass, mass, mass, inertia, inertia, inertia).finished();
  Vector6 b;
  b << b_force.x, b_force.y, b_force.z, b_torque.x, b_torque.y, b_torque.z;
  const Vector6 acc = a.llt().solve(b);
  return {Vec3{acc[0], acc[1], acc[2]}, Vec3{acc[3], acc[4], acc[5]}};
}

}  // namespace

ForceTorque centre_wall_dashpots(std::span<const WallDashpot> contacts, double mass, double inertia,
                                 const Vec3& gravity, const ForceTorque& evaluated, double half_dt) {
  const Vec3 b_force = evaluated.force + gravity * mass;
  const Accelerations acc =
      contacts.size() == 1 ? one_contact(contacts[0], mass, inertia, b_force, evaluated.torque, half_dt)
                           : several_contacts(contacts, mass, inertia, b_force, evaluated.torque, half_dt);
  return {acc.linear * mass - gravity * mass, acc.angular * inertia};
}

Vec3 centred_force_change(const WallDashpot& c, const Vec3& acceleration, const Vec3& angular_acceleration,
                          double half_dt) {
  const Vec3 u = acceleration - cross(c.normal, angular_acceleration) * c.arm;
  const double u_n = dot(u, c.normal);
  const Vec3 u_t = u - c.normal * u_n;
  return (c.normal * (c.normal_eta * u_n) + u_t * c.shear_eta) * (-half_dt);
}

}  // namespace drpack
