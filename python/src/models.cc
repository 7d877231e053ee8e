/// gaitlab.models, the plants: Van der Pol, the double integrator, the pendulum, the
/// cart-pole and the hopper, bound with ModelClass (bind.h). The walkers are in
/// walker_models.cc (two files, so that the two halves compile in parallel).
#include "gaitlab/models/cart_pole/cart_pole.h"
#include "gaitlab/models/double_integrator/double_integrator.h"
#include "gaitlab/models/hopper/hopper.h"
#include "gaitlab/models/pendulum/pendulum.h"
#include "gaitlab/models/van_der_pol/van_der_pol.h"
#include "gaitlab/python/bind.h"
#include "module.h"

namespace gaitlab::python {

using namespace gaitlab::models;

void init_models(py::module_& m) {
  ModelClass<VanDerPol>(m, "VanDerPol",
                        "Van der Pol oscillator ẍ + μ(x² − 1)ẋ + x = 0 (thesis 3.4).",
                        {"position", "velocity"})
      .param("mu", &VanDerPol::Params::mu, "μ, >= 0")
      .done()
      .def_static("period_series", &VanDerPol::period_series, py::arg("mu"),
                  "The small-μ series of the limit cycle's period.");

  ModelClass<DoubleIntegrator>(m, "DoubleIntegrator", "ẍ = u (thesis 2.6.1).",
                               {"position", "velocity"})
      .param("max_force", &DoubleIntegrator::Params::max_force, "u_max [N], > 0")
      .done();

  ModelClass<Pendulum>(m, "Pendulum",
                       "Torque-driven pendulum m l² θ̈ − m g l sin θ = u, θ = 0 upright "
                       "(thesis 2.6.2).",
                       {"angle", "rate"})
      .param("mass", &Pendulum::Params::mass, "m [kg], > 0")
      .param("length", &Pendulum::Params::length, "l [m], > 0")
      .param("gravity", &Pendulum::Params::gravity, "g [m/s²], >= 0")
      .param("damping", &Pendulum::Params::damping, "b [N m s/rad], >= 0")
      .param("max_torque", &Pendulum::Params::max_torque, "u_max [N m], > 0")
      .done();

  ModelClass<CartPole>(m, "CartPole", "The cart-pole, θ = 0 hanging down.",
                       {"position", "angle", "velocity", "angular_rate"})
      .param("cart_mass", &CartPole::Params::cart_mass, "m_c [kg], > 0")
      .param("pole_mass", &CartPole::Params::pole_mass, "m_p [kg], > 0")
      .param("pole_length", &CartPole::Params::pole_length, "l [m], > 0")
      .param("gravity", &CartPole::Params::gravity, "g [m/s²], >= 0")
      .done();

  ModelClass<Hopper, HopperParameters>(
      m, "Hopper",
      "The planar one-leg hopper (thesis 6.1), inputs (hip torque, leg set-point offset, "
      "leg force).",
      {"foot_x", "foot_z", "leg_angle", "body_angle", "leg_length", "foot_x_rate", "foot_z_rate",
       "leg_angle_rate", "body_angle_rate", "leg_length_rate", "touchdown_x"})
      .param("body_mass", &HopperParameters::body_mass, "m [kg], > 0")
      .param("body_inertia", &HopperParameters::body_inertia, "J [kg m²], > 0")
      .param("leg_mass", &HopperParameters::leg_mass, "m_l [kg], > 0")
      .param("leg_inertia", &HopperParameters::leg_inertia, "J_l [kg m²], > 0")
      .param("gravity", &HopperParameters::gravity, "g [m/s²], >= 0")
      .param("foot_to_leg_com", &HopperParameters::foot_to_leg_com, "l1 [m], > 0")
      .param("hip_to_body_com", &HopperParameters::hip_to_body_com, "l2 [m], >= 0")
      .param("leg_stiffness", &HopperParameters::leg_stiffness, "k_l [N/m], >= 0")
      .param("leg_rest_length", &HopperParameters::leg_rest_length, "r_s0 [m], > l1")
      .param("stop_stiffness", &HopperParameters::stop_stiffness, "k_stop [N/m], >= 0")
      .param("stop_damping", &HopperParameters::stop_damping, "b_stop [N s/m], >= 0")
      .param("ground_stiffness", &HopperParameters::ground_stiffness, "k_g [N/m], >= 0")
      .param("ground_damping", &HopperParameters::ground_damping, "b_g [N s/m], >= 0")
      .param("body_radius", &HopperParameters::body_radius, "[m]")
      .param("ground", &HopperParameters::ground, "false: free flight")
      .done();
}

}  // namespace gaitlab::python
