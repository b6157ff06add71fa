//! The rail of the fast-time model (paper §2.1): an infinite rail on a visco-elastic Winkler
//! foundation, loaded at the contact point of a wheel that runs along it at speed v in +x.
//!
//! Vertical and lateral bending are Timoshenko beams, extension a bar and twist a torsional bar,
//! all with the Kelvin–Voigt law σ = E(1 + η ∂/∂t) ε, written in the moving coordinate
//! s = x − v t (s > 0 ahead of the wheel). For a load e^{jωt} at s = 0, ω in rad/s in the frame of
//! the wheel, the e^{κs} ansatz turns each direction into a polynomial eigenvalue problem K(κ) x = 0
//! ([`continua`], [`moving_frame`]), solved by [`crate::polyeig`]; the decaying roots on each side
//! and the jump conditions at s = 0 give the point receptance ([`point_green`]), which
//! [`contact_point`] carries to the running surface. Derivation: `docs/theory/track.md`.
//!
//! The four directions are uncoupled in the rail's own equations; they couple only through the
//! lever arms of the contact point above the centroid and the shear centre.

mod contact_point;
mod continua;
mod moving_frame;
mod point_green;

pub use contact_point::Matrix6;
pub use continua::Foundation;

use faer::Mat;
use num_complex::Complex64;
use rayon::prelude::*;

use crate::error::{require_finite, require_non_negative, require_positive};
use crate::{Error, Result};
use moving_frame::Symbols;
use point_green::PointResponse;

/// Everything the rail model needs, SI units. Field names match `wheelwear.TrackParameters`.
#[derive(Debug, Clone, PartialEq)]
pub struct RailParameters {
    /// Young's modulus E, Pa.
    pub young_modulus: f64,
    /// Shear modulus G, Pa.
    pub shear_modulus: f64,
    /// Density ρ, kg/m³.
    pub density: f64,
    /// Cross-section area A, m².
    pub area: f64,
    /// Second moment of area for vertical bending (about the horizontal axis), m⁴.
    pub inertia_vertical: f64,
    /// Second moment of area for lateral bending (about the vertical axis), m⁴.
    pub inertia_lateral: f64,
    /// St-Venant torsion constant J, m⁴.
    pub torsion_constant: f64,
    /// Timoshenko shear coefficient of vertical bending.
    pub shear_coefficient_vertical: f64,
    /// Timoshenko shear coefficient of lateral bending.
    pub shear_coefficient_lateral: f64,
    /// Factor on the rotary inertia ρI of both bending planes (1 = Timoshenko; 0 switches it off,
    /// which with a large shear coefficient gives the Euler–Bernoulli beam).
    pub rotary_inertia_factor: f64,
    /// Relaxation time η of the Kelvin–Voigt law, s.
    pub relaxation_time: f64,
    /// Height h_c of the running surface (contact point) above the centroid, m.
    pub head_height: f64,
    /// Depth e of the shear centre below the centroid, m.
    pub shear_centre_depth: f64,
    /// Vertical foundation (k_Sw, b_Sw), N/m² and N s/m².
    pub vertical: Foundation,
    /// Lateral foundation, N/m² and N s/m².
    pub lateral: Foundation,
    /// Longitudinal foundation, N/m² and N s/m².
    pub longitudinal: Foundation,
    /// Torsional foundation, N m/(rad m) and N m s/(rad m).
    pub torsional: Foundation,
    /// Speed v of the wheel along the rail, m/s (≥ 0; 0 is the stationary load).
    pub speed: f64,
}

/// A wave carrier of the rail: stiffness S (N, or N m² in torsion) and inertia per length.
struct Rod {
    stiffness: f64,
    mass: f64,
    name: &'static str,
}

impl RailParameters {
    /// Polar moment of inertia per unit length about the shear centre, ρ (I_y + I_z + A e²), kg m.
    pub fn torsional_inertia(&self) -> f64 {
        self.density * (self.inertia_vertical + self.inertia_lateral + self.area * self.shear_centre_depth.powi(2))
    }

    /// The bar, the torsional bar and the two shear waves: (stiffness, inertia per length).
    fn wave_carriers(&self) -> [Rod; 4] {
        let g = self.shear_modulus * self.area;
        [
            Rod { stiffness: self.young_modulus * self.area, mass: self.density * self.area, name: "bar" },
            Rod { stiffness: self.shear_modulus * self.torsion_constant, mass: self.torsional_inertia(), name: "torsional bar" },
            Rod { stiffness: self.shear_coefficient_vertical * g, mass: self.density * self.area, name: "vertical shear" },
            Rod { stiffness: self.shear_coefficient_lateral * g, mass: self.density * self.area, name: "lateral shear" },
        ]
    }

    /// Checks every field (the error names the field); the speed must stay below the slowest wave
    /// speed of the rail, where the moving-frame equations lose their highest-order term.
    pub fn validate(&self) -> Result<()> {
        for (name, value) in [
            ("young_modulus", self.young_modulus),
            ("shear_modulus", self.shear_modulus),
            ("density", self.density),
            ("area", self.area),
            ("inertia_vertical", self.inertia_vertical),
            ("inertia_lateral", self.inertia_lateral),
            ("torsion_constant", self.torsion_constant),
            ("shear_coefficient_vertical", self.shear_coefficient_vertical),
            ("shear_coefficient_lateral", self.shear_coefficient_lateral),
        ] {
            require_positive(name, value)?;
        }
        require_non_negative("rotary_inertia_factor", self.rotary_inertia_factor)?;
        require_non_negative("relaxation_time", self.relaxation_time)?;
        require_non_negative("head_height", self.head_height)?;
        require_finite("shear_centre_depth", self.shear_centre_depth)?;
        for (dir, f) in [("vertical", self.vertical), ("lateral", self.lateral), ("longitudinal", self.longitudinal), ("torsional", self.torsional)] {
            require_non_negative(&format!("stiffness_{dir}"), f.stiffness)?;
            require_non_negative(&format!("damping_{dir}"), f.damping)?;
        }
        require_non_negative("speed", self.speed)?;
        // (The rotary term EI − ρI v² of bending vanishes at √(E/ρ), the bar's wave speed.)
        for rod in self.wave_carriers().iter() {
            let c = (rod.stiffness / rod.mass).sqrt();
            if self.speed >= 0.999 * c {
                return Err(Error::invalid("speed", self.speed, format!("must stay below the {} wave speed of the rail, {c:.1} m/s", rod.name)));
            }
        }
        Ok(())
    }

    /// The point responses of the four directions at the rail's axes:
    /// (bar, torsional bar, vertical beam (W, Ψ), lateral beam (V, Ψ)).
    fn direction_responses(&self, omega: f64) -> Result<[PointResponse; 4]> {
        let s = Symbols::new(omega, self.speed, self.relaxation_time);
        let [bar, torsion, shear_v, shear_l] = self.wave_carriers();
        let rho = self.density * self.rotary_inertia_factor;
        let ops = [
            continua::rod(&s, bar.stiffness, bar.mass, self.longitudinal),
            continua::rod(&s, torsion.stiffness, torsion.mass, self.torsional),
            continua::timoshenko_beam(&s, self.young_modulus * self.inertia_vertical, shear_v.stiffness, shear_v.mass, rho * self.inertia_vertical, self.vertical),
            continua::timoshenko_beam(&s, self.young_modulus * self.inertia_lateral, shear_l.stiffness, shear_l.mass, rho * self.inertia_lateral, self.lateral),
        ];
        let [a, b, c, d] = ops;
        Ok([
            point_green::point_receptance(&a)?,
            point_green::point_receptance(&b)?,
            point_green::point_receptance(&c)?,
            point_green::point_receptance(&d)?,
        ])
    }
}

/// The response of the rail at the contact point for one angular frequency, 6×6 in the DOF order
/// (u, v, w, α, β, γ), column b for a unit load b (force in N, moment in N m).
#[derive(Debug, Clone, PartialEq)]
pub struct Response {
    /// Receptance q_P(0) per load: m/N, rad/(N m), mixed m/(N m) = rad/N.
    pub value: Matrix6,
    /// Slope receptance: the mean ½(∂_s q_P(0+) + ∂_s q_P(0−)) per load, the above per m.
    /// The power a moving load F puts in is ½ Re[Fᴴ (jω value − v slope) F].
    pub slope: Matrix6,
}

/// The 6×6 matrix at the axes from one field (value or slope) of the four direction responses.
fn at_axes(parts: &[PointResponse; 4], field: fn(&PointResponse) -> &Mat<Complex64>) -> Matrix6 {
    let [bar, torsion, vertical, lateral] = parts.each_ref().map(field);
    let mut r = [[Complex64::default(); 6]; 6];
    r[0][0] = bar[(0, 0)];
    r[3][3] = torsion[(0, 0)];
    // Vertical beam: Ψ = −β (a positive slope ∂w/∂x turns the section about −y); m_Ψ = −M_y.
    r[2][2] = vertical[(0, 0)];
    r[2][4] = -vertical[(0, 1)];
    r[4][2] = -vertical[(1, 0)];
    r[4][4] = vertical[(1, 1)];
    // Lateral beam: Ψ = γ, m_Ψ = M_z.
    r[1][1] = lateral[(0, 0)];
    r[1][5] = lateral[(0, 1)];
    r[5][1] = lateral[(1, 0)];
    r[5][5] = lateral[(1, 1)];
    r
}

/// The 6×6 receptance of the rail at the contact point for one angular frequency ω (rad/s, frame
/// of the wheel, e^{+jωt}): displacement (m) per force (N), rotation (rad) per moment (N m), DOF
/// order (u, v, w, α, β, γ) with x the running direction, y lateral, z up.
pub fn receptance(params: &RailParameters, omega: f64) -> Result<Matrix6> {
    params.validate()?;
    Ok(single(params, omega)?.value)
}

/// [`Response`] at one ω for an already validated parameter set.
fn single(params: &RailParameters, omega: f64) -> Result<Response> {
    require_finite("omega", omega)?;
    let parts = params.direction_responses(omega)?;
    let shear_centre_height = params.head_height + params.shear_centre_depth;
    let to_p = |r: Matrix6| contact_point::to_contact_point(&r, params.head_height, shear_centre_height);
    Ok(Response { value: to_p(at_axes(&parts, |p| &p.value)), slope: to_p(at_axes(&parts, |p| &p.slope)) })
}

/// [`Response`] for every ω of `omegas`, in parallel (rayon) over frequencies.
pub fn responses(params: &RailParameters, omegas: &[f64]) -> Result<Vec<Response>> {
    params.validate()?;
    omegas.par_iter().with_min_len(16).map(|&w| single(params, w)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// UIC60 on a damped foundation (reference §5), moving or not.
    fn uic60(speed: f64) -> RailParameters {
        let f = |k: f64, b: f64| Foundation { stiffness: k, damping: b };
        RailParameters {
            young_modulus: 210e9,
            shear_modulus: 80.77e9,
            density: 7850.0,
            area: 76.70e-4,
            inertia_vertical: 3038.3e-8,
            inertia_lateral: 512.3e-8,
            torsion_constant: 2.1e-6,
            shear_coefficient_vertical: 0.4,
            shear_coefficient_lateral: 0.55,
            rotary_inertia_factor: 1.0,
            relaxation_time: 5e-6,
            head_height: 0.0911,
            shear_centre_depth: 0.0346,
            vertical: f(100e6, 90e3),
            lateral: f(30e6, 27e3),
            longitudinal: f(30e6, 27e3),
            torsional: f(1.875e5, 168.75),
            speed,
        }
    }

    fn rel(a: Complex64, b: Complex64) -> f64 {
        (a - b).norm() / b.norm()
    }

    #[test]
    fn static_track_stiffness_is_8_ei_lambda_cubed() {
        // Euler–Bernoulli limit (shear stiffness ×1e6, rotary inertia → 0 has no effect at ω = 0):
        // w/F = 1/(8 EI λ³), λ⁴ = k/(4EI). The Timoshenko beam adds κ_sGA-flexibility of relative
        // order EIλ²/(κ_sGA) ≈ 1e-8 here.
        let mut p = uic60(0.0);
        p.shear_coefficient_vertical *= 1e6;
        let r = receptance(&p, 0.0).unwrap();
        let ei = p.young_modulus * p.inertia_vertical;
        let lambda = (p.vertical.stiffness / (4.0 * ei)).powf(0.25);
        let want = 1.0 / (8.0 * ei * lambda.powi(3));
        assert!(rel(r[2][2], Complex64::new(want, 0.0)) < 1e-7, "{} vs {want}", r[2][2]);
    }

    #[test]
    fn bar_and_torsion_match_their_closed_forms() {
        // U'' = γ² U, γ² = (k + jωb − mω²)/(S(1 + jωη)): receptance 1/(2 S (1 + jωη) γ), Re γ > 0.
        let p = uic60(0.0);
        let rods = p.wave_carriers();
        for omega in [2.0 * std::f64::consts::PI, 600.0, 12566.0] {
            let [bar, torsion, _, _] = p.direction_responses(omega).unwrap().map(|r| r.value);
            for (rod, found, got) in [(&rods[0], p.longitudinal, bar[(0, 0)]), (&rods[1], p.torsional, torsion[(0, 0)])] {
                let s = Complex64::new(rod.stiffness, rod.stiffness * omega * p.relaxation_time);
                let g = ((Complex64::new(found.stiffness - rod.mass * omega * omega, omega * found.damping)) / s).sqrt();
                let want = 1.0 / (2.0 * s * g);
                assert!(rel(got, want) < 1e-10, "{}: {got} vs {want}", rod.name);
            }
        }
    }

    #[test]
    fn lever_arms_couple_lateral_force_and_twist() {
        // v_P per F_y includes h_s² times the torsional receptance; α per F_y is −h_s α_tors.
        let p = uic60(0.0);
        let r = receptance(&p, 300.0).unwrap();
        let [_, torsion, _, lateral] = p.direction_responses(300.0).unwrap().map(|r| r.value);
        let hs = p.head_height + p.shear_centre_depth;
        assert!(rel(r[1][1], lateral[(0, 0)] + torsion[(0, 0)] * hs * hs) < 1e-12);
        assert!(rel(r[3][1], -torsion[(0, 0)] * hs) < 1e-12);
        assert!(rel(r[1][3], -torsion[(0, 0)] * hs) < 1e-12);
    }

    #[test]
    fn invalid_parameters_name_the_field() {
        let mut p = uic60(10.0);
        p.inertia_lateral = -1.0;
        let e = receptance(&p, 1.0).unwrap_err().to_string();
        assert!(e.starts_with("inertia_lateral"), "{e}");
        let mut p = uic60(10.0);
        p.torsional.damping = -1.0;
        assert!(receptance(&p, 1.0).unwrap_err().to_string().starts_with("damping_torsional"));
        let p = uic60(800.0); // above the torsional wave speed ≈ 690 m/s
        assert!(receptance(&p, 1.0).unwrap_err().to_string().starts_with("speed"));
        assert!(receptance(&uic60(1.0), f64::NAN).unwrap_err().to_string().starts_with("omega"));
        let mut p = uic60(0.0);
        p.vertical.stiffness = 0.0;
        p.vertical.damping = 0.0;
        assert!(matches!(receptance(&p, 0.0), Err(Error::SingularSystem { .. })));
    }

    #[test]
    fn parallel_sweep_equals_single_calls() {
        let p = uic60(65.0);
        let omegas: Vec<f64> = (0..64).map(|i| -3000.0 + 97.0 * i as f64).collect();
        let all = responses(&p, &omegas).unwrap();
        for (w, r) in omegas.iter().zip(&all) {
            assert_eq!(r.value, receptance(&p, *w).unwrap());
        }
    }
}
