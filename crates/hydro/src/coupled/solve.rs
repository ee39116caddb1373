//! Assembly and solution of the coupled heave–pitch equations of ordinary
//! strip theory with forward speed (Salvesen, Tuck & Faltinsen 1970, Table 1;
//! Journée & Adegeest 2003, SEAWAY theoretical manual §5).

use nalgebra::{Matrix2, Vector2};
use num_complex::Complex64;

use super::excitation::{
    contour_decay, diffraction_decay, diffraction_weights_from_decay, wave_kernels_with_decay,
    weighted_potential_sum,
};
use super::model::StripModel;
use super::provider::{
    GridSample, SectionCache, SectionHydro, SectionProvider, interpolate_potential_n,
    lagrange_stencil,
};
use crate::error::HydroError;
use std::collections::HashMap;
use std::sync::Arc;

/// How the diffraction part of the wave-exciting force is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum ExcitationModel {
    /// STF (1970): diffraction from the 2D heave radiation potential by
    /// Green's theorem (needs [`SectionHydro::potential`]; an error at a
    /// station without it).
    #[default]
    Stf,
    /// Relative motion: h3 = (iωe a33 + b33) w*, w* the vertical orbital
    /// velocity with each section's Smith factor K_FK/B. Needs no potential.
    RelativeMotion,
    /// Froude–Krylov only (no diffraction), for comparison with the seed.
    FroudeKrylovOnly,
}

/// Which form of the speed-dependent sectional hydromechanical load is used
/// (Journée & Adegeest 2003, SEAWAY theoretical manual §5: "ordinary" and
/// "modified" strip theory). Both have the same sectional coefficients
/// a(x), b(x) and the same zero-speed limit; they differ in whether the
/// sectional damping sits inside the substantial derivative
/// D/Dt = iωe − U∂/∂x (sectional force on the hull, w the vertical velocity
/// of the section relative to the water):
///
/// ```text
/// modified: f = −D/Dt[(a + b/(iωe)) w]     (Salvesen, Tuck & Faltinsen 1970; Tasai, Söding 1969)
/// ordinary: f = −D/Dt[a w] − b w           (Korvin-Kroukovsky & Jacobs 1957; Gerritsma & Beukelman 1967)
/// ```
///
/// Integrated over the length (no transom) the heave force and the coupling
/// coefficients A33, B33, A35, B35 are the same; the pitch terms differ:
///
/// ```text
///          modified (STF Table 1)             ordinary
/// A53   −∫xa + (U/ωe²)B⁰                      −∫xa
/// B53   −∫xb − U A⁰                           −∫xb − U A⁰
/// A55   ∫x²a + (U²/ωe²)A⁰                     ∫x²a + (U²/ωe²)A⁰ + (U/ωe²)∫xb
/// B55   ∫x²b + (U²/ωe²)B⁰                     ∫x²b
/// ```
///
/// and the speed term of the diffraction pitch moment is −(U/(iωe))∫h3 dx
/// (modified) or −(U/(iωe))∫h3ᵃ dx (ordinary), h3ᵃ the added-mass part of
/// h3 (from Re ψ3 in the STF form, iωe a w* in the relative-motion form).
/// In the transom end terms the ordinary theory keeps only the a_A terms.
/// The same coefficients (both theories, and both sets of transom terms)
/// are tabulated by Pérez Arribas & Clemente Fernández (2006), "Strip
/// theories applied to the vertical motions of high speed crafts", Ocean
/// Engineering 33, Tables 1 and 2 ("original" = ordinary); every entry
/// here was also re-derived from the two sectional operators above.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum StripTheory {
    /// Damping inside the substantial derivative: Salvesen, Tuck &
    /// Faltinsen (1970) Table 1, SEAWAY's "modified strip theory" (default;
    /// the matrices satisfy the Timman–Newman relation A35 − A53 =
    /// −2U B⁰/ωe² under way).
    #[default]
    Modified,
    /// Damping outside it: the "ordinary" strip theory of Korvin-Kroukovsky
    /// & Jacobs (1957) / Gerritsma & Beukelman (1967).
    Ordinary,
}

/// Options of the coupled solver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoupledOptions {
    /// Diffraction model (default STF).
    pub excitation: ExcitationModel,
    /// Include the speed-dependent terms (U/ωe², U A⁰, …) of STF. `false`
    /// gives the zero-speed coefficients at ωe (for tests and comparison).
    pub speed_terms: bool,
    /// Include STF's transom end terms at the aft station (default `false`;
    /// they vanish anyway when the aft station is degenerate, as on a Wigley
    /// hull).
    pub transom_terms: bool,
    /// Smallest admissible |ωe|·√(L/g), dimensionless, > 0 (default
    /// [`DEFAULT_MIN_OMEGA_E_NONDIM`] = 0.02; the reasons for that value are
    /// given there). Wave conditions with a smaller encounter frequency are
    /// not solved; they are listed in [`CoupledResponse::skipped`] with
    /// [`HydroError::EncounterFrequency`].
    pub min_omega_e_nondim: f64,
    /// When a section solve fails at some |ωe| (e.g. ξ beyond the solver's
    /// range in short head waves at speed), list the conditions at that
    /// |ωe| in [`CoupledResponse::skipped`] with the error instead of
    /// failing the whole sweep (default `true`).
    pub skip_failed_sections: bool,
    /// How the section coefficients are sampled in frequency.
    pub sampling: SectionSampling,
    /// Ordinary or modified (STF, default) strip theory.
    pub strip_theory: StripTheory,
    /// Add the moment of the longitudinal Froude–Krylov force about the
    /// level of G to the pitch moment (default `true`; see
    /// [`super::excitation::longitudinal_kernels`]): the pitch restoring
    /// C55 holds ρg∇z_B − mgz_G, and the wave moment that matches it is the
    /// moment of the longitudinal wave force, with the ship free to surge
    /// (equations about G's level). Needs z_G
    /// ([`super::MassProperties::z_g_m`]); without it neither side has the
    /// term.
    pub longitudinal_wave_moment: bool,
}

/// Sampling of the section coefficients in |ωe|.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum SectionSampling {
    /// Solve the sections at every distinct |ωe| of the sweep (exact).
    EveryFrequency,
    /// Solve them on an adaptive grid in ln ω and interpolate a33, b33 and
    /// the diffraction kernels by local Lagrange polynomials (the default,
    /// with [`DEFAULT_SAMPLING_TOLERANCE`]): quintics
    /// ([`ADAPTIVE_STENCIL`] points) on the heave side, starting with steps
    /// of [`ADAPTIVE_INITIAL_STEP_QUINTIC`], cubics on the lateral side,
    /// starting with steps of [`ADAPTIVE_INITIAL_STEP`] in ln ω over the
    /// sweep's |ωe| range. An interval is halved (one more solve at its
    /// midpoint) while the two polynomials through it (the stencils shifted
    /// one node left and right, or one of one degree less at the ends)
    /// differ at its midpoint by more than `tolerance` relative to the
    /// station's largest |a33|, |b33| (and |ψ| on its contour) over the grid
    /// — an estimate of the interpolation error. The heave side's K_D is
    /// Σ_a w_a K_D(ψ_a) over the stencil's grid potentials, each on its own
    /// contour points. When the grid would need as many solves as the sweep
    /// has frequencies, every frequency is solved exactly instead.
    Adaptive {
        /// Relative interpolation tolerance, > 0 (1e-5 default).
        tolerance: f64,
    },
    /// Solve them on `points` (≥ 4) frequencies spaced evenly in ln ω over
    /// the sweep's |ωe| range and interpolate a33, b33 and the potentials by
    /// local cubics in ln ω ([`super::provider::interpolate_sections`]).
    /// Used only when the sweep has more distinct |ωe| than `points`.
    Interpolated {
        /// Grid size, ≥ 4.
        points: usize,
    },
}

/// Default of [`CoupledOptions::min_omega_e_nondim`]: conditions with
/// |ωe|·√(L/g) < 0.02 are not solved.
///
/// **Why the equations stay regular as ωe → 0.** The speed terms of STF
/// that are singular in ωe, (U/ωe²)B⁰ in A35/A53 and (U²/ωe²)A⁰,
/// (U²/ωe²)B⁰ in A55/B55, enter the equations of motion only as −ωe²A and
/// iωeB, and the 2D damping vanishes like b33 ∝ ωe (b33 = ρg²Ā²/ω³ with
/// Ā ∝ ξ). So the system matrix has a finite limit except for the 2D added
/// mass itself, which grows like ln(1/ξ), ξ = ωe²B/(2g) (for example the
/// Wigley III midship section: a33 = 247, 314, 380, 446 kg/m at ξ = 1e-4,
/// 1e-5, 1e-6, 1e-7, close-fit): in the pitch stiffness
/// C55 − ωe²(M55 + A55) → C55 − U²A⁰ (a Munk-type moment), and in the
/// diffraction speed term −(U/(iωe))∫h3 dx = −iUρω∫e^{−ikx cos μ}K_D dx,
/// K_D ∝ ln(1/ξ). Nothing divides by zero for ωe ≠ 0, and the 2×2 system
/// stays well conditioned: on Wigley III at Fn 0.3 in following seas its
/// relative determinant |det S|/(|S11 S22| + |S12 S21|) is above 0.99 for
/// every |ωe|√(L/g) from 1e-4 to 0.2.
///
/// **Why 0.02.** A 3D hull's added mass is finite at zero frequency; the
/// logarithmic growth of the 2D value is a strip-theory artefact, and it
/// takes over the pitch response at very small |ωe|. On Wigley III at
/// Fn 0.3 in following seas, U²A⁰ removes 14 % of C55 at
/// |ωe|√(L/g) = 0.7, 33 % at 0.1, 47 % at 0.02, 53 % at 0.01 and 68 % at
/// 0.002, and it would cancel C55 near 5e-5 (a spurious 2D resonance held
/// only by the damping term U²B⁰/ωe). The pitch response θa/(kζa) falls
/// smoothly towards the quasi-static balance down to |ωe|√(L/g) ≈ 0.02
/// (0.030 at 0.1, 0.022 at 0.05, 0.020 at 0.03, 0.021 at 0.02) and turns
/// up below it (0.023 at 0.01, 0.034 at 0.002, 0.043 at 0.001), driven by
/// the 2D artefact. Heave is smooth and continuous through ωe = 0
/// (z/ζ = 0.0627 … 0.0640 for |ωe|√(L/g) ≤ 0.03 on both sides). At
/// Fn 0.2 the pitch response does not turn up down to 0.001. So 0.02 is the smallest
/// encounter frequency at which the response is still governed by the
/// hydrostatic balance and not by the divergent 2D added mass, at Froude
/// numbers up to 0.3. (At Fn 0.4 the Munk-type term is large already at
/// |ωe|√(L/g) ≈ 0.1–0.2, above any such threshold: U² A⁰ ≈ 0.44 C55 at
/// 0.2; strip theory is not reliable there at small |ωe| whatever the
/// threshold.)
///
/// **Section solvers.** Below ξ = 1e-4 (`sections::multipole::XI_MIN`;
/// on Wigley III every station is below it when |ωe|√(L/g) < 0.045)
/// [`super::DirectSections::auto`] falls back to close-fit, which has no
/// lower bound: it agrees with the multipole within 0.3–0.6 % in a33 and
/// 0.1 % in b33 at ξ = 1e-4 … 1e-3 (Wigley III stations, B = 0.07 … 0.3 m)
/// and continues the exact low-frequency laws below (a33 + const per
/// decade of ξ, b33 ∝ √ξ).
///
/// The previous default 0.1 left out 10.9 % of the wave variance for
/// Wigley III at Fn 0.3 in a following Pierson–Moskowitz sea (H_s =
/// 0.05 m, `seakeep irregular`'s grid of 214 frequencies: 56 left out, 7
/// of them for |ωe|√(L/g) < 0.1); with 0.02 only one frequency of that
/// grid (|ωe|√(L/g) = 0.008, 1.8 % of the variance) is below the
/// threshold. The other left-out frequencies are short waves where ξ
/// exceeds the section solvers' range.
pub const DEFAULT_MIN_OMEGA_E_NONDIM: f64 = 0.02;

/// Default tolerance of [`SectionSampling::Adaptive`]: 1e-4 relative, for
/// transfer functions within 1e-4 of the exact sweep. Measured on the job of
/// 41 stations × 7 headings (0–180°) × 20 wave lengths (λ/L 0.4–3) × Fn 0,
/// 0.2, 0.3 on Wigley III (`examples/issue9_job.rs`) with the heave side's
/// quintic stencils: largest difference 7.6e-6 in z/ζ and θ/(kζ), 26 section
/// frequencies solved instead of 261 (tolerance 1e-5: 7.5e-6, 38; 3e-5:
/// 7.5e-6, 35; 2e-4: 2.8e-5, 22; 5e-4: 3.7e-4, 20 — above the bound; the
/// floor near 7.5e-6 does not fall with the tolerance). With local cubics
/// it was 2.9e-5 at 44 frequencies. Test:
/// `adaptive_sampling_matches_the_exact_sweep`.
pub const DEFAULT_SAMPLING_TOLERANCE: f64 = 1e-4;

/// First step of the adaptive grid in ln ω (a factor 1.22 in frequency).
pub const ADAPTIVE_INITIAL_STEP: f64 = 0.2;

/// Points of the Lagrange stencils (in ln ω) of the heave side's adaptive
/// grid: 6, local quintics, whose interpolation error falls like h⁶
/// instead of the cubics' h⁴, so that fewer grid frequencies meet the
/// same tolerance. (The lateral side keeps local cubics.) On the job of
/// [`DEFAULT_SAMPLING_TOLERANCE`] (Wigley III, 41 stations, 7 headings,
/// 20 wave lengths, Fn 0, 0.2, 0.3): 26 section frequencies instead of the
/// cubics' 44, largest difference from the exact sweep 7.6e-6 instead of
/// 2.9e-5.
pub const ADAPTIVE_STENCIL: usize = 6;

/// First step in ln ω of the heave side's adaptive grid (quintic
/// stencils, [`ADAPTIVE_STENCIL`]): a factor 1.49 in frequency; the
/// refinement then halves the intervals whose error estimate exceeds the
/// tolerance.
pub const ADAPTIVE_INITIAL_STEP_QUINTIC: f64 = 0.4;

/// Intervals of the adaptive grid narrower than this in ln ω (2 % in
/// frequency) are not halved again. The converged close-fit switches its
/// discretisation level with ξ (each level within its own tolerance, 1 %
/// in C, 2 % in Ā), so its coefficients may jump by a fraction of that
/// between neighbouring frequencies; sampling cannot resolve a jump, and
/// halving around it would end in solving every frequency.
pub const ADAPTIVE_MIN_STEP: f64 = 0.02;

impl Default for SectionSampling {
    fn default() -> Self {
        Self::Adaptive {
            tolerance: DEFAULT_SAMPLING_TOLERANCE,
        }
    }
}

impl Default for CoupledOptions {
    fn default() -> Self {
        Self {
            excitation: ExcitationModel::Stf,
            speed_terms: true,
            transom_terms: false,
            min_omega_e_nondim: DEFAULT_MIN_OMEGA_E_NONDIM,
            skip_failed_sections: true,
            sampling: SectionSampling::default(),
            strip_theory: StripTheory::Modified,
            longitudinal_wave_moment: true,
        }
    }
}

/// The wave conditions: every combination of speed × heading × frequency.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CoupledConditions {
    /// Wave (absolute) frequencies ω, rad/s, > 0.
    pub omegas_rad_s: Vec<f64>,
    /// Headings μ, degrees: 180 head seas, 0 following seas.
    pub headings_deg: Vec<f64>,
    /// Ship speeds U, m/s, ≥ 0.
    pub speeds_m_s: Vec<f64>,
}

/// The matrices of the 2×2 system at one condition (about the midship
/// origin, heave up, pitch bow down). Index 0 = heave (3), 1 = pitch (5).
#[derive(Debug, Clone, PartialEq)]
pub struct CoupledMatrices {
    /// Mass matrix M: kg, kg·m, kg·m².
    pub mass: Matrix2<f64>,
    /// Added mass A (A33 kg, A35/A53 kg·m, A55 kg·m²).
    pub added_mass: Matrix2<f64>,
    /// Damping B (B33 kg/s, B35/B53 kg·m/s, B55 kg·m²/s).
    pub damping: Matrix2<f64>,
    /// Restoring C (C33 N/m, C35/C53 N, C55 N·m).
    pub restoring: Matrix2<f64>,
}

/// Exciting force and moment per unit wave amplitude (complex, time base
/// |ωe|, phase relative to the wave crest at midship): F3 in N/m, F5 in N.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Excitation {
    /// Total {F3, F5}.
    pub total: Vector2<Complex64>,
    /// Froude–Krylov part.
    pub froude_krylov: Vector2<Complex64>,
    /// Diffraction part (with its speed terms).
    pub diffraction: Vector2<Complex64>,
}

/// One solved wave condition.
#[derive(Debug, Clone, PartialEq)]
pub struct CoupledRow {
    /// Ship speed U, m/s.
    pub speed_m_s: f64,
    /// Froude number U/√(gL).
    pub froude_number: f64,
    /// Heading μ, degrees (180 = head seas).
    pub heading_deg: f64,
    /// Wave frequency ω, rad/s.
    pub omega_rad_s: f64,
    /// Wave number k = ω²/g, rad/m.
    pub wave_number_rad_m: f64,
    /// Encounter frequency ωe = ω − kU cos μ, rad/s (signed).
    pub omega_e_rad_s: f64,
    /// λ/L.
    pub wavelength_over_length: f64,
    /// True when ωe < 0: the problem was solved, and phases are given, in
    /// the time base |ωe| (z = z_a cos(|ωe| t + ε)); the incident wave at
    /// midship is then ζa cos(|ωe| t) too.
    pub reversed_time_base: bool,
    /// Heave amplitude z_a/ζa, m/m.
    pub heave_m_per_m: f64,
    /// Heave phase ε_z, degrees: z = z_a cos(|ωe| t + ε_z) for a wave crest
    /// ζa cos(|ωe| t) at midship (lead positive); `None` for a zero heave
    /// (≤ [`crate::waves::PHASE_AMPLITUDE_FLOOR`] m/m).
    pub heave_phase_deg: Option<f64>,
    /// Pitch amplitude θ_a/ζa, rad/m (pitch positive bow down).
    pub pitch_rad_per_m: f64,
    /// θ_a/(k ζa), dimensionless (pitch per wave slope).
    pub pitch_over_wave_slope: f64,
    /// θ_a L/(2π ζa), dimensionless (Journée 1992's normalisation).
    pub pitch_journee_nondim: f64,
    /// Pitch phase ε_θ, degrees, same reference as the heave phase; `None`
    /// for a zero pitch (≤ [`crate::waves::PHASE_AMPLITUDE_FLOOR`] per wave
    /// slope, e.g. a fore-aft symmetric hull in beam seas).
    pub pitch_phase_deg: Option<f64>,
    /// Complex heave per unit wave amplitude (time base |ωe|), m/m.
    pub heave_complex: Complex64,
    /// Complex pitch per unit wave amplitude (bow down), rad/m.
    pub pitch_complex: Complex64,
    /// The system's matrices at |ωe| and U.
    pub matrices: CoupledMatrices,
    /// The exciting force and moment.
    pub excitation: Excitation,
}

/// A wave condition that was not solved, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct SkippedCondition {
    /// Ship speed, m/s.
    pub speed_m_s: f64,
    /// Heading, degrees.
    pub heading_deg: f64,
    /// Wave frequency, rad/s.
    pub omega_rad_s: f64,
    /// Encounter frequency, rad/s.
    pub omega_e_rad_s: f64,
    /// The reason (e.g. [`HydroError::EncounterFrequency`]).
    pub reason: HydroError,
}

/// Result of [`solve`].
#[derive(Debug, Clone, PartialEq)]
pub struct CoupledResponse {
    /// Hull name.
    pub hull_name: String,
    /// Section method used.
    pub section_method: String,
    /// Options used.
    pub options: CoupledOptions,
    /// Solved rows, in the order speed, heading, frequency.
    pub rows: Vec<CoupledRow>,
    /// Conditions not solved, with the reason.
    pub skipped: Vec<SkippedCondition>,
    /// Number of distinct |ωe| at which the sections were solved.
    pub section_frequencies_solved: usize,
    /// Per station: which solver gave its coefficients at the distinct
    /// |ωe| of the solved rows, and the Lewis-fit verdict behind the choice.
    pub station_methods: Vec<crate::section_choice::StationMethod>,
}

/// Strip integrals of the section coefficients at one frequency.
#[derive(Debug, Clone, Copy, Default)]
struct StripSums {
    a0: f64,
    b0: f64,
    ax: f64,
    bx: f64,
    axx: f64,
    bxx: f64,
}

fn strip_sums(model: &StripModel, secs: &[SectionHydro]) -> StripSums {
    let mut s = StripSums::default();
    for (st, h) in model.stations.iter().zip(secs) {
        let (w, x) = (st.weight_m, st.x_m);
        s.a0 += w * h.a33_kg_per_m;
        s.b0 += w * h.b33_kg_per_m_s;
        s.ax += w * x * h.a33_kg_per_m;
        s.bx += w * x * h.b33_kg_per_m_s;
        s.axx += w * x * x * h.a33_kg_per_m;
        s.bxx += w * x * x * h.b33_kg_per_m_s;
    }
    s
}

/// Added-mass and damping matrices of strip theory with forward speed, x
/// from midship, heave up, pitch bow down, time e^{iωe t}. Modified strip
/// theory (STF 1970, Table 1; default):
///
/// ```text
/// A33 = ∫a dx                       B33 = ∫b dx
/// A35 = −∫xa dx − (U/ωe²) B33⁰       B35 = −∫xb dx + U A33⁰
/// A53 = −∫xa dx + (U/ωe²) B33⁰       B53 = −∫xb dx − U A33⁰
/// A55 = ∫x²a dx + (U²/ωe²) A33⁰      B55 = ∫x²b dx + (U²/ωe²) B33⁰
/// ```
///
/// (A⁰, B⁰ the zero-speed integrals). Transom terms, when enabled and the
/// aft station (x_A, a_A, b_A) is not degenerate — derived from STF's
/// sectional operator −(iωe − U∂x)[(a + b/(iωe))(iωe − U∂x)s], s = z − xθ,
/// integrated by parts:
///
/// ```text
/// ΔA33 = −(U/ωe²) b_A                        ΔB33 = U a_A
/// ΔA35 = (U/ωe²) x_A b_A − (U²/ωe²) a_A       ΔB35 = −U x_A a_A − (U²/ωe²) b_A
/// ΔA53 = (U/ωe²) x_A b_A                     ΔB53 = −U x_A a_A
/// ΔA55 = −(U/ωe²) x_A² b_A + (U²/ωe²) x_A a_A  ΔB55 = U x_A² a_A + (U²/ωe²) x_A b_A
/// ```
///
/// Ordinary strip theory ([`StripTheory::Ordinary`]): A53 = −∫xa dx,
/// A55 = ∫x²a dx + (U²/ωe²) A33⁰ + (U/ωe²)∫xb dx, B55 = ∫x²b dx, the rest
/// as above, and transom terms with b_A = 0.
fn radiation_matrices(
    model: &StripModel,
    secs: &[SectionHydro],
    omega_e_abs: f64,
    speed_m_s: f64,
    options: &CoupledOptions,
) -> (Matrix2<f64>, Matrix2<f64>) {
    let s = strip_sums(model, secs);
    let u = if options.speed_terms { speed_m_s } else { 0.0 };
    let w2 = omega_e_abs * omega_e_abs;
    let ordinary = options.strip_theory == StripTheory::Ordinary;
    let mut a = Matrix2::new(
        s.a0,
        -s.ax - u / w2 * s.b0,
        -s.ax + u / w2 * s.b0,
        s.axx + u * u / w2 * s.a0,
    );
    let mut b = Matrix2::new(
        s.b0,
        -s.bx + u * s.a0,
        -s.bx - u * s.a0,
        s.bxx + u * u / w2 * s.b0,
    );
    if ordinary {
        // Damping outside D/Dt: the moment loses (U/(iωe))∫b w dx.
        a[(1, 0)] = -s.ax;
        a[(1, 1)] = s.axx + u * u / w2 * s.a0 + u / w2 * s.bx;
        b[(1, 1)] = s.bxx;
    }
    if options.transom_terms
        && u != 0.0
        && let (Some(st), Some(h)) = (model.stations.first(), secs.first())
        && !st.degenerate
    {
        // Ordinary strip theory: only the added mass of the end section
        // enters its end terms (damping is outside D/Dt).
        let ba = if ordinary { 0.0 } else { h.b33_kg_per_m_s };
        let (xa, aa) = (st.x_m, h.a33_kg_per_m);
        a[(0, 0)] += -u / w2 * ba;
        a[(0, 1)] += u / w2 * xa * ba - u * u / w2 * aa;
        a[(1, 0)] += u / w2 * xa * ba;
        a[(1, 1)] += -u / w2 * xa * xa * ba + u * u / w2 * xa * aa;
        b[(0, 0)] += u * aa;
        b[(0, 1)] += -u * xa * aa - u * u / w2 * ba;
        b[(1, 0)] += -u * xa * aa;
        b[(1, 1)] += u * xa * xa * aa + u * u / w2 * xa * ba;
    }
    (a, b)
}

/// Added-mass and damping matrices at a given encounter frequency and speed
/// (a forced-oscillation test in calm water), with `options.speed_terms` and
/// `options.transom_terms` honoured.
///
/// * `omega_e_rad_s` — encounter (oscillation) frequency, rad/s, > 0
/// * `speed_m_s` — ship speed, m/s, ≥ 0
pub fn radiation_coefficients(
    model: &StripModel,
    provider: &dyn SectionProvider,
    omega_e_rad_s: f64,
    speed_m_s: f64,
    options: &CoupledOptions,
) -> Result<CoupledMatrices, HydroError> {
    crate::error::positive("omega_e_rad_s", omega_e_rad_s)?;
    check_speed(speed_m_s)?;
    let secs = super::provider::sections_at(model, provider, omega_e_rad_s)?;
    let (a, b) = radiation_matrices(model, &secs, omega_e_rad_s, speed_m_s, options);
    Ok(CoupledMatrices {
        mass: model.mass_matrix(),
        added_mass: a,
        damping: b,
        restoring: model.restoring_matrix(),
    })
}

fn check_speed(speed_m_s: f64) -> Result<(), HydroError> {
    crate::error::finite("speed_m_s", speed_m_s)?;
    if speed_m_s < 0.0 {
        return Err(HydroError::OutOfRange {
            what: "speed_m_s".into(),
            value: speed_m_s,
            min: 0.0,
            max: f64::INFINITY,
        });
    }
    Ok(())
}

/// Exciting force and moment per unit wave amplitude (STF 1970 §3):
///
/// ```text
/// F3 = ∫(f3 + h3) dx [+ (U/(iωe)) h3_A]
/// F5 = −∫x(f3 + h3) dx − (U/(iωe)) ∫h3 dx [− (U/(iωe)) x_A h3_A]
/// ```
///
/// (modified strip theory; the ordinary one has the added-mass part h3ᵃ in
/// place of h3 in the U/(iωe) terms, see [`StripTheory`]),
/// with f3, h3 of [`super::excitation`] (bracketed: transom terms). For
/// ωe < 0 the formal e^{iωe t} amplitudes are conjugated, giving the
/// amplitudes in the time base |ωe| (section coefficients at |ωe|, 2D
/// potential ψ(ωe) = conj ψ(|ωe|)).
#[allow(clippy::too_many_arguments)]
fn excitation(
    model: &StripModel,
    secs: &Arc<Vec<SectionHydro>>,
    interpolated: Option<&Interpolated>,
    kernels: &HeadingKernels,
    wave: &WaveTerms<'_>,
    omega_e_rad_s: f64,
    speed_m_s: f64,
    options: &CoupledOptions,
    weights: &mut DiffractionWeights,
) -> Result<Excitation, HydroError> {
    let g = model.g_m_s2;
    let rho = model.rho_kg_m3;
    let omega_rad_s = wave.omega_rad_s;
    let (k, sin_mu) = (wave.k_rad_m, wave.sin_mu);
    let reversed = omega_e_rad_s < 0.0;
    let i = Complex64::new(0.0, 1.0);
    let u = if options.speed_terms { speed_m_s } else { 0.0 };
    let mut fk = Vector2::<Complex64>::zeros();
    let mut di = Vector2::<Complex64>::zeros();
    // ∫h3 dx (modified) or ∫h3ᵃ dx (ordinary: added-mass part only) for
    // the U/(iωe) speed terms; likewise at the aft station.
    let ordinary = options.strip_theory == StripTheory::Ordinary;
    let mut int_h = Complex64::new(0.0, 0.0);
    let mut h_aft = Complex64::new(0.0, 0.0);
    // Geometry ids of the potentials (STF only; persistent section vectors
    // only: an interpolated vector lives for one condition, its own
    // potentials get their kernel without caching).
    let stf = options.excitation == ExcitationModel::Stf;
    let own_ids = if stf && interpolated.is_none() {
        Some(weights.ids(secs))
    } else {
        None
    };
    let grid_ids: Option<Vec<Arc<SectionIds>>> = match interpolated {
        Some(t) if stf && t.mixed.iter().any(|&m| m) => {
            Some(t.grid.iter().map(|g| weights.ids(g)).collect())
        }
        _ => None,
    };
    // K_D per station (before the conjugation for ωe < 0), for the twins
    // whose potentials are equal (SectionIds::twin): the same sum.
    let mut kd_memo: Vec<Option<Complex64>> = if stf {
        vec![None; secs.len()]
    } else {
        Vec::new()
    };
    for (idx, (st, h)) in model.stations.iter().zip(secs.iter()).enumerate() {
        if st.degenerate {
            continue;
        }
        let e = wave.phase[idx];
        let kfk = kernels.froude_krylov[wave.omega_index][idx];
        let f3 = rho * g * kfk * e;
        let (h3, h3a) = match options.excitation {
            ExcitationModel::FroudeKrylovOnly => {
                (Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0))
            }
            ExcitationModel::RelativeMotion => {
                let smith = kfk / st.beam_m;
                let w_star = i * omega_rad_s * smith * e;
                (
                    (i * omega_e_rad_s * h.a33_kg_per_m + h.b33_kg_per_m_s) * w_star,
                    i * omega_e_rad_s * h.a33_kg_per_m * w_star,
                )
            }
            ExcitationModel::Stf => {
                let missing = || {
                    HydroError::Section {
                    index: idx,
                    x_m: st.x_m,
                    xi: omega_e_rad_s.powi(2) * st.beam_m / (2.0 * g),
                    reason: "the STF diffraction force needs the 2D radiation potential, which this section method does not provide; use ExcitationModel::RelativeMotion".into(),
                }
                };
                let mut kernel = |sections: &Arc<Vec<SectionHydro>>, ids: Option<&SectionIds>| {
                    match ids.and_then(|ids| Some((ids.slot, ids.ids.get(idx).copied()??))) {
                        Some((slot, id)) => weights
                            .kernel(sections, slot, idx, id, wave.kernel_set, k, sin_mu)
                            .ok_or_else(missing),
                        // an interpolated potential: its kernel, uncached
                        None => {
                            let pot = sections
                                .get(idx)
                                .and_then(|h| h.potential.as_ref())
                                .ok_or_else(missing)?;
                            Ok(super::excitation::diffraction_kernel(pot, k, sin_mu))
                        }
                    }
                };
                let twin_of = |ids: &SectionIds| ids.twin.get(idx).copied().flatten();
                let mixed = match (interpolated, &grid_ids) {
                    (Some(t), Some(gids)) if t.mixed.get(idx) == Some(&true) => Some((t, gids)),
                    _ => None,
                };
                // an earlier station with the very same potential(s)
                let twin = match (mixed, &own_ids) {
                    (Some((t, gids)), _) => {
                        let c = twin_of(&gids[0]);
                        c.filter(|&c| {
                            t.mixed.get(c) == Some(&true)
                                && gids[1..].iter().all(|g| twin_of(g) == Some(c))
                        })
                    }
                    (None, Some(ids)) if interpolated.is_none() => twin_of(ids),
                    _ => None,
                };
                let memo = twin.and_then(|c| kd_memo.get(c).copied().flatten());
                let mut kd = match (memo, mixed) {
                    (Some(kd), _) => kd,
                    // K_D of the interpolated potential = Σ_a w_a K_D(ψ_a).
                    (None, Some((t, gids))) => {
                        let mut kd = Complex64::new(0.0, 0.0);
                        for ((grid, &wa), ids) in t.grid.iter().zip(&t.weights).zip(gids) {
                            kd += wa * kernel(grid, Some(ids))?;
                        }
                        kd
                    }
                    (None, None) => kernel(secs, own_ids.as_deref())?,
                };
                if let Some(m) = kd_memo.get_mut(idx) {
                    *m = Some(kd);
                }
                if reversed {
                    kd = kd.conj();
                }
                // The kernel weights are real (port + starboard), so Re K_D
                // is the part of K_D from Re ψ3, the added-mass part
                // (−ρ∮Re ψ3 n_z dl = a33).
                let c = rho * omega_e_rad_s * omega_rad_s * e;
                (c * kd, c * kd.re)
            }
        };
        let h_speed = if ordinary { h3a } else { h3 };
        let w = st.weight_m;
        fk[0] += w * f3;
        fk[1] += -w * st.x_m * f3;
        di[0] += w * h3;
        di[1] += -w * st.x_m * h3;
        int_h += w * h_speed;
        if idx == 0 {
            h_aft = h_speed;
        }
    }
    if options.longitudinal_wave_moment
        && let Some(z_g) = model.mass.z_g_m
    {
        // moment of the longitudinal Froude–Krylov force about G's level:
        // i ρ g k cos μ ∫ (K15 − z_G K1) e^{−ikx cos μ} dx
        let mut sum = Complex64::new(0.0, 0.0);
        for (idx, st) in model.stations.iter().enumerate() {
            if !st.degenerate {
                let (k1, k15) = kernels.longitudinal[wave.omega_index][idx];
                sum += st.weight_m * (k15 - z_g * k1) * wave.phase[idx];
            }
        }
        fk[1] += i * rho * g * k * wave.cos_mu * sum;
    }
    if u != 0.0 {
        let c = u / (i * omega_e_rad_s);
        di[1] += -c * int_h;
        if options.transom_terms
            && let Some(st) = model.stations.first()
            && !st.degenerate
        {
            di[0] += c * h_aft;
            di[1] += -c * st.x_m * h_aft;
        }
    }
    if reversed {
        fk = fk.map(|v| v.conj());
        di = di.map(|v| v.conj());
    }
    Ok(Excitation {
        total: fk + di,
        froude_krylov: fk,
        diffraction: di,
    })
}

/// The wave quantities of one (heading, ω) pair.
#[derive(Debug, Clone)]
struct WaveTerms<'a> {
    omega_rad_s: f64,
    k_rad_m: f64,
    sin_mu: f64,
    cos_mu: f64,
    /// Index of ω in the conditions (row of [`HeadingKernels`]).
    omega_index: usize,
    /// Key of the diffraction weights: one per distinct (sin μ, ω).
    kernel_set: usize,
    /// e^{−ikx cos μ} per station (formed once per (heading, ω) and shared
    /// by the speeds).
    phase: &'a [Complex64],
}

/// Station classes: classes[i] is the first station whose contour equals
/// station i's (i itself if none before it): equal point by point within
/// [`super::model::TWIN_TOLERANCE`] L, the twin test of the section solves
/// (the mirror stations of a fore–aft symmetric hull, whose sections are
/// solved once and copied), so that twins share their wave kernels too.
fn station_classes(model: &StripModel) -> Vec<usize> {
    let st = &model.stations;
    let tol = super::model::TWIN_TOLERANCE * model.length_m;
    (0..st.len())
        .map(|i| {
            (0..i)
                .find(|&j| {
                    st[j].degenerate == st[i].degenerate
                        && super::model::same_contour(&st[j].contour_m, &st[i].contour_m, tol)
                })
                .unwrap_or(i)
        })
        .collect()
}

/// sin μ of a heading in degrees, the same for μ and 180° − μ (and exactly
/// 0 in head and following seas): the argument is first reduced to
/// [−90°, 90°], so that the wave kernels and diffraction weights of
/// mirrored headings are computed once (sin(150°) and sin(30°) differ in
/// the last bit otherwise, and sin(180°) is 1.2e-16).
fn heading_sin(mu_deg: f64) -> f64 {
    let m = mu_deg.rem_euclid(360.0);
    let r = if m > 180.0 { m - 360.0 } else { m };
    let a = if r > 90.0 {
        180.0 - r
    } else if r < -90.0 {
        -180.0 - r
    } else {
        r
    };
    a.to_radians().sin()
}

/// The Froude–Krylov kernels of one heading's sin μ at every ω of the
/// conditions, per station: K_FK and the longitudinal (K1, K15), from
/// [`super::excitation::wave_kernels`] (0 at degenerate stations; mirror
/// twins share them). Every value is computed
/// by the same expression whatever is cached, so results are bit-identical.
#[derive(Debug, Clone)]
struct HeadingKernels {
    /// froude_krylov[ω index][station]
    froude_krylov: Vec<Vec<f64>>,
    /// longitudinal[ω index][station]
    longitudinal: Vec<Vec<(f64, f64)>>,
}

impl HeadingKernels {
    /// The kernels at `sin_mu`; `decay[ω index][station]`, when given, holds
    /// e^{kz} of the station's contour points (empty for the twins and
    /// degenerate stations), shared by the headings.
    fn new(
        model: &StripModel,
        classes: &[usize],
        omegas: &[f64],
        sin_mu: f64,
        decay: Option<&[Vec<Vec<f64>>]>,
    ) -> Self {
        let g = model.g_m_s2;
        let st = &model.stations;
        let mut froude_krylov = Vec::with_capacity(omegas.len());
        let mut longitudinal = Vec::with_capacity(omegas.len());
        let mut own = Vec::new();
        for (wi, &w) in omegas.iter().enumerate() {
            let k = w * w / g;
            let mut kfk = vec![0.0; st.len()];
            let mut lon = vec![(0.0, 0.0); st.len()];
            for (i, s) in st.iter().enumerate() {
                if !s.degenerate {
                    if classes[i] < i {
                        kfk[i] = kfk[classes[i]];
                        lon[i] = lon[classes[i]];
                    } else {
                        let d = match decay.and_then(|d| d.get(wi)?.get(i)) {
                            Some(d) => d.as_slice(),
                            None => {
                                contour_decay(&s.contour_m, k, &mut own);
                                own.as_slice()
                            }
                        };
                        let (f, k1, k15) = wave_kernels_with_decay(&s.contour_m, d, k, sin_mu);
                        kfk[i] = f;
                        lon[i] = (k1, k15);
                    }
                }
            }
            froude_krylov.push(kfk);
            longitudinal.push(lon);
        }
        Self {
            froude_krylov,
            longitudinal,
        }
    }
}

/// The kernels of every distinct sin μ of the sweep, kept while they fit
/// in [`KERNEL_CACHE_ENTRIES`] (then shared between speeds and the
/// headings μ, 180° − μ), else computed for each heading as it comes.
#[derive(Debug)]
struct KernelStore {
    /// The distinct sin μ values (bits), in order of appearance.
    sin_values: Vec<u64>,
    /// sin index of each heading.
    heading_sin: Vec<usize>,
    /// Cached kernels per sin index (all, or the last one used).
    cached: Vec<Option<Arc<HeadingKernels>>>,
    keep_all: bool,
    /// e^{kz} at the contour points, [ω index][station] (empty for twins
    /// and degenerate stations), formed with the first heading's kernels
    /// and shared by the other sin μ while the kernels are all kept and
    /// the points fit in [`KERNEL_CACHE_ENTRIES`].
    decay: Option<Vec<Vec<Vec<f64>>>>,
    share_decay: bool,
}

/// Most kernel entries (ω × stations × distinct sin μ) kept for a whole
/// sweep (24 bytes each: 48 MB); a larger sweep recomputes a heading's
/// kernels when it comes. The same bound applies to the station phases
/// e^{−ikx cos μ} kept per (heading, ω) (headings × ω × stations, 16 bytes
/// each) and to the factors e^{kz} of the contour points shared by the
/// headings (ω × contour points, 8 bytes each); beyond, they are formed
/// per row or per heading.
pub const KERNEL_CACHE_ENTRIES: usize = 2_000_000;

impl KernelStore {
    fn new(model: &StripModel, conditions: &CoupledConditions) -> Self {
        let mut sin_values: Vec<u64> = Vec::new();
        let heading_sin = conditions
            .headings_deg
            .iter()
            .map(|mu| {
                let b = heading_sin(*mu).to_bits();
                match sin_values.iter().position(|&v| v == b) {
                    Some(p) => p,
                    None => {
                        sin_values.push(b);
                        sin_values.len() - 1
                    }
                }
            })
            .collect();
        let entries = sin_values
            .len()
            .saturating_mul(conditions.omegas_rad_s.len())
            .saturating_mul(model.stations.len());
        let keep_all = entries <= KERNEL_CACHE_ENTRIES;
        let points = model
            .stations
            .iter()
            .map(|s| s.contour_m.len())
            .sum::<usize>()
            .saturating_mul(conditions.omegas_rad_s.len());
        Self {
            cached: vec![None; sin_values.len()],
            share_decay: keep_all && sin_values.len() > 1 && points <= KERNEL_CACHE_ENTRIES,
            sin_values,
            heading_sin,
            keep_all,
            decay: None,
        }
    }

    /// Number of distinct sin μ.
    fn sin_count(&self) -> usize {
        self.sin_values.len()
    }

    fn get(
        &mut self,
        model: &StripModel,
        classes: &[usize],
        omegas: &[f64],
        heading: usize,
    ) -> (usize, Arc<HeadingKernels>) {
        let si = self.heading_sin[heading];
        if let Some(k) = &self.cached[si] {
            return (si, Arc::clone(k));
        }
        if !self.keep_all {
            self.cached.iter_mut().for_each(|c| *c = None);
        }
        let sin_mu = f64::from_bits(self.sin_values[si]);
        if self.share_decay && self.decay.is_none() {
            let g = model.g_m_s2;
            self.decay = Some(
                omegas
                    .iter()
                    .map(|&w| {
                        let k = w * w / g;
                        model
                            .stations
                            .iter()
                            .enumerate()
                            .map(|(i, s)| {
                                let mut d = Vec::new();
                                if !s.degenerate && classes[i] == i {
                                    contour_decay(&s.contour_m, k, &mut d);
                                }
                                d
                            })
                            .collect()
                    })
                    .collect(),
            );
        }
        let decay = self.decay.as_deref();
        let k = Arc::new(HeadingKernels::new(model, classes, omegas, sin_mu, decay));
        self.cached[si] = Some(Arc::clone(&k));
        (si, k)
    }
}

/// A section vector met by [`DiffractionWeights`] (kept alive) and the
/// geometry ids of its stations' potentials.
type KnownSections = (Arc<Vec<SectionHydro>>, Arc<SectionIds>);

/// Per station of a section vector: the geometry id of its potential
/// (`None`: no potential), and the earlier station of its contour class
/// whose potential is the very same (geometry id and values, bit for bit;
/// the mirror twins of a fore–aft symmetric hull, whose sections are
/// solved once and copied), so that its K_D is that station's.
#[derive(Debug)]
struct SectionIds {
    ids: Vec<Option<usize>>,
    twin: Vec<Option<usize>>,
    /// Dense index of the section vector (its row of
    /// [`DiffractionWeights`]' kernel table).
    slot: usize,
}

/// A hasher for the small integer keys of the solver's caches (section
/// vector addresses, geometry ids and kernel sets): one multiply per word,
/// instead of the DoS-resistant default, on a hot path of the sweep.
#[derive(Default, Clone, Copy)]
struct IntHasher(u64);

impl std::hash::Hasher for IntHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(b as u64);
        }
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = (self.0.rotate_left(5) ^ v).wrapping_mul(0x9e37_79b9_7f4a_7c15);
    }
    fn write_usize(&mut self, v: usize) {
        self.write_u64(v as u64);
    }
}

type IntMap<K, V> = HashMap<K, V, std::hash::BuildHasherDefault<IntHasher>>;

/// Diffraction quadrature weights (see
/// [`super::excitation::diffraction_weights`]): they depend only on the
/// geometry of a potential (points, normals, lengths), k and sin μ, so they
/// are computed once per distinct geometry and kernel set (sin μ, ω) and
/// shared between speeds, mirror-twin stations and frequencies (their
/// factor e^{kz} dl once per geometry and ω); the sums K_D = 2 Σ ψ_j w_j
/// once per section vector, station and kernel set.
///
/// Each section vector met (`Arc<Vec<SectionHydro>>`, kept alive here so
/// that its address identifies it) gets a geometry id per station, once;
/// two potentials share an id only when their geometries are exactly equal.
#[derive(Debug)]
struct DiffractionWeights {
    classes: Vec<usize>,
    /// Section vectors by address: the vector and its geometry ids per
    /// station (`None`: no potential).
    ids: IntMap<usize, KnownSections>,
    /// Per geometry id: where it was first seen (sections, station).
    owners: Vec<(Arc<Vec<SectionHydro>>, usize)>,
    /// Geometry ids per station contour class.
    by_class: Vec<Vec<usize>>,
    /// weights[(id, kernel set)].
    weights: IntMap<(usize, usize), Vec<f64>>,
    /// The heading-independent factors e^{kz} dl of the weights per
    /// (geometry id, k bits), shared by the kernel sets of one ω.
    decay: IntMap<(usize, u64), Vec<f64>>,
    /// Number of weights and factors stored (bounded by [`WEIGHTS_BUDGET`]).
    stored: usize,
    /// K_D = 2 Σ ψ_j w_j per (section vector address, station, kernel
    /// set): a potential of a known section vector and a kernel set give
    /// the same sum in every row that meets them (the speeds and headings
    /// whose |ωe| share a grid frequency of their stencils, and the
    /// headings μ, 180° − μ), so it is formed once. At most
    /// [`KERNELS_BUDGET`] entries.
    kernels: IntMap<(usize, usize, usize), Complex64>,
    /// The same K_D in a table per section vector slot, indexed
    /// station × `n_sets` + kernel set (NaN: not formed yet), when a
    /// vector's table has at most [`DENSE_KERNELS`] entries: an index
    /// instead of a hash lookup per station and grid frequency of a row.
    dense: Vec<Vec<Complex64>>,
    /// Entries allocated in `dense` (with `kernels`, at most
    /// [`KERNELS_BUDGET`]).
    dense_stored: usize,
    /// Number of kernel sets (distinct sin μ × ω).
    n_sets: usize,
}

/// Most K_D entries (stations × kernel sets) of one section vector's
/// dense table (16 bytes each: 128 kB, allocated when the vector is first
/// met, so that a sweep meeting many vectors once each does not allocate
/// much per row); a sweep with more keeps them in the hash map.
const DENSE_KERNELS: usize = 8192;

/// Most diffraction kernels K_D cached at once (about 40 bytes each with
/// their keys: 40 MB); beyond, the cache is emptied and refilled as
/// conditions come (same values).
pub const KERNELS_BUDGET: usize = 1_000_000;

/// Most diffraction weights and their factors e^{kz} dl cached at once
/// (8 bytes each: 32 MB); beyond, the cache is emptied and refilled as
/// conditions come (same values).
pub const WEIGHTS_BUDGET: usize = 4_000_000;

impl DiffractionWeights {
    fn new(classes: &[usize], n_sets: usize) -> Self {
        Self {
            classes: classes.to_vec(),
            ids: IntMap::default(),
            owners: Vec::new(),
            by_class: vec![Vec::new(); classes.len()],
            weights: IntMap::default(),
            decay: IntMap::default(),
            stored: 0,
            kernels: IntMap::default(),
            dense: Vec::new(),
            dense_stored: 0,
            n_sets,
        }
    }

    /// Forget every section vector and weight (when the section cache is
    /// emptied).
    fn clear(&mut self) {
        *self = Self::new(&self.classes, self.n_sets);
    }

    fn geometry(&self, id: usize) -> Option<&sections::ContourPotential> {
        let (v, s) = self.owners.get(id)?;
        v.get(*s)?.potential.as_ref()
    }

    /// The geometry ids of the stations of `secs`.
    fn ids(&mut self, secs: &Arc<Vec<SectionHydro>>) -> Arc<SectionIds> {
        let key = Arc::as_ptr(secs) as usize;
        if let Some((_, ids)) = self.ids.get(&key) {
            return Arc::clone(ids);
        }
        let mut ids = Vec::with_capacity(secs.len());
        for (station, h) in secs.iter().enumerate() {
            let id = h.potential.as_ref().map(|pot| {
                let class = self.classes.get(station).copied().unwrap_or(station);
                if self.by_class.len() <= class {
                    self.by_class.resize_with(class + 1, Vec::new);
                }
                let found = self.by_class[class]
                    .iter()
                    .copied()
                    .find(|&id| self.geometry(id).is_some_and(|g| same_geometry(g, pot)));
                found.unwrap_or_else(|| {
                    let id = self.owners.len();
                    self.owners.push((Arc::clone(secs), station));
                    self.by_class[class].push(id);
                    id
                })
            });
            ids.push(id);
        }
        let twin = (0..secs.len())
            .map(|s| {
                let c = self.classes.get(s).copied().unwrap_or(s);
                let same = c < s
                    && ids[s].is_some()
                    && ids[c] == ids[s]
                    && match (&secs[c].potential, &secs[s].potential) {
                        (Some(p), Some(q)) => p.potential_m == q.potential_m,
                        _ => false,
                    };
                same.then_some(c)
            })
            .collect();
        let slot = self.ids.len();
        let ids = Arc::new(SectionIds { ids, twin, slot });
        self.ids.insert(key, (Arc::clone(secs), Arc::clone(&ids)));
        ids
    }

    /// The weights of geometry `id` for `kernel_set` at (k, sin μ).
    fn get(&mut self, id: usize, kernel_set: usize, k_rad_m: f64, sin_mu: f64) -> Option<&[f64]> {
        let key = (id, kernel_set);
        if !self.weights.contains_key(&key) {
            let (v, s) = self.owners.get(id)?;
            let pot = v.get(*s)?.potential.as_ref()?;
            if self.stored + 2 * pot.points_m.len() > WEIGHTS_BUDGET {
                self.weights = IntMap::default();
                self.decay = IntMap::default();
                self.stored = 0;
            }
            let decay = self
                .decay
                .entry((id, k_rad_m.to_bits()))
                .or_insert_with(|| {
                    let mut d = Vec::new();
                    diffraction_decay(pot, k_rad_m, &mut d);
                    self.stored += d.len();
                    d
                });
            let mut w = Vec::new();
            diffraction_weights_from_decay(pot, k_rad_m, sin_mu, decay, &mut w);
            self.stored += w.len();
            self.weights.insert(key, w);
        }
        self.weights.get(&key).map(Vec::as_slice)
    }

    /// K_D of station `station`'s potential in `sections` (a vector met by
    /// [`Self::ids`], kept alive in `ids`, so that its address identifies
    /// it; geometry id `id`) for `kernel_set` at (k, sin μ):
    /// [`weighted_potential_sum`] with the weights of [`Self::get`], cached.
    #[allow(clippy::too_many_arguments)]
    fn kernel(
        &mut self,
        sections: &Arc<Vec<SectionHydro>>,
        slot: usize,
        station: usize,
        id: usize,
        kernel_set: usize,
        k_rad_m: f64,
        sin_mu: f64,
    ) -> Option<Complex64> {
        let stations = self.classes.len();
        let table = stations.saturating_mul(self.n_sets);
        let dense = station < stations && kernel_set < self.n_sets && table <= DENSE_KERNELS;
        if dense {
            let at = station * self.n_sets + kernel_set;
            if let Some(kd) = self.dense.get(slot).and_then(|t| t.get(at))
                && !kd.re.is_nan()
            {
                return Some(*kd);
            }
            let kd = self.form_kernel(sections, station, id, kernel_set, k_rad_m, sin_mu)?;
            if self.dense.len() <= slot {
                self.dense.resize_with(slot + 1, Vec::new);
            }
            if self.dense[slot].is_empty() {
                if self.dense_stored + self.kernels.len() + table > KERNELS_BUDGET {
                    self.dense.iter_mut().for_each(|t| *t = Vec::new());
                    self.dense_stored = 0;
                }
                self.dense[slot] = vec![Complex64::new(f64::NAN, 0.0); table];
                self.dense_stored += table;
            }
            self.dense[slot][at] = kd;
            return Some(kd);
        }
        let key = (Arc::as_ptr(sections) as usize, station, kernel_set);
        if let Some(&kd) = self.kernels.get(&key) {
            return Some(kd);
        }
        let kd = self.form_kernel(sections, station, id, kernel_set, k_rad_m, sin_mu)?;
        if self.kernels.len() >= KERNELS_BUDGET {
            self.kernels = IntMap::default();
        }
        self.kernels.insert(key, kd);
        Some(kd)
    }

    /// K_D of [`Self::kernel`], not cached.
    fn form_kernel(
        &mut self,
        sections: &Arc<Vec<SectionHydro>>,
        station: usize,
        id: usize,
        kernel_set: usize,
        k_rad_m: f64,
        sin_mu: f64,
    ) -> Option<Complex64> {
        let w = self.get(id, kernel_set, k_rad_m, sin_mu)?;
        let pot = sections.get(station)?.potential.as_ref()?;
        Some(weighted_potential_sum(pot, w))
    }
}

/// Solves the coupled heave–pitch equations
///
/// [−ωe²(M + A) + iωe B + C] {z, θ} = {F3, F5}
///
/// for every speed × heading × wave frequency of `conditions`, z up, θ bow
/// down, about midship, per unit wave amplitude; phases relative to the
/// wave crest at midship. Section coefficients are computed once per
/// distinct |ωe| ([`SectionCache`]).
///
/// Encounter frequency: ωe = ω − (ω²/g)U cos μ. For ωe < 0 (following seas,
/// ω > g/(U cos μ)) the problem is solved at |ωe| with the conjugate
/// excitation, i.e. in the time base |ωe| ([`CoupledRow::reversed_time_base`]).
/// Conditions with |ωe|√(L/g) < `options.min_omega_e_nondim` are not solved
/// but listed in [`CoupledResponse::skipped`] with
/// [`HydroError::EncounterFrequency`]: nothing is divided by zero.
///
/// Errors: bad input ([`HydroError::NotFinite`], [`HydroError::OutOfRange`]),
/// section failures ([`HydroError::Section`] or the provider's) unless
/// `options.skip_failed_sections` (then skipped rows), an error of the
/// excitation (STF without potentials), a singular system
/// ([`HydroError::Degenerate`]).
pub fn solve(
    model: &StripModel,
    provider: &dyn SectionProvider,
    conditions: &CoupledConditions,
    options: &CoupledOptions,
) -> Result<CoupledResponse, HydroError> {
    let mut cache = SectionCache::new();
    solve_with_cache(model, provider, conditions, options, &mut cache)
}

/// [`solve`] with a caller-held cache (reuse between calls on the same
/// model and provider only).
pub fn solve_with_cache(
    model: &StripModel,
    provider: &dyn SectionProvider,
    conditions: &CoupledConditions,
    options: &CoupledOptions,
    cache: &mut SectionCache,
) -> Result<CoupledResponse, HydroError> {
    let mut rows = Vec::new();
    let summary = solve_streaming(model, provider, conditions, options, cache, &mut |row| {
        rows.push(row);
        std::ops::ControlFlow::Continue(())
    })?;
    Ok(CoupledResponse {
        hull_name: summary.hull_name,
        section_method: summary.section_method,
        options: summary.options,
        rows,
        skipped: summary.skipped,
        section_frequencies_solved: summary.section_frequencies_solved,
        station_methods: summary.station_methods,
    })
}

/// What a streamed sweep ([`solve_streaming`]) reports besides its rows.
#[derive(Debug, Clone, PartialEq)]
pub struct CoupledSummary {
    /// Hull name.
    pub hull_name: String,
    /// Section method used.
    pub section_method: String,
    /// Options used.
    pub options: CoupledOptions,
    /// Number of rows handed to the sink.
    pub rows: usize,
    /// True when the sink stopped the sweep early.
    pub stopped: bool,
    /// Conditions not solved, with the reason.
    pub skipped: Vec<SkippedCondition>,
    /// Number of distinct |ωe| at which the sections were solved.
    pub section_frequencies_solved: usize,
    /// Per station: which solver gave its coefficients, and why.
    pub station_methods: Vec<crate::section_choice::StationMethod>,
}

/// Most distinct |ωe| of a sweep whose interpolated sections are built once
/// and kept for the whole sweep (a larger sweep builds them per row).
pub const INTERP_CACHE_FREQUENCIES: usize = 4096;

/// Most |ωe| solved exactly whose sections are kept at once; a sweep with
/// more (exact sampling of a very long sweep) empties the cache when it is
/// full and solves a frequency again if it comes back (same values).
pub const EXACT_CACHE_FREQUENCIES: usize = 512;

/// [`solve_with_cache`] with the rows handed one by one to `sink`, in the
/// order speed, heading, frequency, as they are solved, instead of
/// collected: memory does not grow with the number of rows (kernels,
/// diffraction weights, diffraction kernels K_D and exact section results
/// are cached within [`KERNEL_CACHE_ENTRIES`], [`WEIGHTS_BUDGET`],
/// [`KERNELS_BUDGET`] and [`EXACT_CACHE_FREQUENCIES`]). `sink` returns `ControlFlow::Break` to
/// stop (e.g. after a write error); the summary then says `stopped`.
pub fn solve_streaming(
    model: &StripModel,
    provider: &dyn SectionProvider,
    conditions: &CoupledConditions,
    options: &CoupledOptions,
    cache: &mut SectionCache,
    sink: &mut dyn FnMut(CoupledRow) -> std::ops::ControlFlow<()>,
) -> Result<CoupledSummary, HydroError> {
    crate::error::finite("min_omega_e_nondim", options.min_omega_e_nondim)?;
    if options.min_omega_e_nondim <= 0.0 {
        return Err(HydroError::OutOfRange {
            what: "min_omega_e_nondim".into(),
            value: options.min_omega_e_nondim,
            min: f64::MIN_POSITIVE,
            max: f64::INFINITY,
        });
    }
    for &w in &conditions.omegas_rad_s {
        crate::error::positive("wave frequency omega_rad_s", w)?;
    }
    for &h in &conditions.headings_deg {
        crate::error::finite("heading_deg", h)?;
    }
    for &u in &conditions.speeds_m_s {
        check_speed(u)?;
    }
    let prepared = provider.prepare(model);
    let provider: &dyn SectionProvider = prepared.as_deref().unwrap_or(provider);
    let g = model.g_m_s2;
    let l = model.length_m;
    let min_we = options.min_omega_e_nondim * (g / l).sqrt();
    let mass = model.mass_matrix();
    let restoring = model.restoring_matrix();
    let needed = needed_frequencies(model, conditions, min_we);
    let grid = interpolation_grid(model, provider, &needed, options, cache)?;
    // the |ωe| solved exactly (not interpolated), in parallel up front when
    // they fit the exact cache
    // the interpolated sections of every needed |ωe|, built once (rows at
    // the same |ωe| share them) while they fit INTERP_CACHE_FREQUENCIES
    let interp_cache: IntMap<u64, Option<Arc<Interpolated>>> = match &grid {
        Some(gr) if needed.len() <= INTERP_CACHE_FREQUENCIES => needed
            .iter()
            .map(|&w| (w.to_bits(), gr.at(w).map(Arc::new)))
            .collect(),
        _ => IntMap::default(),
    };
    let interpolated_at = |w: f64| -> Option<Arc<Interpolated>> {
        match interp_cache.get(&w.to_bits()) {
            Some(v) => v.clone(),
            None => grid.as_ref().and_then(|gr| gr.at(w)).map(Arc::new),
        }
    };
    let exact: Vec<f64> = needed
        .iter()
        .copied()
        .filter(|&w| match interp_cache.get(&w.to_bits()) {
            Some(v) => v.is_none(),
            None => grid.as_ref().is_none_or(|gr| gr.at(w).is_none()),
        })
        .collect();
    if exact.len() <= EXACT_CACHE_FREQUENCIES {
        cache.fill(model, provider, &exact);
    }
    let grid_len = grid.as_ref().map_or(0, |gr| gr.omegas_rad_s.len());
    let classes = station_classes(model);
    let mut kernels = KernelStore::new(model, conditions);
    let n_omega = conditions.omegas_rad_s.len();
    let mut weights = DiffractionWeights::new(&classes, kernels.sin_count() * n_omega);
    let mut skipped = Vec::new();
    let mut station_methods: Vec<crate::section_choice::StationMethod> = model
        .stations
        .iter()
        .enumerate()
        .map(|(index, s)| crate::section_choice::StationMethod {
            index,
            x_m: s.x_m,
            lewis_fit: s.lewis_fit.clone(),
            conformal_fit: s.conformal_fit.clone(),
            frequencies_multipole: 0,
            frequencies_conformal_multipole: 0,
            frequencies_close_fit: 0,
            frequencies_chart: 0,
        })
        .collect();
    // e^{−ikx cos μ} per (heading, ω) and station, formed once and shared
    // by the speeds while they fit in KERNEL_CACHE_ENTRIES (else per row)
    let station_phase = |mu_deg: f64, w: f64, out: &mut Vec<Complex64>| {
        let (_, cos_mu) = mu_deg.to_radians().sin_cos();
        let k = w * w / g;
        out.clear();
        out.extend(
            model
                .stations
                .iter()
                .map(|s| Complex64::from_polar(1.0, -k * s.x_m * cos_mu)),
        );
    };
    let keep_phases = conditions
        .headings_deg
        .len()
        .saturating_mul(n_omega)
        .saturating_mul(model.stations.len())
        <= KERNEL_CACHE_ENTRIES;
    let phases: Vec<Vec<Complex64>> = if keep_phases {
        conditions
            .headings_deg
            .iter()
            .flat_map(|&mu_deg| {
                conditions.omegas_rad_s.iter().map(move |&w| {
                    let mut v = Vec::new();
                    station_phase(mu_deg, w, &mut v);
                    v
                })
            })
            .collect()
    } else {
        Vec::new()
    };
    let mut row_phase: Vec<Complex64> = Vec::new();
    let mut counted: std::collections::HashSet<u64> = std::collections::HashSet::new();
    let mut rows = 0usize;
    let mut stopped = false;
    'sweep: for &u in &conditions.speeds_m_s {
        for (hi, &mu_deg) in conditions.headings_deg.iter().enumerate() {
            let mu = mu_deg.to_radians();
            let (_, cos_mu) = mu.sin_cos();
            let sin_mu = heading_sin(mu_deg);
            let (sin_index, heading_kernels) =
                kernels.get(model, &classes, &conditions.omegas_rad_s, hi);
            for (wi, &w) in conditions.omegas_rad_s.iter().enumerate() {
                let k = w * w / g;
                let we = w - k * u * mu.cos();
                if we.abs() < min_we {
                    skipped.push(SkippedCondition {
                        speed_m_s: u,
                        heading_deg: mu_deg,
                        omega_rad_s: w,
                        omega_e_rad_s: we,
                        reason: HydroError::EncounterFrequency {
                            omega_rad_s: w,
                            omega_e_rad_s: we,
                            speed_m_s: u,
                            heading_deg: mu_deg,
                            min_rad_s: min_we,
                        },
                    });
                    continue;
                }
                let wa = we.abs();
                let interp = interpolated_at(wa);
                let secs = match &interp {
                    Some(t) => Arc::clone(&t.hydro),
                    None => {
                        if cache.len() > EXACT_CACHE_FREQUENCIES + grid_len {
                            // keep memory bounded: forget the exact results
                            // (the grid's are re-solved from the cache below)
                            cache.retain(|key| {
                                grid.as_ref().is_some_and(|gr| {
                                    gr.omegas_rad_s.iter().any(|w| w.to_bits() == key)
                                })
                            });
                            weights.clear();
                        }
                        match cache.get(model, provider, wa) {
                            Ok(v) => v,
                            Err(e) if options.skip_failed_sections => {
                                skipped.push(SkippedCondition {
                                    speed_m_s: u,
                                    heading_deg: mu_deg,
                                    omega_rad_s: w,
                                    omega_e_rad_s: we,
                                    reason: e,
                                });
                                continue;
                            }
                            Err(e) => return Err(e),
                        }
                    }
                };
                if counted.insert(wa.to_bits()) {
                    use crate::section_choice::SectionSource;
                    for (m, h) in station_methods.iter_mut().zip(secs.iter()) {
                        match h.source {
                            SectionSource::Multipole => m.frequencies_multipole += 1,
                            SectionSource::ConformalMultipole => {
                                m.frequencies_conformal_multipole += 1
                            }
                            SectionSource::CloseFit => m.frequencies_close_fit += 1,
                            SectionSource::Chart => m.frequencies_chart += 1,
                            SectionSource::ZeroSection => {}
                        }
                    }
                }
                let (a, b) = radiation_matrices(model, &secs, wa, u, options);
                let wave = WaveTerms {
                    omega_rad_s: w,
                    k_rad_m: k,
                    sin_mu,
                    cos_mu,
                    omega_index: wi,
                    kernel_set: sin_index * n_omega + wi,
                    phase: if keep_phases {
                        &phases[hi * n_omega + wi]
                    } else {
                        station_phase(mu_deg, w, &mut row_phase);
                        &row_phase
                    },
                };
                let exc = excitation(
                    model,
                    &secs,
                    interp.as_deref(),
                    &heading_kernels,
                    &wave,
                    we,
                    u,
                    options,
                    &mut weights,
                )?;
                let sys = (mass + a).map(|v| Complex64::new(-wa * wa * v, 0.0))
                    + b.map(|v| Complex64::new(0.0, wa * v))
                    + restoring.map(|v| Complex64::new(v, 0.0));
                let x = solve2(&sys, &exc.total)?;
                let (z, th) = (x[0], x[1]);
                rows += 1;
                let flow = sink(CoupledRow {
                    speed_m_s: u,
                    froude_number: u / (g * l).sqrt(),
                    heading_deg: mu_deg,
                    omega_rad_s: w,
                    wave_number_rad_m: k,
                    omega_e_rad_s: we,
                    wavelength_over_length: 2.0 * std::f64::consts::PI / (k * l),
                    reversed_time_base: we < 0.0,
                    heave_m_per_m: z.norm(),
                    heave_phase_deg: crate::waves::phase_deg_if_defined(z, 1.0),
                    pitch_rad_per_m: th.norm(),
                    pitch_over_wave_slope: th.norm() / k,
                    pitch_journee_nondim: th.norm() * l / (2.0 * std::f64::consts::PI),
                    pitch_phase_deg: crate::waves::phase_deg_if_defined(th, k),
                    heave_complex: z,
                    pitch_complex: th,
                    matrices: CoupledMatrices {
                        mass,
                        added_mass: a,
                        damping: b,
                        restoring,
                    },
                    excitation: exc,
                });
                if flow.is_break() {
                    stopped = true;
                    break 'sweep;
                }
            }
        }
    }
    Ok(CoupledSummary {
        hull_name: model.name.clone(),
        section_method: provider.label(),
        options: *options,
        rows,
        stopped,
        skipped,
        section_frequencies_solved: cache.frequencies_solved(),
        station_methods,
    })
}

/// Interpolated section data at one |ωe| ([`SectionSampling::Interpolated`],
/// [`super::provider::interpolate_sections`]'s method). The diffraction
/// kernel is linear in the potential, so where a station's four grid
/// potentials share their geometry, K_D = Σ_a w_a K_D(ψ_a) is formed from
/// the grid potentials directly (equal to K_D of the interpolated potential
/// up to rounding) and no interpolated potential is built.
#[derive(Debug)]
struct Interpolated {
    /// a33, b33 interpolated; a potential only at stations whose grid
    /// potentials differ in geometry (interpolated after resampling).
    hydro: Arc<Vec<SectionHydro>>,
    /// Per station: K_D from the grid potentials (`mixed`) or from
    /// `hydro[..].potential`.
    mixed: Vec<bool>,
    /// The stencil's grid frequencies' sections and their Lagrange weights.
    grid: Vec<Arc<Vec<SectionHydro>>>,
    weights: Vec<f64>,
}

fn same_geometry(a: &sections::ContourPotential, b: &sections::ContourPotential) -> bool {
    a.points_m == b.points_m && a.normals == b.normals && a.lengths_m == b.lengths_m
}

/// The frequency grid of [`SectionSampling::Interpolated`] or
/// [`SectionSampling::Adaptive`]: grid frequencies, their solved
/// sections (per station: `T`, the heave side's [`SectionHydro`] or the
/// lateral side's solution), and the intervals (ln ω) around failed grid
/// frequencies where the needed frequencies are solved exactly.
#[derive(Debug)]
pub(crate) struct SamplingGrid<T> {
    pub(crate) omegas_rad_s: Vec<f64>,
    pub(crate) sections: Vec<Arc<Vec<T>>>,
    pub(crate) bad: Vec<(f64, f64)>,
    /// `links[i][s]`: station `s` has its contour potentials on the same
    /// geometry at grid frequencies `i` and `i + 1` (compared once here,
    /// not per interpolated row).
    links: Vec<Vec<bool>>,
    /// Points of the Lagrange stencil the grid was built for (4: cubics).
    points: usize,
}

impl<T: GridSample> SamplingGrid<T> {
    fn new(
        omegas_rad_s: Vec<f64>,
        sections: Vec<Arc<Vec<T>>>,
        bad: Vec<(f64, f64)>,
        points: usize,
    ) -> Self {
        let links = sections
            .windows(2)
            .map(|pair| {
                pair[0]
                    .iter()
                    .zip(pair[1].iter())
                    .map(|(a, b)| {
                        (0..T::POTENTIALS).all(|i| match (a.potential(i), b.potential(i)) {
                            (Some(p), Some(q)) => same_geometry(p, q),
                            _ => false,
                        })
                    })
                    .collect()
            })
            .collect();
        SamplingGrid {
            omegas_rad_s,
            sections,
            bad,
            links,
            points,
        }
    }
}

impl<T> SamplingGrid<T> {
    /// Whether |ωe| = `omega_rad_s` is to be solved exactly: outside the
    /// grid, or inside an interval around a failed grid frequency.
    pub(crate) fn exact_at(&self, omega_rad_s: f64) -> bool {
        let t = omega_rad_s.ln();
        let (Some(&lo), Some(&hi)) = (self.omegas_rad_s.first(), self.omegas_rad_s.last()) else {
            return true;
        };
        !(lo..=hi).contains(&omega_rad_s) || self.bad.iter().any(|&(a, b)| a <= t && t <= b)
    }
}

impl SamplingGrid<SectionHydro> {
    /// Interpolated sections at |ωe| (`None`: solve it exactly).
    fn at(&self, omega_rad_s: f64) -> Option<Interpolated> {
        let t = omega_rad_s.ln();
        if self.bad.iter().any(|&(a, b)| a <= t && t <= b) {
            return None;
        }
        interpolate_at(
            &self.omegas_rad_s,
            &self.sections,
            &self.links,
            self.points,
            omega_rad_s,
        )
    }
}

/// Solves the sections at a batch of frequencies (in order; a failure per
/// frequency as an `Err`).
pub(crate) type BatchSolve<'a, T> = dyn FnMut(&[f64]) -> Vec<Result<Arc<Vec<T>>, HydroError>> + 'a;

/// The distinct |ωe| ≥ `min_we` of the sweep, sorted (the same expression
/// as the solve loop, bit for bit).
fn needed_frequencies(model: &StripModel, conditions: &CoupledConditions, min_we: f64) -> Vec<f64> {
    let g = model.g_m_s2;
    let mut needed: Vec<f64> = Vec::new();
    for &u in &conditions.speeds_m_s {
        for &mu in &conditions.headings_deg {
            let mu = mu.to_radians();
            for &w in &conditions.omegas_rad_s {
                let k = w * w / g;
                let we = (w - k * u * mu.cos()).abs();
                if we >= min_we {
                    needed.push(we);
                }
            }
        }
    }
    needed.sort_by(f64::total_cmp);
    needed.dedup();
    needed
}

/// The sampling grid for `options.sampling` over the `needed` |ωe|
/// (`None`: solve every frequency exactly).
fn interpolation_grid(
    model: &StripModel,
    provider: &dyn SectionProvider,
    needed: &[f64],
    options: &CoupledOptions,
    cache: &mut SectionCache,
) -> Result<Option<SamplingGrid<SectionHydro>>, HydroError> {
    sampling_grid_points(
        needed,
        options.sampling,
        ADAPTIVE_STENCIL,
        &mut |ws: &[f64]| {
            cache.fill(model, provider, ws);
            ws.iter().map(|&w| cache.get(model, provider, w)).collect()
        },
    )
}

/// The sampling grid for `sampling` over the `needed` |ωe| (sorted,
/// distinct), the sections solved by `solve` (`None`: solve every
/// frequency exactly). Shared by the heave side and
/// [`crate::lateral::LateralModel::prepare`].
pub(crate) fn sampling_grid<T: GridSample>(
    needed: &[f64],
    sampling: SectionSampling,
    solve: &mut BatchSolve<'_, T>,
) -> Result<Option<SamplingGrid<T>>, HydroError> {
    sampling_grid_points(needed, sampling, 4, solve)
}

/// [`sampling_grid`] with the adaptive grid built for interpolation by
/// `points`-point Lagrange stencils in ln ω (4: local cubics, the lateral
/// side; [`ADAPTIVE_STENCIL`] on the heave side). The fixed grid of
/// [`SectionSampling::Interpolated`] is the same whatever `points`.
pub(crate) fn sampling_grid_points<T: GridSample>(
    needed: &[f64],
    sampling: SectionSampling,
    points: usize,
    solve: &mut BatchSolve<'_, T>,
) -> Result<Option<SamplingGrid<T>>, HydroError> {
    match sampling {
        SectionSampling::EveryFrequency => Ok(None),
        SectionSampling::Interpolated { points } => {
            if points < 4 {
                return Err(HydroError::OutOfRange {
                    what: "SectionSampling::Interpolated points".into(),
                    value: points as f64,
                    min: 4.0,
                    max: f64::INFINITY,
                });
            }
            if needed.len() <= points {
                return Ok(None);
            }
            let (lo, hi) = (needed[0].ln(), needed[needed.len() - 1].ln());
            let grid: Vec<f64> = (0..points)
                .map(|i| (lo + (hi - lo) * i as f64 / (points - 1) as f64).exp())
                .collect();
            let mut sections = Vec::with_capacity(points);
            for v in solve(&grid) {
                match v {
                    Ok(v) => sections.push(v),
                    Err(_) => return Ok(None),
                }
            }
            Ok(Some(SamplingGrid::new(grid, sections, Vec::new(), 4)))
        }
        SectionSampling::Adaptive { tolerance } => {
            if !(tolerance.is_finite() && tolerance > 0.0) {
                return Err(HydroError::OutOfRange {
                    what: "SectionSampling::Adaptive tolerance".into(),
                    value: tolerance,
                    min: f64::MIN_POSITIVE,
                    max: f64::INFINITY,
                });
            }
            Ok(adaptive_grid(needed, tolerance, points, solve).map(
                |(omegas_rad_s, sections, bad)| {
                    SamplingGrid::new(omegas_rad_s, sections, bad, points)
                },
            ))
        }
    }
}

/// Lagrange weights at `t` for the nodes `xs` (any count ≥ 1).
fn lagrange_weights(xs: &[f64], t: f64) -> Vec<f64> {
    (0..xs.len())
        .map(|a| {
            (0..xs.len())
                .filter(|&b| b != a)
                .map(|b| (t - xs[b]) / (xs[a] - xs[b]))
                .product()
        })
        .collect()
}

/// The adaptive grid of [`SectionSampling::Adaptive`] over the needed
/// |ωe| (sorted, distinct): grid frequencies and their solved sections, or
/// `None` when every frequency should rather be solved exactly (few
/// frequencies, a grid as large as the sweep, or a failed grid solve).
///
/// A grid frequency whose section solve fails (e.g. a close-fit refusal
/// at one station) is left out; the interval it would have split is not
/// refined, and the needed frequencies inside it are solved exactly
/// (listed in the returned intervals, ln ω), so that a failure stays
/// where it is.
#[allow(clippy::type_complexity)]
fn adaptive_grid<T: GridSample>(
    needed: &[f64],
    tolerance: f64,
    points: usize,
    solve: &mut BatchSolve<'_, T>,
) -> Option<(Vec<f64>, Vec<Arc<Vec<T>>>, Vec<(f64, f64)>)> {
    if needed.len() < 8 {
        return None;
    }
    let (lo, hi) = (needed[0].ln(), needed[needed.len() - 1].ln());
    let step0 = if points == 4 {
        ADAPTIVE_INITIAL_STEP
    } else {
        ADAPTIVE_INITIAL_STEP_QUINTIC
    };
    let min_nodes = if points == 4 { 4 } else { points + 1 };
    let n0 = (((hi - lo) / step0).ceil() as usize + 1).max(min_nodes);
    // (quintic stencils: a first grid of more than half the exact solves
    // saves too little to give up exactness, e.g. a few conditions whose
    // rows must equal those of single runs)
    if n0 >= needed.len() || (points != 4 && 2 * n0 > needed.len()) {
        return None;
    }
    let mut nodes: Vec<(f64, Arc<Vec<T>>)> = Vec::with_capacity(2 * n0);
    // the end nodes are exactly the needed extremes
    let first: Vec<f64> = (0..n0)
        .map(|i| match i {
            0 => needed[0],
            i if i == n0 - 1 => needed[needed.len() - 1],
            i => (lo + (hi - lo) * i as f64 / (n0 - 1) as f64).exp(),
        })
        .collect();
    // intervals (ln ω) around failed grid frequencies: not interpolated
    let mut bad: Vec<(f64, f64)> = Vec::new();
    for ((i, &w), v) in first.iter().enumerate().zip(solve(&first)) {
        match v {
            Ok(v) => nodes.push((w.ln(), v)),
            Err(_) => {
                let left = if i > 0 { first[i - 1].ln() } else { w.ln() };
                let right = first.get(i + 1).map_or(w.ln(), |x| x.ln());
                bad.push((left, right));
            }
        }
    }
    if nodes.len() < min_nodes {
        return None;
    }
    // per node (by the address of its sections) and station × potential:
    // an id of the potential's point set (usize::MAX: none), equal ids for
    // equal point sets, so that the estimate compares integers
    let (nc, np) = (T::COEFFICIENTS, T::POTENTIALS);
    let mut geo_reps: Vec<Vec<Vec<(f64, f64)>>> = Vec::new();
    // per interval (its stencils' nodes and midpoint, bits): the raw
    // stencil differences of every station (see the loop below)
    let mut raw_memo: std::collections::HashMap<Vec<u64>, Vec<f64>> =
        std::collections::HashMap::new();
    let mut geo_ids: IntMap<usize, Vec<usize>> = IntMap::default();
    loop {
        let n = nodes.len();
        let stations = nodes[0].1.len();
        geo_reps.resize(stations * np, Vec::new());
        for (_, secs) in &nodes {
            let key = Arc::as_ptr(secs) as usize;
            if geo_ids.contains_key(&key) {
                continue;
            }
            let mut ids = vec![usize::MAX; stations * np];
            for (s, h) in secs.iter().enumerate() {
                for i in 0..np {
                    if let Some(p) = h.potential(i) {
                        let reps = &mut geo_reps[s * np + i];
                        ids[s * np + i] = match reps.iter().position(|r| *r == p.points_m) {
                            Some(id) => id,
                            None => {
                                reps.push(p.points_m.clone());
                                reps.len() - 1
                            }
                        };
                    }
                }
            }
            geo_ids.insert(key, ids);
        }
        let node_geo: Vec<&[usize]> = nodes
            .iter()
            .map(|(_, secs)| geo_ids[&(Arc::as_ptr(secs) as usize)].as_slice())
            .collect();
        // per station: the largest |coefficient| (a33, b33 on the heave
        // side) and |ψ| of each potential over the grid
        let mut scale = vec![vec![0.0f64; nc + np]; stations];
        for (_, secs) in &nodes {
            for (sc, h) in scale.iter_mut().zip(secs.iter()) {
                for (i, v) in sc.iter_mut().take(nc).enumerate() {
                    *v = v.max(h.coefficient(i).abs());
                }
                for i in 0..np {
                    if let Some(p) = h.potential(i) {
                        // the largest |ψ|², its root taken below
                        for v in &p.potential_m {
                            sc[nc + i] = sc[nc + i].max(v.norm_sqr());
                        }
                    }
                }
            }
        }
        let value_at = |stencil: &[usize], t: f64| {
            let xs: Vec<f64> = stencil.iter().map(|&k| nodes[k].0).collect();
            (lagrange_weights(&xs, t), stencil.to_vec())
        };
        let mut insert: Vec<(f64, f64, f64)> = Vec::new();
        for j in 0..n - 1 {
            let t = 0.5 * (nodes[j].0 + nodes[j + 1].0);
            // the stencil the interpolation uses, and the other cubic (or
            // the parabola) through the interval
            let (used, other) = if points == 4 {
                let start = j.saturating_sub(1).min(n - 4);
                let used: Vec<usize> = (start..start + 4).collect();
                let other: Vec<usize> = if start >= 1 {
                    (start - 1..start + 3).collect()
                } else if start + 5 <= n && start < j {
                    (start + 1..start + 5).collect()
                } else if j >= 1 {
                    vec![j - 1, j, j + 1]
                } else {
                    vec![j, j + 1, j + 2]
                };
                (used, other)
            } else {
                // the stencil of the rows (stencil_start), and the one
                // shifted by a node (or, at the ends, one node fewer)
                let p = points;
                let start = stencil_start(j, n, p);
                let used: Vec<usize> = (start..start + p).collect();
                let other: Vec<usize> = if start >= 1 {
                    (start - 1..start + p - 1).collect()
                } else if start + p < n && start < j {
                    (start + 1..start + p + 1).collect()
                } else {
                    let s = stencil_start(j, n, p - 1);
                    (s..s + p - 1).collect()
                };
                (used, other)
            };
            let (wu, su) = value_at(&used, t);
            let (wo, so) = value_at(&other, t);
            // The raw differences of the two stencils per station (the
            // coefficients', and the largest |Δψ|² of each potential: −1
            // where not compared) depend only on the stencils' nodes, so a
            // pass reuses those of the intervals it has already seen; they
            // are normalised by the current scales below, with the same
            // arithmetic as computing them afresh.
            let key: Vec<u64> = su
                .iter()
                .chain(&so)
                .map(|&k| nodes[k].0.to_bits())
                .chain(std::iter::once(t.to_bits()))
                .collect();
            let raw = raw_memo.entry(key).or_insert_with(|| {
                let mut raw = Vec::with_capacity(stations * (nc + np));
                for s in 0..stations {
                    let f = |w: &[f64], st: &[usize], i: usize| -> f64 {
                        w.iter()
                            .zip(st)
                            .map(|(wk, &k)| wk * nodes[k].1[s].coefficient(i))
                            .sum()
                    };
                    for i in 0..nc {
                        raw.push((f(&wu, &su, i) - f(&wo, &so, i)).abs());
                    }
                    // potentials: only where every node of both stencils
                    // shares the point set (refined panels change it at
                    // short waves)
                    for i in 0..np {
                        let g0 = node_geo[su[0]][s * np + i];
                        let same = g0 != usize::MAX
                            && su.iter().chain(&so).all(|&k| node_geo[k][s * np + i] == g0);
                        let pots: Option<Vec<&sections::ContourPotential>> = if same {
                            su.iter()
                                .chain(&so)
                                .map(|&k| nodes[k].1[s].potential(i))
                                .collect()
                        } else {
                            None
                        };
                        raw.push(match pots {
                            Some(pots) => {
                                let (pu, po) = pots.split_at(su.len());
                                let m = pots[0].potential_m.len();
                                let mut worst: f64 = 0.0;
                                for q in 0..m {
                                    let mut d = num_complex::Complex64::new(0.0, 0.0);
                                    for (wk, p) in wu.iter().zip(pu) {
                                        d += *wk * p.potential_m[q];
                                    }
                                    for (wk, p) in wo.iter().zip(po) {
                                        d -= *wk * p.potential_m[q];
                                    }
                                    worst = worst.max(d.norm_sqr());
                                }
                                worst
                            }
                            None => -1.0,
                        });
                    }
                }
                raw
            });
            let mut err: f64 = 0.0;
            for (s, sc) in scale.iter().enumerate() {
                let r = &raw[s * (nc + np)..(s + 1) * (nc + np)];
                for (i, &c) in sc.iter().take(nc).enumerate() {
                    if c > 0.0 {
                        err = err.max(r[i] / c);
                    }
                }
                for i in 0..np {
                    // (largest |Δψ|²)/(largest |ψ|²), compared as squares
                    if r[nc + i] >= 0.0 && sc[nc + i] > 0.0 {
                        err = err.max((r[nc + i] / sc[nc + i]).sqrt());
                    }
                }
            }
            let blocked = bad.iter().any(|&(a, b)| a <= t && t <= b);
            if err > tolerance && nodes[j + 1].0 - nodes[j].0 > ADAPTIVE_MIN_STEP && !blocked {
                insert.push((t, nodes[j].0, nodes[j + 1].0));
            }
        }
        if insert.is_empty() {
            break;
        }
        if n + insert.len() >= needed.len() {
            return None;
        }
        let more: Vec<f64> = insert.iter().map(|t| t.0.exp()).collect();
        for ((t, left, right), v) in insert.into_iter().zip(solve(&more)) {
            match v {
                Ok(v) => nodes.push((t, v)),
                Err(_) => bad.push((left, right)),
            }
        }
        nodes.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    Some((
        nodes.iter().map(|(t, _)| t.exp()).collect(),
        nodes.into_iter().map(|(_, v)| v).collect(),
        bad,
    ))
}

/// First node of the `p`-point stencil of the interval `j` (nodes `j`,
/// `j + 1`) of `n` grid nodes: centred (p/2 − 1 nodes to the left), shifted
/// inwards at the ends.
fn stencil_start(j: usize, n: usize, p: usize) -> usize {
    j.saturating_sub(p / 2 - 1).min(n - p)
}

/// [`Interpolated`] at `omega_rad_s` by `points`-point Lagrange stencils
/// in ln ω (`None` where [`super::provider::interpolate_sections`] would
/// fail).
#[allow(clippy::needless_range_loop)] // `s` indexes the stations of several grids
fn interpolate_at(
    grid_rad_s: &[f64],
    grid_sections: &[Arc<Vec<SectionHydro>>],
    links: &[Vec<bool>],
    points: usize,
    omega_rad_s: f64,
) -> Option<Interpolated> {
    let (idx, w): (Vec<usize>, Vec<f64>) = if points == 4 {
        let (idx, w) = lagrange_stencil(grid_rad_s, grid_sections, omega_rad_s)?;
        (idx.to_vec(), w.to_vec())
    } else {
        let n = grid_rad_s.len();
        if n < points || grid_sections.len() != n {
            return None;
        }
        let j = grid_rad_s
            .partition_point(|&g| g <= omega_rad_s)
            .saturating_sub(1)
            .min(n - 2);
        let start = stencil_start(j, n, points);
        let idx: Vec<usize> = (start..start + points).collect();
        let xs: Vec<f64> = idx.iter().map(|&i| grid_rad_s[i].ln()).collect();
        (idx, lagrange_weights(&xs, omega_rad_s.ln()))
    };
    let stations = grid_sections[idx[0]].len();
    let mut hydro = Vec::with_capacity(stations);
    let mut mixed = Vec::with_capacity(stations);
    let mut hs: Vec<&SectionHydro> = Vec::with_capacity(idx.len());
    for s in 0..stations {
        hs.clear();
        for &i in &idx {
            hs.push(grid_sections.get(i)?.get(s)?);
        }
        let (a33, b33) = hs.iter().zip(&w).fold((0.0, 0.0), |(a, b), (h, &wa)| {
            (a + wa * h.a33_kg_per_m, b + wa * h.b33_kg_per_m_s)
        });
        let with_potential = hs.iter().filter(|h| h.potential.is_some()).count();
        let (potential, mix) = if with_potential == 0 {
            (None, false)
        } else if with_potential < hs.len() {
            return None;
        } else if points != 4 || idx[..idx.len() - 1].iter().all(|&i| links[i][s]) {
            // K_D = Σ_a w_a K_D(ψ_a) from the grid potentials: where they
            // share their point set (equal geometry is transitive: the links
            // of the stencil) it equals K_D of the interpolated potential up
            // to rounding; where they do not (a multipole truncation level
            // or close-fit panelling that changes with ξ; quintic stencils)
            // each grid potential's K_D is taken on its own points (the
            // exact quadrature of each) rather than of one potential
            // resampled onto a common point set
            (None, true)
        } else {
            let pots: Vec<&sections::ContourPotential> =
                hs.iter().filter_map(|h| h.potential.as_ref()).collect();
            (Some(interpolate_potential_n(&pots, &w)?), false)
        };
        let source = if hs[1..].iter().all(|h| h.source == hs[0].source) {
            hs[0].source
        } else {
            hs[1].source
        };
        hydro.push(SectionHydro {
            a33_kg_per_m: a33,
            b33_kg_per_m_s: b33,
            potential,
            source,
        });
        mixed.push(mix);
    }
    Some(Interpolated {
        hydro: Arc::new(hydro),
        mixed,
        grid: idx.iter().map(|&i| Arc::clone(&grid_sections[i])).collect(),
        weights: w,
    })
}

/// Cramer's rule for the 2×2 complex system, with a relative singularity
/// check.
fn solve2(
    m: &Matrix2<Complex64>,
    f: &Vector2<Complex64>,
) -> Result<Vector2<Complex64>, HydroError> {
    let det = m[(0, 0)] * m[(1, 1)] - m[(0, 1)] * m[(1, 0)];
    let scale = (m[(0, 0)] * m[(1, 1)]).norm() + (m[(0, 1)] * m[(1, 0)]).norm();
    if !det.is_finite() || det.norm() <= 1e-12 * scale {
        return Err(HydroError::Degenerate {
            what: "determinant of the heave-pitch system (relative)".into(),
            value: if scale > 0.0 { det.norm() / scale } else { 0.0 },
        });
    }
    Ok(Vector2::new(
        (f[0] * m[(1, 1)] - m[(0, 1)] * f[1]) / det,
        (m[(0, 0)] * f[1] - m[(1, 0)] * f[0]) / det,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diffraction_kernel_caches_give_the_direct_kernel() {
        // the dense table (2 kernel sets) and the hash map (a table too
        // large for DENSE_KERNELS), on a miss and on a hit, against
        // diffraction_kernel of each potential, bit for bit
        let hull = crate::Hull::wigley(crate::WigleyVariant::III, 11).unwrap();
        let model = StripModel::from_hull(&hull).unwrap();
        let provider = crate::coupled::DirectSections::auto();
        let mut cache = SectionCache::new();
        let secs = cache.get(&model, &provider, 6.0).unwrap();
        let classes = station_classes(&model);
        let mut dense = DiffractionWeights::new(&classes, 2);
        let mut hashed = DiffractionWeights::new(&classes, DENSE_KERNELS);
        let mut checked = 0;
        for _ in 0..2 {
            for (set, (k, sin_mu)) in [(2.0, 0.0), (2.0, 0.5)].into_iter().enumerate() {
                for w in [&mut dense, &mut hashed] {
                    let ids = w.ids(&secs);
                    for (s, h) in secs.iter().enumerate() {
                        let (Some(pot), Some(id)) = (&h.potential, ids.ids[s]) else {
                            continue;
                        };
                        let got = w.kernel(&secs, ids.slot, s, id, set, k, sin_mu).unwrap();
                        let want = super::super::excitation::diffraction_kernel(pot, k, sin_mu);
                        assert_eq!(got.re.to_bits(), want.re.to_bits(), "{s} {set}");
                        assert_eq!(got.im.to_bits(), want.im.to_bits(), "{s} {set}");
                        checked += 1;
                    }
                }
            }
        }
        assert!(checked >= 8 * 9, "{checked}");
        assert!(!dense.dense.is_empty() && dense.kernels.is_empty());
        assert!(hashed.dense.is_empty() && !hashed.kernels.is_empty());
    }
}
