//! Lateral (antisymmetric) radiation by multipoles: sway, roll about the
//! waterline and their coupling for a Lewis form ([`lateral`]) or any
//! N-parameter conformal section ([`lateral_mapped`], [`ConformalForm`],
//! N ≤ [`MAX_COEFFICIENTS`]) in deep water (the antisymmetric counterpart
//! of [`crate::multipole`]; after Grim's and Tasai's 1961 sway/roll
//! formulation, derived here from first principles; the N-parameter
//! mapping as in von Kerczek & Tuck 1969 and de Jong 1973). The Lewis
//! functions are the N = 2 case, a1 and a3, via
//! [`ConformalForm::from_lewis`], with the Lewis form's own validation.
//!
//! # Notation (as in [`crate::multipole`])
//! * Internal plane Z = x + i y, x horizontal **to port** (the project's
//!   y), **y down** (minus the project's z), fluid in y > 0, scale factor
//!   M = 1. Mapping Z = ζ + Σ_{n=1}^{N} a_{2n−1} ζ^{−(2n−1)} (Lewis:
//!   ζ + a1/ζ + a3/ζ³), body |ζ| = 1, ζ = e^{iψ}, ψ = 0 at the port
//!   waterline, π/2 at the keel; the free surface is the real ζ axis.
//!   On the body x = cos ψ + Σ a_{2n−1} cos((2n−1)ψ),
//!   y = sin ψ − Σ a_{2n−1} sin((2n−1)ψ).
//!   b = 1 + Σ a_{2n−1} is the half beam, K = KM = ξ/b.
//! * Time factor e^{−iωt} internally; free-surface condition
//!   Kφ + ∂φ/∂y = 0 on y = 0. F = φ + iχ, χ the stream function.
//!
//! # Potential (odd in x)
//! φ = p₀ φ_w + Σ_j p_j Re T\[f_j\] + (stream-function constant), with
//!
//! * the **wave dipole** D̃(Z) = (1/K) dS/dZ = i S(Z) − 1/(KZ), where
//!   S(Z) = PV∫₀^∞ e^{ikZ}/(k − K) dk is the heave wave source of
//!   [`crate::multipole`] (dS/dZ = −1/Z + iKS since ∫₀^∞ e^{ikZ} dk = i/Z),
//!   so Re D̃ = ∂(Re S)/∂x/K is odd in x and meets the free-surface
//!   condition; S = P(iKZ) with P = [`crate::green::wave_principal_value`].
//!   φ_w = Re D̃ − iπ e^{−Ky} sin Kx: far away
//!   φ_w → ∓π e^{−Ky ± iKx} for x → ±∞ (outgoing on both sides, odd);
//! * the wave-free operator T\[f\] = f − iK ∫_ζ^∞ f(t) Z′(t) dt of
//!   [`crate::multipole`], exact on the free surface for any f analytic
//!   outside the unit circle, real on the real axis and O(ζ^{−2});
//!   with Z′ = 1 − Σ (2n−1) a_{2n−1} ζ^{−2n},
//!   T\[f\] = f − iK (I₀ − Σ_n (2n−1) a_{2n−1} I_{2n}),
//!   I_j = ∫_ζ^∞ f t^{−j} dt (Lewis: f − iK(I₀ − a1 I₂ − 3a3 I₄));
//! * the **antisymmetric** regular multipoles f = ζ^{−(2m+1)}, m = 1..N_r
//!   (Re f odd in x; I_j = ζ^{−(2m+j)}/(2m + j));
//! * five **corner functions** f = ζ^{−3}(1 − u)^k ln(1 − u), u = ζ^{−2},
//!   k = 2..6 (odd in x; the waterline corner singularities
//!   (ζ ∓ 1)^k ln(ζ ∓ 1) of [`crate::multipole`] occur in sway and roll
//!   too: the sway data ∂φ/∂n = 1 on the wall meet ∂φ/∂y = −Kφ ∝ r on the
//!   free surface, which resonates with r² cos 2α). Measured on the grid
//!   below: without them 86 of 570 cases do not converge within 262 terms
//!   and ξ ≤ 2.5 needs 61 terms on average, with them all converge and
//!   ξ ≤ 2.5 needs 23. With s = t^{−2},
//!   ∫_ζ^∞ t^{−(2p+1)} ln(1 − t^{−2}) dt = ½∫₀^u s^{p−1} ln(1 − s) ds
//!   = [(u^p − 1) ln(1 − u) − Σ_{q=1}^{p} u^q/q]/(2p), p ≥ 1, elementary;
//!   expanding (1 − u)^k binomially, f t^{−j} = Σ_i C(k,i)(−1)^i
//!   t^{−(3+j+2i)} ln(1 − t^{−2}), so I_j is the sum of these log moments
//!   with p = 1 + j/2 + i (p ≤ 1 + N + k for j ≤ 2N);
//! * a constant column for χ: χ is even in x, so its constant on the body
//!   is not known in advance (it is in heave, where χ is odd) and is one
//!   more (complex) unknown; it adds nothing to φ.
//!
//! # Body conditions (unit velocities, stream-function form)
//! With the normal into the fluid n ds = (dy, −dx) (ψ increasing):
//! * sway, velocity (1, 0): ∂φ/∂n = n_x ⇒ χ = y + c₂ on the body;
//! * roll about the waterline origin (right-handed about the project's x
//!   forward: the port side up, the keel to port), velocity Ω(y, −x) in
//!   internal axes: ∂φ/∂n = y n_x − x n_y = ½ d|Z|²/ds ⇒ χ = |Z|²/2 + c₄.
//!   On a circle about the origin |Z| is constant: no motion, no force.
//!
//! Both are imposed in the least-squares sense at Gauss–Legendre nodes in
//! ψ ∈ (0, π/2), rows weighted by √(weight), with **one** Householder QR
//! of the real wave-free matrix; the two right-hand sides (and the
//! complex source coefficient p₀ of each, by the 2×2 projection of
//! [`crate::multipole`]) share it, so the coupling comes out of one
//! solution.
//!
//! # Forces
//! The pressure is p = iωρφ; the generalised force on the body in mode i
//! for unit velocity in mode j is F_ij = −∫ p n_i ds = −iωρ J_ij with
//! J_ij = ∮ φ_j n_i ds (n_2 = n_x, n_4 = y n_x − x n_y), and with
//! F = (iωa − b) for e^{−iωt} and unit velocity, a_ij = −ρ Re J_ij,
//! b_ij = −ωρ Im J_ij. On the half contour (φ n_i is even in x):
//! J_i2 = 2∫₀^{π/2} φ y′(ψ) dψ, y′ = cos ψ − Σ (2n−1) a_{2n−1} cos((2n−1)ψ)
//! (Lewis (1 − a1) cos ψ − 3a3 cos 3ψ), and
//! J_i4 = 2∫₀^{π/2} φ ½ d|Z|²/dψ dψ, ½|Z|² = const + Σ_{h=1}^{N} R_{2h}
//! cos 2hψ with R_{2h} = a_{2h−1} + Σ_i a_{2i−1} a_{2i−1+2h} (Lewis
//! R₂ = a1(1 + a3), R₄ = a3). The coupling is the mean of J_42 and J_24 (equal up to
//! truncation; their difference is reported).
//!
//! # Wave amplitudes and energy
//! The wave elevation is η = (iω/g) φ at y = 0, so per unit displacement
//! (velocity ω) the far-field amplitude is ω²/g · π|p₀| = πK|p₀|:
//! Ā₂ = πK|p₀₂| and Ā₄ = πK|p₀₄|/b, signed by Re(p₀₄ p̄₀₂) (the two waves
//! are the same antisymmetric wave, p₀₄/p₀₂ is real up to truncation).
//!
//! **Haskind form.** Green's second identity for φ and the odd regular
//! standing wave φ₀ = e^{−Ky} sin Kx (same free-surface condition) over
//! the fluid leaves the body and the two far control lines, which give
//! −π p₀ together (each −πp₀K∫₀^∞e^{−2Ky}dy), so
//! π p₀ = ±∮_body (φ ∂φ₀/∂n − φ₀ ∂φ/∂n) ds with ∂φ/∂n = n₂ or n₄: the
//! far-field amplitude from the potential on the body, which converges as
//! fast as the forces, whereas the dipole coefficient p₀ itself converges
//! slowly (B/T 5, σ 0.95, ξ 1 at 18 terms: πK|p₀| 2e-4 off, the body
//! integral 3e-5). The returned Ā are the Haskind ones (signed by
//! Re(H₄ H̄₂)); the dipole values are reported as the far-field
//! diagnostics.
//!
//! Energy: b22 = ρg²Ā₂²/ω³, i.e. −Im J22 = π²|p₀₂|²/2, and the same for
//! roll and the coupling (b24² = b22 b44). The damping returned is the
//! pressure integral, Ā the Haskind integral: two different body
//! functionals, so the energy relation is an independent check
//! ([`MultipoleLateral`] reports the defects).
//!
//! # Non-dimensional forms (B = 2b)
//! a22/(ρB²) = −Re J22/(2b²), b22/(ρB²ω) = −Im J22/(2b²),
//! a24/(ρB³) = −Re J24/(4b³), a44/(ρB⁴) = −Re J44/(8b⁴) (and b alike).
//!
//! # Limits in closed form ([`lateral_infinite_frequency`])
//! For ξ → ∞ (φ = 0 on y = 0), φ extends oddly across the free surface and
//! χ evenly, so on the whole circle (for a contour with y ≥ 0)
//! χ₂ = |y(ψ)| = Σ_k β_k sin(m_k ψ) sgn(sin ψ), m_k = 2k − 1, β₁ = 1 − a1,
//! β_k = −a_{2k−1}, = c + Σ_{n even} A_n cos nψ with
//! A_n = −(4/π) Σ_k m_k β_k/(n² − m_k²) (Lewis
//! −(4/π)[(1 − a1)/(n² − 1) − 3a3/(n² − 9)]), and
//! χ₄ = |Z|²/2 = c + Σ_h R_{2h} cos 2hψ; the potential F = i Σ c_n ζ^{−n}
//! gives φ = c_n sin nψ on the body and a22(∞) = (ρπ/2) Σ n A_n²
//! = (8ρ/π) Σ_{k,l} m_k β_k m_l β_l S(m_k, m_l) M², where
//! S(p, q) = Σ_{n even ≥ 2} n/((n² − p²)(n² − q²)) telescopes (digamma at
//! half-integers) to S(p, q) = [g(p) − g(q)]/(2(p² − q²)),
//! g(p) = −2 Σ_{i=1}^{(p−1)/2} 1/(2i − 1) − 1/p, and
//! S(p, p) = [2 Σ_{i=1}^{(p−1)/2} 1/(2i − 1)² + 1/p²]/(4p) (Lewis
//! (8ρ/π)[(1 − a1)²/4 + (1 − a1)a3/2 + 19a3²/12] M²: S(1,1) = 1/4,
//! S(3,3) = 19/108, S(1,3) = −1/12),
//! a24(∞) = (ρπ/2) Σ_h 2h A_{2h} R_{2h} M³ and
//! a44(∞) = (ρπ/2) Σ_h 2h R_{2h}² M⁴ (finite sums, h ≤ N).
//! The mirrored body does **not** translate (its image half moves the
//! other way), so a22(∞) is *not* half the double-body sway added mass:
//! semicircle a22(∞) = 2ρR²/π = 0.405·ρπR²/2. For ξ → 0 (∂φ/∂y = 0, the
//! rigid lid) the image translates with the body and
//! a22(0) = (ρπ/2) Σ_k m_k β_k² M² (Lewis (ρπ/2)[(1 − a1)² + 3a3²] M²),
//! half the double-body value (semicircle ρπR²/2).
//!
//! # Sign of the coupling
//! About the waterline a24 (and b24) vanish for the semicircle (all
//! normals pass through the centre), are positive for deep sections
//! (B/T < 2: the sway reaction acts below the waterline, as the flat plate
//! limit a24(∞) → +) and **negative** for wide ones (B/T > 2: the
//! antisymmetric bottom pressure's moment x n_y dominates; e.g. B/T 3,
//! σ 0.9: a24/(ρB³) = −0.019 at ξ → 0, −0.0100 at ξ → ∞). The closed-form
//! limits and the series agree on this sign.
//!
//! # Cost
//! One solve (both modes) at ξ ≤ 2.5 takes one or two levels (18 or 22
//! terms): 18–22 µs measured by `benches/lateral.rs` (semicircle ξ 0.5,
//! B/T 3 σ 0.9 ξ 1, B/T 1 σ 0.6 ξ 2.5) on a loaded 2-core machine; wide
//! forms need three levels (B/T 5, σ 0.95, ξ 1: 150 µs) and deep forms at
//! short waves more (B/T 0.5, σ 0.8, ξ 50: 400 µs). The generalisation to
//! N coefficients costs a Lewis solve about 4 % more instructions
//! (valgrind: 161 k → 168 k per solve, semicircle ξ 0.5); an N = 6
//! box-like form (`multipole_lateral_mapped/*` benches) needs 22–30 terms
//! at ξ ≤ 4. Per solve the loops run over the form's own N only; the
//! tables hold I₀ … I_{2N̂} of every column with a fixed stride of N̂ + 2
//! planes (N̂ the coefficient group below), built once per (group, level)
//! on first use: the largest group's ten levels take about 97 MB, the
//! Lewis group's about 19 MB, as before.
//!
//! # Truncation (automatic)
//! Levels N_r = 12, 16, 24, 32, 48, 64, 96, 128, 192, 256 regular
//! multipoles (plus the corner functions and the constant) are tried in
//! turn; a level is accepted when all six coefficients and both Haskind Ā
//! agree with the truncations N_r − 1, …, N_r − 4 of the same QR within
//! [`TOLERANCE`] (absolute on the non-dimensional values, relative to
//! max(1, |value|)), and the Haskind Ā₂ agrees with the dipole's own
//! within [`FAR_FIELD_TOLERANCE`] (an independent check: a sequence of
//! truncations can settle on a wrong value).
//!
//! **Gauss points and N.** A column's T\[f\] contains ζ^{−(n+2N−1)} for
//! f = ζ^{−n}, and the body data and force weights harmonics up to 2N, so
//! the number of Gauss points grows with N: a form with N coefficients
//! uses the tables of the first group N̂ ∈ {2, 6, 10, 14, 16} with
//! N̂ ≥ N, whose levels have n_p = 2·N_r + 2N̂ + 8 points for N_r regular
//! multipoles (for N̂ = 2 the Lewis levels above, 2·N_r + 12; at most
//! +32 points for N̂ = 16). Measured on five forms N = 3 … 8: the extra
//! points change the results by < 5e-8 at ξ ≤ 10 (by ≤ 2e-4 of
//! coefficients that are themselves < 1e-6 at ξ ≥ 50); they are kept so
//! that the highest harmonics of N up to 16 stay resolved.
//!
//! **Short waves.** At high ξ the dipole coefficient and, less so, the
//! Haskind integral converge slowly: the waterline boundary layer of width
//! ~1/K carries the wave (B/T 0.5, σ 0.8, ξ 50: Haskind Ā₂ 2.0036 at 38
//! terms, 2.0062 at 198, while every pressure integral has settled to
//! 1e-5 at 38). Above [`XI_NEAR_FIELD`] the returned Ā are therefore the
//! near-field ones (2ξ√(b22/(ρB²ω)) and 4ξ√(b44/(ρB⁴ω)), signed by the
//! Haskind integral), and the Haskind Ā₂ must agree with them within
//! [`FAR_FIELD_TOLERANCE`]; up to ξ = 10 the Haskind Ā are returned,
//! converged to [`TOLERANCE`], and the dipole Ā₂ must agree within
//! [`FAR_FIELD_TOLERANCE`]. Measured on B/T 0.4 … 6 × σ 0.5 … 1 × ξ
//! 1e-4 … 100 (the admissible forms, 570
//! cases): all converge; at most 262 terms (deep narrow forms at ξ ≥ 50),
//! 18–30 terms at ξ ≤ 2.5. Otherwise
//! [`SectionError::NoConvergence`] names the form, ξ and the change.

use std::f64::consts::{FRAC_PI_2, PI};
use std::sync::OnceLock;

use num_complex::Complex64;

use crate::conformal::{ConformalForm, MAX_COEFFICIENTS};
use crate::green::wave_principal_value;
use crate::multipole::{XI_MAX, XI_MIN, dot4, reflect_columns};
use crate::{ContourPotential, LateralCoefficients, LewisForm, SectionError};

/// Convergence tolerance between successive truncations (absolute on the
/// non-dimensional coefficients and Ā up to 1, relative above).
pub const TOLERANCE: f64 = 1e-5;

/// Above this ξ the returned Ā are taken from the near-field damping
/// (signed by the Haskind integral), which is checked against them within
/// [`FAR_FIELD_TOLERANCE`] (module docs).
pub const XI_NEAR_FIELD: f64 = 10.0;
/// Allowed |Ā₂(Haskind) − Ā₂(dipole)| up to [`XI_NEAR_FIELD`] and
/// |Ā₂(Haskind) − Ā₂(near field)| above.
pub const FAR_FIELD_TOLERANCE: f64 = 2e-3;

/// Number of corner functions (k = 2 ..= NS + 1).
const NS: usize = 5;
/// Columns before the regular multipoles: the χ constant and the corners.
const NC: usize = 1 + NS;

/// (regular multipoles, Gauss points).
const LEVELS: [(usize, usize); 10] = [
    (12, 36),
    (16, 44),
    (24, 60),
    (32, 76),
    (48, 108),
    (64, 140),
    (96, 204),
    (128, 268),
    (192, 396),
    (256, 524),
];
const DELTA_N: usize = 4;

/// Largest number of basis functions tried.
pub const MAX_TERMS: usize = LEVELS[LEVELS.len() - 1].0 + NC;

/// Detailed lateral multipole result.
#[derive(Debug, Clone, PartialEq)]
pub struct MultipoleLateral {
    /// The coefficients about the waterline (damping from the pressure
    /// integral, Ā from the Haskind integral up to [`XI_NEAR_FIELD`], from
    /// the damping above).
    pub coefficients: LateralCoefficients,
    /// Basis functions used (regular multipoles + corner functions + the
    /// stream-function constant).
    pub terms: usize,
    /// Ā₂ from the far-field wave itself, πK|p₀₂| (the dipole
    /// coefficient); equal to the Haskind Ā₂ of `coefficients` up to
    /// truncation, but converging more slowly (module docs).
    pub sway_amplitude_ratio_far_field: f64,
    /// Ā₄ from the dipole coefficient of the roll solution, signed.
    pub roll_amplitude_ratio_far_field: f64,
    /// Ā₂ from the near-field damping, 2ξ√(b22/(ρB²ω)).
    pub sway_amplitude_ratio_near_field: f64,
    /// Ā₄ from the near-field damping, 4ξ√(b44/(ρB⁴ω)) (signed as the Haskind Ā₄).
    pub roll_amplitude_ratio_near_field: f64,
    /// Relative energy defect of sway |b22 − ρg²Ā₂²/ω³|/(ρg²Ā₂²/ω³) (or the
    /// absolute value of b22/(ρB²ω) when Ā₂ = 0).
    pub sway_energy_defect: f64,
    /// The same for roll (absolute when Ā₄ is tiny, e.g. the semicircle).
    pub roll_energy_defect: f64,
    /// |a24 from the sway potential − a24 from the roll potential|/(ρB³)
    /// (the symmetry of the radiation matrix, exact in the limit).
    pub coupling_asymmetry: f64,
    /// Imaginary part of p₀₄/p₀₂ relative to its modulus (0 exactly when
    /// both modes radiate the same wave).
    pub wave_phase_defect: f64,
    /// RMS residual of the sway stream-function condition relative to the
    /// half beam.
    pub sway_residual_rms: f64,
    /// RMS residual of the roll stream-function condition relative to the
    /// half beam squared.
    pub roll_residual_rms: f64,
}

/// Added masses in the infinite- and zero-frequency limits, in closed
/// form (module docs), non-dimensional as in [`LateralCoefficients`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LateralLimits {
    /// a22(ξ → ∞)/(ρB²).
    pub a22_over_rho_b2: f64,
    /// a24(ξ → ∞)/(ρB³), about the waterline.
    pub a24_over_rho_b3: f64,
    /// a44(ξ → ∞)/(ρB⁴), about the waterline.
    pub a44_over_rho_b4: f64,
    /// a22(ξ → 0)/(ρB²), the rigid-lid (half double-body) sway added mass.
    pub a22_zero_frequency_over_rho_b2: f64,
}

/// Sway, roll and coupling coefficients about the waterline of a Lewis
/// form at ξ = ω²B/(2g), deep water (the N = 2 case of
/// [`lateral_mapped`], with the Lewis form's own validation).
///
/// * `form` — a valid Lewis form
/// * `xi` — ξ, dimensionless, [`XI_MIN`] ..= [`XI_MAX`]
///
/// Errors: [`SectionError::NotFinite`], [`SectionError::OutOfRange`] for
/// ξ, [`SectionError::InvalidLewisForm`], [`SectionError::NoConvergence`].
pub fn lateral(form: &LewisForm, xi: f64) -> Result<LateralCoefficients, SectionError> {
    Ok(lateral_detailed(form, xi)?.coefficients)
}

/// As [`lateral`], with diagnostics.
pub fn lateral_detailed(form: &LewisForm, xi: f64) -> Result<MultipoleLateral, SectionError> {
    validate(form, xi)?;
    solve(&ConformalForm::from_lewis(form), xi, &|| lewis_name(form))
}

/// The Lewis form and its σ range for error messages.
fn lewis_name(form: &LewisForm) -> (String, String) {
    let (sigma_min, sigma_max) = LewisForm::sigma_range(form.h0);
    (
        format!(
            "H0 = {}, sigma = {}",
            crate::error::num(form.h0),
            crate::error::num(form.sigma)
        ),
        format!(
            " (sigma limits here {}..={})",
            crate::error::num(sigma_min),
            crate::error::num(sigma_max)
        ),
    )
}

/// A conformal form's coefficients for error messages.
fn mapped_name(form: &ConformalForm) -> (String, String) {
    let list: Vec<String> = form
        .coefficients
        .iter()
        .map(|a| crate::error::num(*a))
        .collect();
    (
        format!(
            "conformal form a = [{}] (N = {})",
            list.join(", "),
            form.coefficients.len()
        ),
        String::new(),
    )
}

/// Lateral coefficients and the sway and roll radiation potentials on the
/// wetted contour of a multipole solve
/// ([`lateral_with_potentials`], [`lateral_mapped_with_potentials`]).
///
/// # Conventions (those of [`crate::closefit_lateral`] and
/// [`ContourPotential`])
/// * Time factor e^{+iωt}; y to port, z up, origin on the centreplane at
///   the waterline; n out of the body into the fluid.
/// * The points are the Gauss–Legendre nodes of the converged truncation
///   on the **port half** (y ≥ 0) of the mapped contour, from the
///   waterline (ψ → 0) to the keel (ψ → π/2); `lengths_m` are the
///   quadrature weights l_i = M |Z′(ψ_i)| w_i (M = B/(2b) the scale of the
///   mapping), so that Σ φ n l = ∫_half φ n ds to the accuracy of the
///   solve (the integrands are smooth in ψ). The starboard half follows
///   from φ(−y, z) = −φ(y, z) (both potentials are odd in y).
/// * φ₂ (`sway_potential`) per unit sway velocity η̇₂ = 1 m/s to port:
///   ∂φ₂/∂n = n_y; m²/s per (m/s) = m.
/// * φ₄ (`roll_potential`) per unit roll angular velocity η̇₄ = 1 rad/s,
///   right-handed about the axis y = 0, z = `roll_axis_z_m` (here always
///   0, the waterline, as the multipole solves it):
///   ∂φ₄/∂n = y n_z − (z − z_r) n_y; m²/s per (rad/s) = m² (held in
///   `potential_m`). About another axis z_r′: φ₄′ = φ₄ + (z_r′ − z_r) φ₂
///   (the transfer of [`LateralCoefficients::about_roll_axis`]).
/// * With X_jk = 2 Σ_i φ_k,i n_j,i l_i (both sides, n₂ = n_y,
///   n₄ = y n_z − (z − z_r) n_y): a_jk = −ρ Re X_jk, b_jk = ρω Im X_jk, so
///   a22/(ρB²) = −Re X22/B², b22/(ρB²ω) = Im X22/B², a24/(ρB³) =
///   −Re X24/B³, a44/(ρB⁴) = −Re X44/B⁴ (as close-fit). These equal the
///   returned coefficients up to the rounding of the two quadratures of
///   the same solution (the coefficients use the tabulated moments of the
///   module docs; the coupling returned is the mean of X24 and X42).
///
/// Internally the solve is the one of the module docs (e^{−iωt}, y down):
/// φ_proj = M·conj(φ) for sway, M²·conj(φ) for roll.
#[derive(Debug, Clone, PartialEq)]
pub struct LateralWithPotentials {
    /// The coefficients about the waterline, as [`lateral_mapped`].
    pub coefficients: LateralCoefficients,
    /// φ₂ per unit sway velocity on the port half contour.
    pub sway_potential: ContourPotential,
    /// φ₄ per unit roll angular velocity about the axis at
    /// `roll_axis_z_m`, m² per (rad/s).
    pub roll_potential: ContourPotential,
    /// Height of the roll potential's axis above the waterline, m (0).
    pub roll_axis_z_m: f64,
}

/// As [`lateral`], and the sway and roll radiation potentials on the
/// Lewis contour ([`LateralWithPotentials`] for the conventions).
///
/// * `form` — a valid Lewis form
/// * `xi` — ξ = ω²B/(2g), dimensionless, [`XI_MIN`] ..= [`XI_MAX`]
/// * `beam_m` — waterline beam B, m, finite and > 0 (the scale of the
///   contour and the potentials)
/// * `g_m_s2` — gravity, m/s², finite and > 0 (only validated: at fixed ξ
///   and B the potentials per unit velocity do not depend on g)
///
/// Errors: those of [`lateral`]; [`SectionError::NotFinite`] /
/// [`SectionError::OutOfRange`] for `beam_m`, `g_m_s2`.
pub fn lateral_with_potentials(
    form: &LewisForm,
    xi: f64,
    beam_m: f64,
    g_m_s2: f64,
) -> Result<LateralWithPotentials, SectionError> {
    validate(form, xi)?;
    check_beam_g(beam_m, g_m_s2)?;
    with_potentials(
        &MappedLateral::unchecked(&ConformalForm::from_lewis(form)),
        xi,
        beam_m,
        &|| lewis_name(form),
    )
}

/// As [`lateral_mapped`], and the sway and roll radiation potentials on
/// the mapped contour ([`LateralWithPotentials`] for the conventions).
///
/// * `form`, `xi` — as for [`lateral_mapped`]
/// * `beam_m`, `g_m_s2` — as for [`lateral_with_potentials`]
///
/// Errors: those of [`lateral_mapped`]; [`SectionError::NotFinite`] /
/// [`SectionError::OutOfRange`] for `beam_m`, `g_m_s2`.
pub fn lateral_mapped_with_potentials(
    form: &ConformalForm,
    xi: f64,
    beam_m: f64,
    g_m_s2: f64,
) -> Result<LateralWithPotentials, SectionError> {
    validate_xi(xi)?;
    form.validate()?;
    check_beam_g(beam_m, g_m_s2)?;
    with_potentials(&MappedLateral::unchecked(form), xi, beam_m, &|| {
        mapped_name(form)
    })
}

fn check_beam_g(beam_m: f64, g_m_s2: f64) -> Result<(), SectionError> {
    for (what, v) in [("beam_m", beam_m), ("g_m_s2", g_m_s2)] {
        if !v.is_finite() {
            return Err(SectionError::NotFinite { what, value: v });
        }
        if v <= 0.0 {
            return Err(SectionError::OutOfRange {
                what,
                value: v,
                min: f64::MIN_POSITIVE,
                max: f64::INFINITY,
            });
        }
    }
    Ok(())
}

/// The solve with potentials of a validated form, scaled to `beam_m`.
fn with_potentials(
    prepared: &MappedLateral,
    xi: f64,
    beam_m: f64,
    describe: &dyn Fn() -> (String, String),
) -> Result<LateralWithPotentials, SectionError> {
    let form = &prepared.form;
    let (result, pots) = solve_with(prepared, xi, describe, true)?;
    let Some((lev, [phi2, phi4])) = pots else {
        return Err(SectionError::NoConvergence {
            what: "lateral multipole potentials",
            detail: "the converged solve returned no potentials".into(),
        });
    };
    let m = beam_m / (2.0 * form.half_beam());
    let series = ContourSeries::new(form);
    let rows = 2 * lev.nhat;
    let n = lev.np;
    let mut sway = ContourPotential {
        points_m: Vec::with_capacity(n),
        normals: Vec::with_capacity(n),
        lengths_m: Vec::with_capacity(n),
        potential_m: Vec::with_capacity(n),
    };
    let mut roll_phi = Vec::with_capacity(n);
    // Gauss nodes in increasing ψ: waterline → keel.
    for (((&[_, _, wt], trig), p2), p4) in lev
        .nodes
        .iter()
        .zip(lev.odd_trig.chunks_exact(rows))
        .zip(&phi2)
        .zip(&phi4)
    {
        let ((x, y), (xd, yd)) = series.at(trig);
        let len = xd.hypot(yd);
        // Internal n ds = (y′, −x′) dψ (y down) → project (n_y, n_z) =
        // (y′, x′)/|Z′|.
        sway.points_m.push((m * x, -m * y));
        sway.normals.push((yd / len, xd / len));
        sway.lengths_m.push(m * len * wt);
        // e^{−iωt} → e^{+iωt}: conjugate; φ scales with M (sway), M² (roll).
        sway.potential_m.push(p2.conj() * m);
        roll_phi.push(p4.conj() * (m * m));
    }
    let roll = ContourPotential {
        potential_m: roll_phi,
        ..sway.clone()
    };
    Ok(LateralWithPotentials {
        coefficients: result.coefficients,
        sway_potential: sway,
        roll_potential: roll,
        roll_axis_z_m: 0.0,
    })
}

/// Closed-form limits ξ → ∞ (φ = 0 on the free surface) and ξ → 0 (sway,
/// rigid lid) of a Lewis form; see the module docs.
///
/// Errors: [`SectionError::InvalidLewisForm`] for hand-made invalid forms.
pub fn lateral_infinite_frequency(form: &LewisForm) -> Result<LateralLimits, SectionError> {
    validate_form(form)?;
    Ok(limits(&ConformalForm::from_lewis(form)))
}

/// Sway, roll and coupling coefficients about the waterline of an
/// N-parameter conformal section Z(ζ) = ζ + Σ_{n=1}^{N} a_{2n−1}
/// ζ^{−(2n−1)} ([`ConformalForm`]) at ξ = ω²B/(2g) = K·b, deep water
/// (b = [`ConformalForm::half_beam`], B = 2bM in metres). The method is
/// the one of the module docs with the wave-free operator
/// T\[f\] = f − iK(I₀ − Σ_n (2n−1) a_{2n−1} I_{2n}).
///
/// * `form` — 1 ≤ N ≤ [`MAX_COEFFICIENTS`] finite coefficients with b > 0
///   and draught > 0 ([`ConformalForm::validate`]); the method also
///   assumes an admissible mapping (y ≥ 0 on the contour, dZ/dζ ≠ 0 for
///   |ζ| > 1), which `validate` does not check
/// * `xi` — ξ, dimensionless, [`XI_MIN`] ..= [`XI_MAX`]
///
/// Errors: [`SectionError::NotFinite`], [`SectionError::OutOfRange`] (ξ or
/// N), [`SectionError::InvalidContour`] (b or draught ≤ 0),
/// [`SectionError::NoConvergence`].
pub fn lateral_mapped(form: &ConformalForm, xi: f64) -> Result<LateralCoefficients, SectionError> {
    Ok(lateral_mapped_detailed(form, xi)?.coefficients)
}

/// As [`lateral_mapped`], with diagnostics.
pub fn lateral_mapped_detailed(
    form: &ConformalForm,
    xi: f64,
) -> Result<MultipoleLateral, SectionError> {
    validate_xi(xi)?;
    form.validate()?;
    solve(form, xi, &|| mapped_name(form))
}

/// Closed-form limits ξ → ∞ (φ = 0 on the free surface) and ξ → 0 (sway,
/// rigid lid) of an N-parameter conformal section (module docs, "Limits
/// in closed form"; they assume y ≥ 0 on the contour).
///
/// * `form` — as for [`lateral_mapped`]
///
/// Errors: those of [`ConformalForm::validate`].
pub fn lateral_mapped_infinite_frequency(
    form: &ConformalForm,
) -> Result<LateralLimits, SectionError> {
    form.validate()?;
    Ok(limits(form))
}

/// The closed-form limits of a validated form (module docs).
fn limits(form: &ConformalForm) -> LateralLimits {
    let a = &form.coefficients;
    let b = form.half_beam();
    // y(ψ) = Σ_k β_k sin(m_k ψ), m_k = 2k − 1: β_1 = 1 − a1, β_k = −a_{2k−1}.
    let beta = |k: usize| if k == 0 { 1.0 - a[0] } else { -a[k] };
    let m = |k: usize| (2 * k + 1) as f64;
    // S(p, q) = Σ_{n even ≥ 2} n/((n² − p²)(n² − q²)) for odd p, q.
    let harmonic = |p: f64, squares: bool| {
        let mut s = 0.0;
        let mut o = 1.0;
        while o < p {
            s += if squares { 1.0 / (o * o) } else { 1.0 / o };
            o += 2.0;
        }
        s
    };
    let g = |p: f64| -2.0 * harmonic(p, false) - 1.0 / p;
    let pair_sum = |p: f64, q: f64| {
        if p == q {
            (2.0 * harmonic(p, true) + 1.0 / (p * p)) / (4.0 * p)
        } else {
            (g(p) - g(q)) / (2.0 * (p * p - q * q))
        }
    };
    let n = a.len();
    let mut a22 = 0.0;
    let mut a22_0 = 0.0;
    for k in 0..n {
        a22_0 += m(k) * beta(k) * beta(k);
        for l in 0..n {
            a22 += m(k) * beta(k) * m(l) * beta(l) * pair_sum(m(k), m(l));
        }
    }
    a22 *= 8.0 / PI;
    a22_0 *= 0.5 * PI;
    // ½|Z|² = const + Σ_{d = 2, 4, …, 2N} R_d cos dψ; the even-n cosine
    // coefficients of |y| are A_n = −(4/π) Σ_k m_k β_k/(n² − m_k²).
    let (mut a24, mut a44) = (0.0, 0.0);
    for h in 1..=n {
        let d = 2.0 * h as f64;
        let r = harmonic_of_modulus(a, h);
        let coef_a = -4.0 / PI
            * (0..n)
                .map(|k| m(k) * beta(k) / (d * d - m(k) * m(k)))
                .sum::<f64>();
        a24 += d * coef_a * r;
        a44 += d * r * r;
    }
    a24 *= 0.5 * PI;
    a44 *= 0.5 * PI;
    LateralLimits {
        a22_over_rho_b2: a22 / (4.0 * b * b),
        a24_over_rho_b3: a24 / (8.0 * b.powi(3)),
        a44_over_rho_b4: a44 / (16.0 * b.powi(4)),
        a22_zero_frequency_over_rho_b2: a22_0 / (4.0 * b * b),
    }
}

/// R_{2h} = a_{2h−1} + Σ_i a_{2i−1} a_{2i−1+2h}: the coefficient of
/// cos 2hψ in ½|Z(e^{iψ})|² (h ≥ 1; zero for h > N).
fn harmonic_of_modulus(a: &[f64], h: usize) -> f64 {
    let mut r = a.get(h - 1).copied().unwrap_or(0.0);
    for i in 0..a.len() {
        if let Some(other) = a.get(i + h) {
            r += a[i] * other;
        }
    }
    r
}

fn validate_form(form: &LewisForm) -> Result<(), SectionError> {
    if form.defect().is_some() || !form.a1.is_finite() || !form.a3.is_finite() {
        let (sigma_min, sigma_max) = LewisForm::sigma_range(form.h0);
        return Err(SectionError::InvalidLewisForm {
            h0: form.h0,
            sigma: form.sigma,
            sigma_min,
            sigma_max,
        });
    }
    Ok(())
}

fn validate_xi(xi: f64) -> Result<(), SectionError> {
    if !xi.is_finite() {
        return Err(SectionError::NotFinite {
            what: "xi = omega^2 B/(2g)",
            value: xi,
        });
    }
    if !(XI_MIN..=XI_MAX).contains(&xi) {
        return Err(SectionError::OutOfRange {
            what: "xi = omega^2 B/(2g)",
            value: xi,
            min: XI_MIN,
            max: XI_MAX,
        });
    }
    Ok(())
}

fn validate(form: &LewisForm, xi: f64) -> Result<(), SectionError> {
    validate_xi(xi)?;
    validate_form(form)
}

/// Coefficient groups: a form with N coefficients uses the tables of the
/// first group N̂ ≥ max(N, 2); they hold I₀, I₂, …, I_{2N̂} (stride
/// N̂ + 2 planes per column) at 2·nr + 2N̂ + 8 Gauss points (module docs,
/// "Truncation"). The last group is [`MAX_COEFFICIENTS`].
const GROUPS: [usize; 5] = [2, 6, 10, 14, MAX_COEFFICIENTS];

/// The table group of a form with `n` coefficients (1 ..= MAX).
fn group_of(n: usize) -> usize {
    GROUPS
        .iter()
        .position(|&g| g >= n)
        .unwrap_or(GROUPS.len() - 1)
}

/// Form- and frequency-independent tables of one level at its nodes, for
/// forms of up to `nhat` coefficients.
struct Level {
    np: usize,
    nt: usize,
    /// Largest number of mapping coefficients these tables serve.
    nhat: usize,
    /// Planes per column, nhat + 2: f, I₀, I₂, …, I_{2·nhat}.
    nq: usize,
    /// ψ, √w, w per node (ψ increasing).
    nodes: Vec<[f64; 3]>,
    /// Per node, index i·2·nhat + 2r: cos((2r + 1)ψ), sin((2r + 1)ψ) for
    /// r < nhat (the contour of any form in the group without a
    /// trigonometric call per solve).
    odd_trig: Vec<f64>,
    /// Stream planes, index (j·nq + q)·np + i for column j, plane q, node
    /// i: √w·[Im f, Re I₀, Re I₂, …] (column 0, the constant: √w, 0, …).
    stream: Vec<f64>,
    /// Potential planes, same layout: [Re f, Im I₀, Im I₂, …] (zero for
    /// the constant column).
    pot: Vec<f64>,
    /// Per column: moments Σ_i w t_r(ψ_i) (potential plane q) at index
    /// (j·2·nhat + r)·nq + q, rows t_r = cos((2r + 1)ψ) for r < nhat,
    /// then sin(2(r − nhat + 1)ψ).
    moments: Vec<f64>,
}

impl Level {
    fn new(nr: usize, np: usize, nhat: usize) -> Self {
        let nt = NC + nr;
        let nq = nhat + 2;
        let rows = 2 * nhat;
        let nodes = gauss_legendre_quarter(np);
        let mut table_nodes = Vec::with_capacity(np);
        let mut stream = vec![0.0; nt * nq * np];
        let mut pot = vec![0.0; nt * nq * np];
        let mut moments = vec![0.0; nt * rows * nq];
        let mut v = [Complex64::default(); MAX_COEFFICIENTS + 2];
        let mut trig = vec![0.0; rows];
        let mut odd_trig = Vec::with_capacity(np * rows);
        for (i, &(psi, wt)) in nodes.iter().enumerate() {
            let sw = wt.sqrt();
            table_nodes.push([psi, sw, wt]);
            for r in 0..nhat {
                let (s, c) = ((2 * r + 1) as f64 * psi).sin_cos();
                odd_trig.extend([c, s]);
            }
            for (r, t) in trig.iter_mut().enumerate() {
                *t = if r < nhat {
                    ((2 * r + 1) as f64 * psi).sin_cos().1
                } else {
                    (2.0 * (r - nhat + 1) as f64 * psi).sin()
                };
            }
            let zeta = Complex64::from_polar(1.0, psi);
            stream[i] = sw;
            for j in 1..nt {
                basis_column(j, zeta, &mut v[..nq]);
                for (q, vq) in v[..nq].iter().enumerate() {
                    let idx = (j * nq + q) * np + i;
                    let (s, p) = if q == 0 {
                        (vq.im, vq.re)
                    } else {
                        (vq.re, vq.im)
                    };
                    stream[idx] = sw * s;
                    pot[idx] = p;
                    for (r, tv) in trig.iter().enumerate() {
                        moments[(j * rows + r) * nq + q] += wt * tv * p;
                    }
                }
            }
        }
        Self {
            np,
            nt,
            nhat,
            nq,
            nodes: table_nodes,
            odd_trig,
            stream,
            pot,
            moments,
        }
    }
}

/// The tables of level `index` for forms of the coefficient group `group`.
fn level(group: usize, index: usize) -> &'static Level {
    static TABLES: [[OnceLock<Level>; LEVELS.len()]; GROUPS.len()] =
        [const { [const { OnceLock::new() }; LEVELS.len()] }; GROUPS.len()];
    TABLES[group][index].get_or_init(|| {
        let (nr, np) = LEVELS[index];
        let nhat = GROUPS[group];
        Level::new(nr, np + 2 * (nhat - 2), nhat)
    })
}

/// (f, I₀, I₂, …, I_{2(n−2)}) at ζ of basis column `j` ≥ 1 into
/// `out` (length n ≥ 2): 1..=NS the corner functions
/// ζ^{−3}(1 − u)^k ln(1 − u), k = j + 1; then ζ^{−(2m+1)}.
fn basis_column(j: usize, zeta: Complex64, out: &mut [Complex64]) {
    let v = zeta.inv();
    let one = Complex64::new(1.0, 0.0);
    let planes = out.len();
    if j <= NS {
        let k = j + 1;
        let u = v * v;
        let l = (one - u).ln();
        // f t^{−2h} = Σ_i C(k,i)(−1)^i t^{−(3+2h+2i)} ln(1 − t^{−2}); the
        // exponent 3 + 2h + 2i = 2p + 1 with p = 1 + h + i, and
        // ∫_ζ^∞ t^{−(2p+1)} ln(1 − t^{−2}) dt = [(u^p − 1) l − Σ_{q≤p} u^q/q]/(2p).
        let pmax = planes - 1 + k;
        let mut lm = [Complex64::default(); MAX_COEFFICIENTS + 2 + NS + 1];
        let mut sum = Complex64::new(0.0, 0.0);
        let mut uq = Complex64::new(1.0, 0.0);
        for (p, slot) in lm.iter_mut().enumerate().take(pmax + 1).skip(1) {
            uq *= u;
            sum += uq / p as f64;
            *slot = ((uq - 1.0) * l - sum) / (2.0 * p as f64);
        }
        out[0] = v * u * (one - u).powu(k as u32) * l;
        for o in out[1..].iter_mut() {
            *o = Complex64::default();
        }
        let mut binom = 1.0;
        for i in 0..=k {
            let c = if i % 2 == 0 { binom } else { -binom };
            for (h, o) in out[1..].iter_mut().enumerate() {
                *o += c * lm[1 + h + i];
            }
            binom = binom * (k - i) as f64 / (i + 1) as f64;
        }
    } else {
        let m = (j - NS) as u32;
        let n = 2 * m + 1;
        out[0] = v.powu(n);
        out[1] = v.powu(n - 1) / (n - 1) as f64;
        for (h, o) in out[2..].iter_mut().enumerate() {
            let e = n + 2 * h as u32 + 1;
            *o = v.powu(e) / e as f64;
        }
    }
}

/// Values of one truncation: the six non-dimensional coefficients,
/// Haskind Ā₂, Ā₄ (then the dipole's and the near-field ones).
#[derive(Clone, Copy)]
struct Values {
    a22: f64,
    b22: f64,
    a24: f64,
    b24: f64,
    a44: f64,
    b44: f64,
    amp2: f64,
    amp4: f64,
    amp2_near: f64,
    amp2_far: f64,
    amp4_far: f64,
    a24_asym: f64,
    p02: Complex64,
    p04: Complex64,
}

impl Values {
    fn list(&self) -> [f64; 8] {
        [
            self.a22, self.b22, self.a24, self.b24, self.a44, self.b44, self.amp2, self.amp4,
        ]
    }
}

struct Solution {
    values: Vec<Values>,
    residual: [f64; 2],
    /// With `want_potential`: φ₂, φ₄ of the full truncation at the level's
    /// nodes (mapping units, time factor e^{−iωt}).
    potentials: Option<[Vec<Complex64>; 2]>,
}

/// The contour of a form as sums over the tabulated cos((2r+1)ψ),
/// sin((2r+1)ψ) of a node ([`Level`]): the same x, y, dx/dψ, dy/dψ as
/// [`ConformalForm::point_and_tangent`] (checked by a unit test) without
/// its 2N trigonometric calls per node and solve.
struct ContourSeries {
    n: usize,
    /// x = Σ_r px_r cos((2r+1)ψ), y = Σ_r py_r sin((2r+1)ψ),
    /// x′ = Σ_r pxd_r sin((2r+1)ψ), y′ = Σ_r pyd_r cos((2r+1)ψ).
    px: [f64; MAX_COEFFICIENTS],
    py: [f64; MAX_COEFFICIENTS],
    pxd: [f64; MAX_COEFFICIENTS],
    pyd: [f64; MAX_COEFFICIENTS],
}

impl ContourSeries {
    fn new(form: &ConformalForm) -> Self {
        let a = &form.coefficients;
        let mut s = Self {
            n: a.len(),
            px: [0.0; MAX_COEFFICIENTS],
            py: [0.0; MAX_COEFFICIENTS],
            pxd: [0.0; MAX_COEFFICIENTS],
            pyd: [0.0; MAX_COEFFICIENTS],
        };
        for (r, &ar) in a.iter().enumerate() {
            let m = (2 * r + 1) as f64;
            let unit = if r == 0 { 1.0 } else { 0.0 };
            s.px[r] = unit + ar;
            s.py[r] = unit - ar;
            s.pxd[r] = -unit - m * ar;
            s.pyd[r] = if r == 0 { 1.0 - ar } else { -m * ar };
        }
        s
    }

    /// ((x, y), (dx/dψ, dy/dψ)) from a node's [cos ψ, sin ψ, cos 3ψ, …].
    fn at(&self, trig: &[f64]) -> ((f64, f64), (f64, f64)) {
        let (mut x, mut y, mut xd, mut yd) = (0.0, 0.0, 0.0, 0.0);
        for (r, cs) in trig.chunks_exact(2).take(self.n).enumerate() {
            x += self.px[r] * cs[0];
            y += self.py[r] * cs[1];
            xd += self.pxd[r] * cs[1];
            yd += self.pyd[r] * cs[0];
        }
        ((x, y), (xd, yd))
    }
}

/// One level's tables combined for one form (frequency-independent):
/// with c̃ = (1, −a₁, −3a₃, …, −(2N−1)a_{2N−1}) the basis operator is
/// T[f] = f − iK Σ_q c̃_q (plane 1 + q), so per column and node
/// `a1` = Σ_q c̃_q Re(plane 1 + q) of the stream planes (Im T = Im f − K·a1),
/// `p1` = Σ_q c̃_q Im(plane 1 + q) of the potential planes
/// (Re T = Re f + K·p1), the force functionals J = f0 + K·f1, and the
/// contour's x, y, dx/dψ, dy/dψ at the nodes.
#[derive(Debug)]
struct FormLevel {
    a1: Vec<f64>,
    p1: Vec<f64>,
    /// Per column: [f0, f1] of J2 = ∫φ y′ dψ (y′ = Σ_r wc_r cos((2r+1)ψ)).
    f2: Vec<[f64; 2]>,
    /// Per column: [f0, f1] of J4 = ∫φ ½d|Z|²/dψ dψ
    /// (½d|Z|²/dψ = Σ_r ws_r sin(2(r+1)ψ)).
    f4: Vec<[f64; 2]>,
    geom: Vec<((f64, f64), (f64, f64))>,
}

impl FormLevel {
    #[allow(clippy::needless_range_loop)]
    fn new(form: &ConformalForm, lev: &Level) -> Self {
        let (np, nt, nq) = (lev.np, lev.nt, lev.nq);
        let a_coef = &form.coefficients;
        let n = a_coef.len();
        debug_assert!(n <= lev.nhat);
        let mut c = [0.0; MAX_COEFFICIENTS + 1];
        c[0] = 1.0;
        for (h, a) in a_coef.iter().enumerate() {
            c[h + 1] = -((2 * h + 1) as f64) * a;
        }
        let c = &c[..=n];
        let combined = |table: &[f64]| {
            let mut out = vec![0.0; nt * np];
            for (j, col) in out.chunks_exact_mut(np).enumerate() {
                let planes = &table[j * nq * np..(j + 1) * nq * np];
                for (q, cq) in c.iter().enumerate() {
                    for (o, v) in col.iter_mut().zip(&planes[(q + 1) * np..(q + 2) * np]) {
                        *o += cq * v;
                    }
                }
            }
            out
        };
        let mut wc = [0.0; MAX_COEFFICIENTS];
        let mut ws = [0.0; MAX_COEFFICIENTS];
        for r in 0..n {
            wc[r] = if r == 0 {
                1.0 - a_coef[0]
            } else {
                -((2 * r + 1) as f64) * a_coef[r]
            };
            ws[r] = -2.0 * (r + 1) as f64 * harmonic_of_modulus(a_coef, r + 1);
        }
        let rows = 2 * lev.nhat;
        let mut f2 = vec![[0.0; 2]; nt];
        let mut f4 = vec![[0.0; 2]; nt];
        for j in 1..nt {
            let m = &lev.moments[j * rows * nq..(j + 1) * rows * nq];
            let t = |row: usize| {
                let mr = &m[row * nq..(row + 1) * nq];
                [
                    mr[0],
                    c.iter().zip(&mr[1..]).map(|(cq, v)| cq * v).sum::<f64>(),
                ]
            };
            for r in 0..n {
                let (t2, t4) = (t(r), t(lev.nhat + r));
                for e in 0..2 {
                    f2[j][e] += wc[r] * t2[e];
                    f4[j][e] += ws[r] * t4[e];
                }
            }
        }
        let series = ContourSeries::new(form);
        Self {
            a1: combined(&lev.stream),
            p1: combined(&lev.pot),
            f2,
            f4,
            geom: lev
                .odd_trig
                .chunks_exact(rows)
                .map(|trig| series.at(trig))
                .collect(),
        }
    }
}

/// A conformal form prepared for lateral solves at many frequencies (a
/// hull station in a sweep): per truncation level, the form's
/// combinations of the level tables ([`FormLevel`]) are built once, on
/// first use, so that a solve only forms the K-dependent parts. Every
/// lateral multipole solve goes through it ([`lateral_mapped`] builds a
/// transient one), so prepared and one-off results are the same.
#[derive(Debug)]
pub struct MappedLateral {
    form: ConformalForm,
    group: usize,
    levels: Vec<OnceLock<FormLevel>>,
}

impl MappedLateral {
    /// Prepares `form` (validated by [`ConformalForm::validate`]; the
    /// caller is responsible for its being univalent,
    /// [`ConformalForm::defect`]).
    pub fn new(form: &ConformalForm) -> Result<Self, SectionError> {
        form.validate()?;
        Ok(Self::unchecked(form))
    }

    fn unchecked(form: &ConformalForm) -> Self {
        Self {
            form: form.clone(),
            group: group_of(form.coefficients.len()),
            levels: (0..LEVELS.len()).map(|_| OnceLock::new()).collect(),
        }
    }

    /// The prepared form.
    pub fn form(&self) -> &ConformalForm {
        &self.form
    }

    fn form_level(&self, index: usize) -> (&'static Level, &FormLevel) {
        let lev = level(self.group, index);
        (
            lev,
            self.levels[index].get_or_init(|| FormLevel::new(&self.form, lev)),
        )
    }

    /// As [`lateral_mapped`].
    pub fn lateral(&self, xi: f64) -> Result<LateralCoefficients, SectionError> {
        Ok(self.lateral_detailed(xi)?.coefficients)
    }

    /// As [`lateral_mapped_detailed`].
    pub fn lateral_detailed(&self, xi: f64) -> Result<MultipoleLateral, SectionError> {
        validate_xi(xi)?;
        Ok(solve_with(self, xi, &|| mapped_name(&self.form), false)?.0)
    }

    /// As [`lateral_mapped_with_potentials`].
    pub fn lateral_with_potentials(
        &self,
        xi: f64,
        beam_m: f64,
        g_m_s2: f64,
    ) -> Result<LateralWithPotentials, SectionError> {
        validate_xi(xi)?;
        check_beam_g(beam_m, g_m_s2)?;
        with_potentials(self, xi, beam_m, &|| mapped_name(&self.form))
    }
}

#[allow(clippy::needless_range_loop)]
fn sequence(
    form: &ConformalForm,
    k: f64,
    lev: &Level,
    fl: &FormLevel,
    want_potential: bool,
) -> Result<Solution, SectionError> {
    let (np, nt, nq) = (lev.np, lev.nt, lev.nq);
    let a_coef = &form.coefficients;
    let n = a_coef.len();
    debug_assert!(n <= lev.nhat);
    let b = form.half_beam();
    fn column(table: &[f64], j: usize, len: usize) -> &[f64] {
        &table[j * len..(j + 1) * len]
    }
    // Real wave-free matrix (stream function, weighted):
    // Im T = Im f − Σ_q c_q Re(plane 1 + q).
    // (Σ_q c_q Re(plane 1 + q) = k × the form's combination, FormLevel.)
    let mut a = vec![0.0; nt * np];
    for (j, col) in a.chunks_exact_mut(np).enumerate() {
        let p0 = &column(&lev.stream, j, nq * np)[..np];
        for ((o, s0), s1) in col.iter_mut().zip(p0).zip(&fl.a1[j * np..(j + 1) * np]) {
            *o = s0 - k * s1;
        }
    }
    // Force functionals of the columns (J2, J4; FormLevel).
    let f2: Vec<f64> = fl.f2.iter().map(|[f0, f1]| f0 + k * f1).collect();
    let f4: Vec<f64> = fl.f4.iter().map(|[f0, f1]| f0 + k * f1).collect();
    // Source (wave dipole) columns, right-hand sides, source force terms.
    let mut eu = Vec::with_capacity(np);
    let mut ev = Vec::with_capacity(np);
    let mut e2 = Vec::with_capacity(np);
    let mut e4 = Vec::with_capacity(np);
    let mut src_f2 = Complex64::new(0.0, 0.0);
    let mut src_f4 = Complex64::new(0.0, 0.0);
    // Haskind: gw = ∂φ₀/∂n ds/dψ·w at the nodes, φ₀ = e^{−Ky} sin Kx.
    let mut gw = Vec::with_capacity(np);
    let mut src_h = Complex64::new(0.0, 0.0);
    let (mut fk2, mut fk4) = (0.0, 0.0);
    let mut pot_src = Vec::with_capacity(if want_potential { np } else { 0 });
    for (&[_, sw, wt], &((x, y), (xd, yd))) in lev.nodes.iter().zip(&fl.geom) {
        let z = Complex64::new(x, y);
        let sfun = wave_principal_value(Complex64::new(-k * y, k * x));
        let inv = z.inv() / k;
        // D̃ = iS − 1/(KZ); wave part −iπ e^{−Ky} sin Kx (stream iπ e^{−Ky} cos Kx).
        let d = Complex64::new(-sfun.im - inv.re, sfun.re - inv.im);
        let ew = Complex64::from_polar((-k * y).exp(), k * x);
        eu.push(sw * d.im);
        ev.push(sw * PI * ew.re);
        e2.push(sw * y);
        e4.push(sw * 0.5 * z.norm_sqr());
        let pot = Complex64::new(d.re, -PI * ew.im);
        if want_potential {
            pot_src.push(pot);
        }
        // ½ d|Z|²/dψ.
        let hz = x * xd + y * yd;
        src_f2 += pot * (wt * yd);
        src_f4 += pot * (wt * hz);
        // n ds = (y′, −x′) dψ; ∂φ₀/∂x = K e^{−Ky} cos Kx, ∂φ₀/∂y = −Kφ₀.
        let g = wt * k * (ew.re * yd + ew.im * xd);
        gw.push(g);
        src_h += pot * g;
        fk2 += wt * ew.im * yd;
        fk4 += wt * ew.im * hz;
    }
    // Haskind functional of the columns: Σ_i gw_i Re T[f_j](ψ_i).
    let mut fh = vec![0.0; nt];
    let mut re_t = vec![0.0; np];
    // With `want_potential`, Re T[f_j] at the nodes, column j at j·np.
    let mut re_t_all = if want_potential {
        vec![0.0; nt * np]
    } else {
        Vec::new()
    };
    for (j, h) in fh.iter_mut().enumerate().skip(1) {
        let p0 = &column(&lev.pot, j, nq * np)[..np];
        for ((o, q0), q1) in re_t.iter_mut().zip(p0).zip(&fl.p1[j * np..(j + 1) * np]) {
            *o = q0 + k * q1;
        }
        *h = re_t.iter().zip(&gw).map(|(p, g)| p * g).sum();
        if want_potential {
            re_t_all[j * np..(j + 1) * np].copy_from_slice(&re_t);
        }
    }
    // Householder QR of a, applied to eu, ev, e2, e4.
    let mut diag = vec![0.0; nt];
    for j in 0..nt {
        let (done, rest) = a.split_at_mut((j + 1) * np);
        let hv = &mut done[j * np + j..];
        let norm = dot4(hv, hv).sqrt();
        if !(norm.is_finite() && norm > 1e-300) {
            return Err(SectionError::NoConvergence {
                what: "lateral multipole least squares",
                detail: format!("basis column {} is numerically zero", j + 1),
            });
        }
        let alpha = if hv[0] > 0.0 { -norm } else { norm };
        hv[0] -= alpha;
        let vtv = dot4(hv, hv);
        let beta = 2.0 / vtv;
        // the remaining basis columns four at a time, vectorised dot
        // products (the heave side's kernel)
        reflect_columns(hv, beta, rest, np, j);
        let reflect = |col: &mut [f64]| {
            let f = beta * dot4(hv, col);
            for (c, p) in col.iter_mut().zip(hv.iter()) {
                *c -= f * p;
            }
        };
        reflect(&mut eu[j..]);
        reflect(&mut ev[j..]);
        reflect(&mut e2[j..]);
        reflect(&mut e4[j..]);
        diag[j] = alpha;
    }
    // y = R^{−T} f (forward substitution) for both functionals.
    let forward = |f: &[f64]| {
        let mut y = vec![0.0; nt];
        for i in 0..nt {
            let col = &a[i * np..i * np + i];
            let acc = f[i] - col.iter().zip(&y).map(|(r, yl)| r * yl).sum::<f64>();
            y[i] = acc / diag[i];
        }
        y
    };
    let y2 = forward(&f2);
    let y4 = forward(&f4);
    let yh = forward(&fh);
    // Tail sums over rows > r.
    let (mut uu, mut vv) = (0.0, 0.0);
    let (mut ux2, mut vx2, mut ux4, mut vx4) = (0.0, 0.0, 0.0, 0.0);
    for r in 0..np {
        uu += eu[r] * eu[r];
        vv += ev[r] * ev[r];
        ux2 += eu[r] * e2[r];
        vx2 += ev[r] * e2[r];
        ux4 += eu[r] * e4[r];
        vx4 += ev[r] * e4[r];
    }
    // Head sums Σ_{l ≤ r} y[l]·(column)[l] for y ∈ {y2, y4} × columns {u, v, x2, x4}.
    let mut h = [[0.0; 4]; 3];
    let mut values = Vec::with_capacity(nt);
    let mut last_p0 = [Complex64::new(0.0, 0.0); 2];
    for r in 0..nt {
        uu -= eu[r] * eu[r];
        vv -= ev[r] * ev[r];
        ux2 -= eu[r] * e2[r];
        vx2 -= ev[r] * e2[r];
        ux4 -= eu[r] * e4[r];
        vx4 -= ev[r] * e4[r];
        for (hh, yy) in h.iter_mut().zip([&y2, &y4, &yh]) {
            hh[0] += yy[r] * eu[r];
            hh[1] += yy[r] * ev[r];
            hh[2] += yy[r] * e2[r];
            hh[3] += yy[r] * e4[r];
        }
        let den = uu + vv;
        let p02 = Complex64::new(ux2 / den, -vx2 / den);
        let p04 = Complex64::new(ux4 / den, -vx4 / den);
        // Σ p_m J_m for right-hand side x with source p0 = α + iβ and
        // functional row hh: Re hh·(x − αu + βv), Im hh·(−αv − βu).
        let multi = |hh: &[f64; 4], xs: usize, p0: Complex64| {
            Complex64::new(
                hh[xs] - p0.re * hh[0] + p0.im * hh[1],
                -p0.re * hh[1] - p0.im * hh[0],
            )
        };
        // J_ij: functional i (row of h), solution j.
        let j22 = p02 * src_f2 + multi(&h[0], 2, p02);
        let j42 = p02 * src_f4 + multi(&h[1], 2, p02);
        let j24 = p04 * src_f2 + multi(&h[0], 3, p04);
        let j44 = p04 * src_f4 + multi(&h[1], 3, p04);
        let j_c = 0.5 * (j42 + j24);
        // Haskind integrals over the whole contour: π p₀ up to sign.
        let h2 = 2.0 * (p02 * src_h + multi(&h[2], 2, p02) - fk2);
        let h4 = 2.0 * (p04 * src_h + multi(&h[2], 3, p04) - fk4);
        let (s2, s3, s4) = (2.0 * b * b, 4.0 * b.powi(3), 8.0 * b.powi(4));
        let sign4 = if (h4 * h2.conj()).re < 0.0 { -1.0 } else { 1.0 };
        let far_sign4 = if (p04 * p02.conj()).re < 0.0 {
            -1.0
        } else {
            1.0
        };
        let b22 = -j22.im / s2;
        values.push(Values {
            a22: -j22.re / s2,
            b22,
            a24: -j_c.re / s3,
            b24: -j_c.im / s3,
            a44: -j44.re / s4,
            b44: -j44.im / s4,
            amp2: k * h2.norm(),
            amp4: sign4 * k * h4.norm() / b,
            amp2_far: PI * k * p02.norm(),
            amp4_far: far_sign4 * PI * k * p04.norm() / b,
            amp2_near: 2.0 * b * k * b22.max(0.0).sqrt(),
            a24_asym: (j42.re - j24.re).abs() / s3,
            p02,
            p04,
        });
        last_p0 = [p02, p04];
    }
    // Residuals of the two stream-function conditions (rows ≥ nt of Qᵀ(rhs − p0 s)).
    let mut residual = [0.0; 2];
    for (res, (xs, p0)) in residual
        .iter_mut()
        .zip([(&e2, last_p0[0]), (&e4, last_p0[1])])
    {
        let rr: f64 = (nt..np)
            .map(|r| {
                let re = xs[r] - p0.re * eu[r] + p0.im * ev[r];
                let im = -p0.re * ev[r] - p0.im * eu[r];
                re * re + im * im
            })
            .sum();
        *res = (rr / FRAC_PI_2).sqrt();
    }
    residual[0] /= b;
    residual[1] /= b * b;
    // Potentials of the full truncation: p = R⁻¹ Qᵀ(x − p₀ s) by back
    // substitution (real and imaginary parts, R[i][j] = a[j·np + i]), then
    // φ = p₀ φ_w + Σ_j p_j Re T[f_j] at the nodes.
    let potentials = want_potential.then(|| {
        [(&e2, last_p0[0]), (&e4, last_p0[1])].map(|(xs, p0)| {
            let mut p = vec![Complex64::new(0.0, 0.0); nt];
            for i in (0..nt).rev() {
                let mut acc = Complex64::new(
                    xs[i] - p0.re * eu[i] + p0.im * ev[i],
                    -p0.re * ev[i] - p0.im * eu[i],
                );
                for (jj, pj) in p.iter().enumerate().skip(i + 1) {
                    acc -= a[jj * np + i] * pj;
                }
                p[i] = acc / diag[i];
            }
            let mut phi: Vec<Complex64> = pot_src.iter().map(|s| p0 * s).collect();
            for (j, pj) in p.iter().enumerate().skip(1) {
                for (f, r) in phi.iter_mut().zip(&re_t_all[j * np..(j + 1) * np]) {
                    *f += pj * r;
                }
            }
            phi
        })
    });
    Ok(Solution {
        values,
        residual,
        potentials,
    })
}

/// Names of the checked quantities, in the order of `Values::list`, and the
/// far-/near-field consistency check last.
const QUANTITIES: [&str; 9] = [
    "a22/(rho B^2)",
    "b22/(rho B^2 omega)",
    "a24/(rho B^3)",
    "b24/(rho B^3 omega)",
    "a44/(rho B^4)",
    "b44/(rho B^4 omega)",
    "Haskind sway A-bar",
    "Haskind roll A-bar",
    "Haskind vs far-field (near-field above xi = 10) sway A-bar",
];

/// The level loop for a validated form; `describe` names the form (and
/// adds a note at the end) in the no-convergence error.
fn solve(
    form: &ConformalForm,
    xi: f64,
    describe: &dyn Fn() -> (String, String),
) -> Result<MultipoleLateral, SectionError> {
    Ok(solve_with(&MappedLateral::unchecked(form), xi, describe, false)?.0)
}

/// The converged level's node potentials φ₂, φ₄ (see `Solution`).
type NodePotentials = (&'static Level, [Vec<Complex64>; 2]);

/// [`solve`], and with `want_potential` the potentials of the converged
/// truncation.
fn solve_with(
    prepared: &MappedLateral,
    xi: f64,
    describe: &dyn Fn() -> (String, String),
    want_potential: bool,
) -> Result<(MultipoleLateral, Option<NodePotentials>), SectionError> {
    let form = &prepared.form;
    let b = form.half_beam();
    let k = xi / b;
    let mut last_change = f64::NAN;
    let mut last_worst = QUANTITIES[0];
    let short = xi > XI_NEAR_FIELD;
    for index in 0..LEVELS.len() {
        let (lev, fl) = prepared.form_level(index);
        let sol = sequence(form, k, lev, fl, want_potential)?;
        let nt = lev.nt;
        let fine = sol.values[nt - 1];
        let fl = fine.list();
        let mut change = 0.0f64;
        let mut worst = 0;
        for coarse in &sol.values[nt - 1 - DELTA_N..nt - 1] {
            for (q, (f, c)) in fl.iter().zip(coarse.list()).enumerate() {
                // Above XI_NEAR_FIELD the Haskind Ā are only checked
                // against the near-field ones (module docs).
                if short && q >= 6 {
                    continue;
                }
                let d = (f - c).abs() / f.abs().max(1.0);
                if d > change {
                    change = d;
                    worst = q;
                }
            }
        }
        // Independent check: the Haskind Ā₂ against the dipole coefficient
        // (ξ ≤ XI_NEAR_FIELD) or the near-field Ā₂ (above), within
        // FAR_FIELD_TOLERANCE (scaled to TOLERANCE here).
        let other = if short { fine.amp2_near } else { fine.amp2_far };
        let d = (fine.amp2 - other).abs() / fine.amp2.max(1.0) * (TOLERANCE / FAR_FIELD_TOLERANCE);
        if d > change {
            change = d;
            worst = QUANTITIES.len() - 1;
        }
        last_worst = QUANTITIES[worst];
        last_change = change;
        if !fl.iter().all(|v| v.is_finite()) {
            break;
        }
        if change < TOLERANCE {
            let result = finish(xi, lev, &sol);
            return Ok((result, sol.potentials.map(|p| (lev, p))));
        }
    }
    let (name, note) = describe();
    Err(SectionError::NoConvergence {
        what: "lateral multipole series",
        detail: format!(
            "{name}, xi = {}: {last_worst} changes by {} > {TOLERANCE:e} at {} terms{note}",
            crate::error::num(xi),
            crate::error::num(last_change),
            MAX_TERMS,
        ),
    })
}

fn finish(xi: f64, lev: &Level, sol: &Solution) -> MultipoleLateral {
    let v = sol.values[lev.nt - 1];
    // Energy: b22/(ρB²ω) = Ā₂²/(4ξ²), b44/(ρB⁴ω) = Ā₄²/(16ξ²).
    let defect = |b_nd: f64, expected: f64| {
        if expected > 1e-12 {
            (b_nd - expected).abs() / expected
        } else {
            b_nd.abs()
        }
    };
    let amp4_near = 4.0 * xi * v.b44.max(0.0).sqrt() * v.amp4.signum();
    let ratio = v.p04 / v.p02;
    let phase = if ratio.norm() > 0.0 {
        ratio.im.abs() / ratio.norm()
    } else {
        0.0
    };
    let clamp = |x: f64| if x.abs() < 1e-300 { 0.0 } else { x };
    let short = xi > XI_NEAR_FIELD;
    MultipoleLateral {
        coefficients: LateralCoefficients {
            xi,
            roll_axis_z_over_b: 0.0,
            a22_over_rho_b2: v.a22,
            b22_over_rho_b2_omega: v.b22.max(0.0),
            a24_over_rho_b3: clamp(v.a24),
            b24_over_rho_b3_omega: clamp(v.b24),
            a44_over_rho_b4: clamp(v.a44),
            b44_over_rho_b4_omega: v.b44.max(0.0),
            sway_amplitude_ratio: if short { v.amp2_near } else { v.amp2 },
            roll_amplitude_ratio: clamp(if short { amp4_near } else { v.amp4 }),
        },
        terms: lev.nt,
        sway_amplitude_ratio_far_field: v.amp2_far,
        roll_amplitude_ratio_far_field: clamp(v.amp4_far),
        sway_amplitude_ratio_near_field: v.amp2_near,
        roll_amplitude_ratio_near_field: amp4_near,
        sway_energy_defect: defect(v.b22, v.amp2 * v.amp2 / (4.0 * xi * xi)),
        roll_energy_defect: defect(v.b44, v.amp4 * v.amp4 / (16.0 * xi * xi)),
        coupling_asymmetry: v.a24_asym,
        wave_phase_defect: phase,
        sway_residual_rms: sol.residual[0],
        roll_residual_rms: sol.residual[1],
    }
}

/// Gauss–Legendre nodes (ψ, weight) on (0, π/2), increasing ψ.
fn gauss_legendre_quarter(n: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut d = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for kk in 2..=n {
                let p2 = ((2 * kk - 1) as f64 * x * p1 - (kk - 1) as f64 * p0) / kk as f64;
                p0 = p1;
                p1 = p2;
            }
            d = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / d;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        let w = 2.0 / ((1.0 - x * x) * d * d);
        out.push((FRAC_PI_2 * 0.5 * (x + 1.0), FRAC_PI_2 * 0.5 * w));
    }
    out.sort_by(|p, q| p.0.total_cmp(&q.0));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed-form I_j of every basis column are antiderivatives:
    /// dI_j/dζ = −f ζ^{−j} (central difference off the unit circle), for
    /// every j = 0, 2, …, 2·MAX_COEFFICIENTS.
    #[test]
    fn basis_integrals_are_antiderivatives() {
        let nq = MAX_COEFFICIENTS + 2;
        let mut vp = vec![Complex64::default(); nq];
        let mut vm = vp.clone();
        let mut v = vp.clone();
        for j in 1..NC + 4 {
            for zeta in [Complex64::new(1.3, 0.4), Complex64::from_polar(1.1, 1.2)] {
                let h = 1e-5;
                basis_column(j, zeta + h, &mut vp);
                basis_column(j, zeta - h, &mut vm);
                basis_column(j, zeta, &mut v);
                for slot in 1..nq {
                    let n = 2 * (slot as i32 - 1);
                    let d = (vp[slot] - vm[slot]) / (2.0 * h);
                    let expect = -v[0] * zeta.powi(-n);
                    assert!(
                        (d - expect).norm() < 1e-7 * (1.0 + expect.norm()),
                        "column {j} I{n}: {d} vs {expect}"
                    );
                }
            }
        }
    }

    /// The tabulated contour of the solver equals
    /// `ConformalForm::point_and_tangent` at every node of a level.
    #[test]
    fn tabulated_contour_is_point_and_tangent() {
        let form = ConformalForm {
            coefficients: vec![0.25, -0.15, -0.02, 1.0 / 56.0, 0.0, -1.0 / 176.0],
        };
        let lev = level(group_of(6), 0);
        let series = ContourSeries::new(&form);
        for (node, trig) in lev
            .nodes
            .iter()
            .zip(lev.odd_trig.chunks_exact(2 * lev.nhat))
        {
            let ((x, y), (xd, yd)) = series.at(trig);
            let ((x0, y0), (xd0, yd0)) = form.point_and_tangent(node[0]);
            for (u, v) in [(x, x0), (y, y0), (xd, xd0), (yd, yd0)] {
                assert!((u - v).abs() < 1e-14, "psi {}: {u} vs {v}", node[0]);
            }
        }
    }

    /// The contour (from `ConformalForm::point_and_tangent`) and the
    /// moment rows of the force functionals describe the same
    /// y′(ψ) and ½ d|Z|²/dψ: the Fourier forms with wc, ws equal the
    /// direct ones at arbitrary ψ.
    #[test]
    fn fourier_forms_of_the_contour_derivatives() {
        let form = ConformalForm {
            coefficients: vec![0.21, -0.05, 0.013, -0.004, 0.002, 0.0007],
        };
        let a = &form.coefficients;
        for psi in [0.1, 0.7, 1.3] {
            let ((x, y), (xd, yd)) = form.point_and_tangent(psi);
            let mut y_f = 0.0;
            let mut h_f = 0.0;
            let mut half_mod = 0.0;
            for r in 0..a.len() {
                let wc = if r == 0 {
                    1.0 - a[0]
                } else {
                    -((2 * r + 1) as f64) * a[r]
                };
                y_f += wc * ((2 * r + 1) as f64 * psi).cos();
                let rr = harmonic_of_modulus(a, r + 1);
                h_f += -2.0 * (r + 1) as f64 * rr * (2.0 * (r + 1) as f64 * psi).sin();
                half_mod += rr * (2.0 * (r + 1) as f64 * psi).cos();
            }
            assert!((y_f - yd).abs() < 1e-14, "y' {y_f} vs {yd}");
            assert!((h_f - (x * xd + y * yd)).abs() < 1e-14);
            // ½|Z|² − Σ R_d cos dψ is the constant ½(1 + Σ a²).
            let c = 0.5 * (1.0 + a.iter().map(|v| v * v).sum::<f64>());
            assert!((0.5 * (x * x + y * y) - half_mod - c).abs() < 1e-14);
        }
    }
}
