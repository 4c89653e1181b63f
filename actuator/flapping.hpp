#pragma once
/// actuator/flapping.hpp — first-harmonic flapping of a teetering two-blade rotor (DESIGN.md §5).
///
/// A teetering rotor's two blades are one beam on a hinge on the shaft: the coning is the fixed
/// precone β_p and the teeter angle moves the tip-path plane. With the hinge on the axis the blade's
/// flap frequency is exactly once per revolution, so for first-harmonic motion the inertia and
/// centrifugal moments cancel (β'' + β = 0) and equilibrium needs the aerodynamic hinge moment to have
/// no first harmonic: ∮ M cos ψ = ∮ M sin ψ = 0 (Johnson, Helicopter Theory 1980, §5.6; Bramwell,
/// Helicopter Dynamics 2001, §4.2). The teeter angles a1, b1 are the roots of those two equations,
/// found by Newton's method on the blade-element loads. The tip-path plane follows a control input in
/// about 16/(γΩ) ≈ 0.05 s, far faster than the aircraft moves, so the quasi-steady solution each
/// coupling step is the right model at the LBM time step.
///
/// A hub turning at ω_h = (p_h, q_h, 0) (hub axes; the aircraft's pitch and roll rates) adds the
/// Coriolis moment of the spinning blade, 2 I_b Ω (s p_h cos ψ + q_h sin ψ) about the flap hinge (s
/// the sense of rotation, I_b one blade's flap inertia), besides the velocity ω_h × r the sections
/// see. In hover with linear lift the teeter then lags the shaft by
///   a1 = s p̄ + 16 q̄_h / γ,   b1 = q̄_h − 16 s p̄ / γ    (p̄ = p_h/Ω, q̄_h = q_h/Ω, γ = ρ a c R⁴ / I_b)
/// (Bramwell 2001 §4.4; Johnson 1980 §5.7 in these axes): for a nose-up pitch rate (q_h < 0) the
/// disc tilts forward relative to the shaft, the pitch damping of the rotor.
#include "actuator/blade_element.hpp"

namespace gyro::actuator {

/// The hub's own rotation (quasi-steady: its angular acceleration and the squares of its rates left
/// out) and the blade's flap inertia about the hinge, which the Coriolis moment needs.
struct HubRotation {
  Vec3 rate_rad_s = Vec3::Zero();  // hub axes
  double blade_flap_inertia_kg_m2 = 0.0;
};

struct TeeterSolution {
  FlapState flap;
  DiscLoads loads;
  int iterations = 0;
  double residual_n_m = 0.0;  // |(M_1c, M_1s)| at the solution
};

/// Solve the teeter angles for the air velocities at the disc points, starting from `guess` (its
/// coning is replaced by `precone_rad`). Stops when the step is below 1e-8 rad or after 20 steps.
TeeterSolution solve_teeter(const BladeElementDisc& disc, const std::vector<Vec3>& air_velocity,
                            double omega_rad_s, const DiscControls& controls, double precone_rad,
                            const FlapState& guess, const AirProperties& air, const HubRotation& hub = {});

/// The closed form above for hover (linear lift slope a, blade chord c, radius R): the teeter
/// angles due to the hub rates alone.
FlapState hover_rate_flapping(const HubRotation& hub, double omega_rad_s, double lock_number, int sense);

/// The classical closed form for comparison (uniform inflow, linear lift of slope a, no drag, hinge
/// on the axis, untwisted or linearly twisted blade, no root cut-out or tip loss; Bramwell §4.2,
/// Johnson §5.6): with μ the advance ratio and λ the inflow ratio (positive down through the disc),
///   a1 = 2μ (4/3 θ0 + θ_tw − λ) / (1 − μ²/2),   b1 = (4/3) μ β0 / (1 + μ²/2).
FlapState closed_form_flapping(double mu, double lambda, double theta0_rad, double twist_rad,
                               double coning_rad);

}  // namespace gyro::actuator
