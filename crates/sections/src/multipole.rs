//! Ursell–Tasai multipole solution for a heaving Lewis form in deep water
//! (Ursell 1949; Tasai 1959; Journée & Adegeest 2003, SEAWAY theoretical
//! manual §3.2), with corner functions added to the basis. Formulation
//! derived here from first principles; notation:
//!
//! * Physical plane Z = x + i y, x horizontal, **y down**, fluid in y > 0.
//!   Mapping (scale factor M = 1 internally) Z = ζ + a1/ζ + a3/ζ³; the body
//!   is |ζ| = 1, ζ = e^{iψ}, ψ = 0 at the waterline (x = b = 1 + a1 + a3),
//!   ψ = π/2 at the keel. The free surface y = 0 is the real ζ axis.
//! * Time factor e^{−iωt} internally (converted to the project's e^{+iωt} in
//!   [`ContourPotential`]); K = ω²/g, KM = ξ/(1 + a1 + a3); free-surface
//!   condition Kφ + ∂φ/∂y = 0 on y = 0.
//!
//! Potential φ = p₀ [Re S(Z) + i π e^{−Ky} cos Kx] + Σ_j p_j Re T[f_j](ζ),
//! with
//!
//! * the wave source S(Z) = PV∫₀^∞ e^{ikZ}/(k − K) dk = −e^{−w} Ei(w),
//!   w = −iKZ (far field Re S → −π e^{−Ky} sin K|x|, so the bracket is an
//!   outgoing wave iπ e^{−Ky + iK|x|});
//! * the wave-free operator T[f] = f − iKM ∫_ζ^∞ f(t) Z′(t) dt, which turns
//!   any f analytic outside the unit circle, real on the real axis and
//!   O(ζ^{−2}) at infinity into a function satisfying the free-surface
//!   condition exactly (on ζ = ρ real: ∂φ/∂y = −Im(T′/Z′) = −KM f = −KM φ);
//!   with Z′ = 1 − a1 ζ^{−2} − 3a3 ζ^{−4}, T[f] = f − iKM (I₀ − a1 I₂ − 3a3 I₄),
//!   I_j(ζ) = ∫_ζ^∞ f(t) t^{−j} dt;
//! * the symmetric regular multipoles f = ζ^{−2m}, m = 1..N (Ursell's
//!   W_m = ζ^{−2m} − iKM [ζ^{−(2m−1)}/(2m−1) − a1 ζ^{−(2m+1)}/(2m+1)
//!   − 3a3 ζ^{−(2m+3)}/(2m+3)]);
//! * five **corner functions** g_k = (1 − u)^k ln(1 − u), u = ζ^{−2},
//!   k = 2..6 (see below), whose I_j are elementary:
//!   ∫_ζ^∞ t^{−n} ln(1 − t^{−2}) dt = [ζ^{1−n} ln(1 − ζ^{−2}) + 2 S_n]/(n − 1)
//!   for even n ≥ 0, S_n = artanh(1/ζ) − Σ_{q odd < n} ζ^{−q}/q.
//!
//! **Why the corner functions.** Where the body meets the free surface
//! (ζ = ±1) the two boundary conditions are incompatible at second order:
//! in local polar coordinates (r, α) of the right-angled corner the body
//! condition prescribes ∂φ/∂n ∝ r (the normal turns with the curvature),
//! which resonates with the Neumann–Robin eigenfunction r² cos 2α, so the
//! exact potential contains Re[c (ζ − 1)² ln(ζ − 1)] (and higher
//! (ζ − 1)^k ln terms). This is physical, not an artefact of the method:
//! with regular multipoles alone C_N and Ā_N converge only like N⁻²
//! (semicircle, ξ = 1: Ā_40 still 1.4e-4 high). With g_2..g_6 in the basis
//! the series converges geometrically again: 8 regular multipoles give
//! 1e-7 for the semicircle.
//!
//! Body condition (unit upward velocity) in stream-function form:
//! Im-conjugate ψ_s of every term, ψ_s = x on the contour (the stream function
//! is odd in x, so the constant vanishes at the keel). It is imposed in the
//! least-squares sense at the Gauss–Legendre nodes in ψ ∈ (0, π/2), rows
//! weighted by √(Gauss weight) (a discrete L² norm on the contour), and
//! solved by one Householder QR. All basis values at the nodes are
//! form- and frequency-independent tables (f, I₀, I₂, I₄), built once per
//! truncation level; per solve only the source term is evaluated anew.
//!
//! Force: the pressure is p = iωρφ, so the heave force per unit velocity is
//! 2iωρ I with I = ∫₀^b φ dx along the contour; a33 = 2ρ Re I and
//! b33 = 2ωρ Im I, hence C = 4 Re I/(π b²).
//!
//! **Amplitude ratio by the Haskind relation.** Green's second identity
//! for φ and the regular standing wave φ₀ = e^{−Ky} cos Kx (which meets the
//! same free-surface condition) over the fluid leaves only the body and
//! the far field, where φ → iπp₀ e^{−Ky + iK|x|}; the two vertical
//! control lines give π p₀, so
//! π|p₀| = |∮_body (φ ∂φ₀/∂n − φ₀ ∂φ/∂n) ds| and
//! Ā = πK|p₀| = K |∮_body (φ ∂φ₀/∂n − φ₀ ∂φ/∂n) ds|
//! (the 2D Haskind relation, e.g. Newman 1962, J. Ship Res. 6(1); here
//! derived directly). The body integral uses the potential on the body,
//! which converges as fast as C; the far-field value πK|p₀| (the source
//! coefficient itself, [`MultipoleHeave::amplitude_ratio_far_field`])
//! converges much more slowly at high ξ, because the wave source is then a
//! small part of a potential dominated by the wave-free terms (e.g. B/T 0.3,
//! β 0.6, ξ 100: far field 1.90e-3 at N = 64, 1.85e-3 at N = 96, 1.835e-3 at
//! N = 160). Both are returned; they agree at low ξ to 1e-7. Energy
//! conservation requires Im I = π²|p₀|²/2 — reported as
//! [`MultipoleHeave::energy_defect`] (a relative number, large when Ā is
//! tiny).
//!
//! **Truncation (automatic).** Levels of N = 12, 16, 24, 32, 48, 64, 96,
//! 128, 192, 256 regular multipoles (plus the 5 corner functions, with
//! 32 … 520 Gauss points, about 2N + 8) are tried in turn; the levels
//! above 64 are only reached at high ξ by deep narrow forms (B/T ≤ 0.6 at
//! ξ ≳ 50), so the cost at low ξ is unchanged. One QR gives C and both Ā
//! for every truncation of the basis; a level is accepted when, with N
//! regular multipoles, (i) C and the Haskind Ā agree with every truncation
//! N − 1, …, N − 4, (ii) so does the far-field Ā, and (iii) the Haskind
//! and far-field Ā agree with each other, all within [`TOLERANCE`]
//! (absolute on Ā, relative to max(1, C) on C). Test (iii) is an
//! independent check: at high ξ a sequence of truncations can settle on a
//! wrong Ā at small N (the waterline boundary layer of width ~1/K is not
//! yet resolved), which (i) alone does not detect. Checked against N = 160
//! with 600 points on B/T 0.2 … 6 × β 0.5 … 1 × ξ 3 … 100 (408 cases): all
//! converge, largest error 2.5e-5 (absolute on Ā, relative to max(1, C)
//! on C). If no level converges, [`SectionError::NoConvergence`] names the
//! form, ξ and the change reached (in practice only near the cusp limit
//! σ → σ_max of very narrow or very wide forms).
//!
//! **Conditioning at high ξ.** The wave-free columns grow like K (the
//! K·I_j part dominates f); Householder QR is invariant to column scaling
//! up to rounding, and with 1e-5 tolerances on C and Ā and K ≤ ~200 (in
//! mapping units) the loss of log₁₀K digits is harmless: the 160/600
//! reference agrees with 128/400 to better than 1e-5 everywhere checked.

use std::f64::consts::{FRAC_PI_2, PI};
use std::sync::OnceLock;

use num_complex::Complex64;

use crate::conformal::MAX_COEFFICIENTS;
use crate::{ConformalForm, ContourPotential, HeaveCoefficients, LewisForm, SectionError};

/// Smallest admissible ξ = ω²B/(2g). 2D heave added mass grows like
/// ln(1/ξ) as ξ → 0 and has no finite limit (C ≈ 14.7 at 1e-8); strip
/// theory still needs the values down there, because a sweep in following
/// seas passes through ωe = 0 (the coupled model cuts off at
/// |ωe|√(L/g) = 0.02, where the end stations of a ship are near ξ = 1e-7).
/// The series converges at the same truncation as at ξ = 1e-3 and agrees
/// with close-fit on the same contour within 3e-6 relative in C and 1e-6
/// in Ā down to 1e-8 (test `low_frequency_limit_matches_close_fit`).
pub const XI_MIN: f64 = 1e-8;
/// Largest admissible ξ = ω²B/(2g) (wave length λ = πB/ξ ≈ B/32). At
/// ξ = 100 every form of B/T 0.2 … 6 × β 0.5 … 1 checked converges within
/// [`MAX_TERMS`] basis functions (deep narrow forms need up to 261); C is
/// there within ~1 % of C∞ for most forms (C − C∞ = O(1/ξ), see the tests)
/// and beyond it strip theory's short-wave errors dominate anyway.
pub const XI_MAX: f64 = 100.0;
/// Convergence tolerance on C and Ā between successive truncations.
pub const TOLERANCE: f64 = 1e-5;
/// Largest number of basis functions (regular multipoles plus the corner
/// functions) tried before reporting non-convergence.
pub const MAX_TERMS: usize = LEVELS[LEVELS.len() - 1].0 + NS;

/// Detailed multipole result.
#[derive(Debug, Clone, PartialEq)]
pub struct MultipoleHeave {
    /// C and Ā at ξ.
    pub coefficients: HeaveCoefficients,
    /// Number of basis functions used (regular multipoles plus corner
    /// functions, after convergence).
    pub terms: usize,
    /// Amplitude ratio from the near-field damping, K√(2 Im I), i.e. the Ā
    /// that makes b33 = ρg²Ā²/ω³ hold with b33 from the pressure integral.
    /// Differs from `coefficients.amplitude_ratio` (Haskind) only by
    /// truncation error.
    pub amplitude_ratio_near_field: f64,
    /// Amplitude ratio from the far-field wave, πK|p₀| (the coefficient
    /// of the wave source). Equal to the Haskind Ā up to truncation error;
    /// at high ξ it converges more slowly (see the module docs).
    pub amplitude_ratio_far_field: f64,
    /// Relative energy defect |Im I − π²|p₀|²/2| / (π²|p₀|²/2) of the
    /// accepted solution.
    pub energy_defect: f64,
    /// Root-mean-square residual of the stream-function condition relative
    /// to the half beam.
    pub residual_rms: f64,
}

/// Heave coefficients C = a33/(ρπB²/8) and Ā (b33 = ρg²Ā²/ω³) of a Lewis
/// form at ξ = ω²B/(2g) in deep water by the Ursell–Tasai multipole method.
///
/// * `form` — a valid Lewis form (from [`LewisForm::from_h0_sigma`])
/// * `xi` — ξ = ω²B/(2g), dimensionless, [`XI_MIN`] ..= [`XI_MAX`]
///
/// Errors: [`SectionError::NotFinite`], [`SectionError::OutOfRange`] for ξ,
/// [`SectionError::InvalidLewisForm`] for hand-made invalid forms,
/// [`SectionError::NoConvergence`] if C and Ā with up to [`MAX_TERMS`]
/// basis functions do not settle within [`TOLERANCE`].
pub fn heave(form: &LewisForm, xi: f64) -> Result<HeaveCoefficients, SectionError> {
    validate(form, xi)?;
    Ok(solve(&[form.a1, form.a3], xi, &|| lewis_name(form))?
        .0
        .coefficients)
}

/// As [`heave`], with diagnostics (terms used, energy check).
pub fn heave_detailed(form: &LewisForm, xi: f64) -> Result<MultipoleHeave, SectionError> {
    validate(form, xi)?;
    Ok(solve(&[form.a1, form.a3], xi, &|| lewis_name(form))?.0)
}

/// Heave coefficients C = a33/(ρπB²/8) and Ā of an N-parameter conformal
/// section ([`ConformalForm`], e.g. from [`crate::conformal::fit`] of a
/// station's offsets) at ξ = ω²B/(2g): the same multipole solution as
/// [`heave`] with the wave-free operator of the general mapping,
/// T[f] = f − iKM (I₀ − Σₙ (2n−1) a_{2n−1} I_{2n}) (module docs). For the
/// Lewis form ([`ConformalForm::from_lewis`]) it equals [`heave`] to
/// rounding.
///
/// * `form` — 1 ..= [`MAX_COEFFICIENTS`] finite coefficients, half beam and
///   draught > 0 ([`ConformalForm::validate`]); the caller is responsible
///   for the mapping being univalent (a simple contour)
/// * `xi` — ξ = ω²B/(2g), dimensionless, [`XI_MIN`] ..= [`XI_MAX`]
///
/// Errors as [`heave`], with [`ConformalForm::validate`]'s for the form.
pub fn heave_mapped(form: &ConformalForm, xi: f64) -> Result<HeaveCoefficients, SectionError> {
    Ok(heave_mapped_detailed(form, xi)?.coefficients)
}

/// As [`heave_mapped`], with diagnostics.
pub fn heave_mapped_detailed(
    form: &ConformalForm,
    xi: f64,
) -> Result<MultipoleHeave, SectionError> {
    validate_xi(xi)?;
    MappedMultipole::new(form)?.heave_detailed(xi)
}

/// As [`heave`], and the radiation potential on the wetted contour in the
/// convention of [`ContourPotential`] (e^{+iωt}, unit upward heave
/// velocity, y to port, z up), at the Gauss points of the half
/// contour from the waterline to the keel (quadrature weights as
/// `lengths_m`, so that Σ φ n_z l = ∫ φ n_z ds over the half contour).
///
/// * `beam_m` — waterline beam B, m, finite and > 0
/// * `g_m_s2` — gravity, m/s², finite and > 0 (only validated: at fixed ξ
///   and B the potential per unit velocity does not depend on g)
pub fn heave_with_potential(
    form: &LewisForm,
    xi: f64,
    beam_m: f64,
    g_m_s2: f64,
) -> Result<(HeaveCoefficients, ContourPotential), SectionError> {
    validate(form, xi)?;
    with_potential(&[form.a1, form.a3], xi, beam_m, g_m_s2, &|| {
        lewis_name(form)
    })
}

/// As [`heave_mapped`], and the radiation potential on the wetted contour
/// (as [`heave_with_potential`]).
pub fn heave_mapped_with_potential(
    form: &ConformalForm,
    xi: f64,
    beam_m: f64,
    g_m_s2: f64,
) -> Result<(HeaveCoefficients, ContourPotential), SectionError> {
    validate_xi(xi)?;
    MappedMultipole::new(form)?.heave_with_potential(xi, beam_m, g_m_s2)
}

/// A conformal form prepared for solves at many frequencies (a hull
/// station in a sweep): per truncation level, the form's combinations of
/// the level tables, (Re I₀ − Σₙ (2n−1) a_{2n−1} Re I_{2n}) for the stream
/// function, the same of Im for the potential and the force moments, are
/// built once on first use, so that a solve only forms
/// Im T = Im f − K·(…) and evaluates the wave source at the nodes. The
/// truncation starts at the first level with at least 2N regular
/// multipoles ([`MappedMultipole::start_level`]; N-coefficient forms with
/// N ≥ 8 never converge below it), so the result depends on the form and
/// ξ only, never on the order of the calls. Results equal those of
/// [`heave_mapped`] with that start.
#[derive(Debug)]
pub struct MappedMultipole {
    form: ConformalForm,
    start: usize,
    levels: Vec<OnceLock<FormLevel>>,
}

/// One level's tables combined for one form.
#[derive(Debug)]
struct FormLevel {
    /// `nt × np`: √w·(Re I₀ − Σₙ (2n+1) aₙ Re I_{2n+2}); Im T[f] =
    /// √w Im f − k·(this).
    a1: Vec<f64>,
    /// `nt × np`: Im I₀ − Σₙ (2n+1) aₙ Im I_{2n+2}; Re T[f] = Re f + k·(this).
    p1: Vec<f64>,
    /// Force integrals J_j = f0_j + k f1_j.
    f0: Vec<f64>,
    f1: Vec<f64>,
    /// Per node: x, y (down), dx/dψ, dy/dψ.
    geom: Vec<[f64; 4]>,
    /// `nt × np`, contiguous copies of the level's first table entries:
    /// √w Im f (stream function) and Re f (potential).
    s0: Vec<f64>,
    q0: Vec<f64>,
}

impl MappedMultipole {
    /// Prepares `form` (validated by [`ConformalForm::validate`]; the
    /// caller is responsible for its being univalent,
    /// [`ConformalForm::defect`]).
    pub fn new(form: &ConformalForm) -> Result<Self, SectionError> {
        form.validate()?;
        let n = form.coefficients.len();
        Ok(Self {
            form: form.clone(),
            start: Self::start_level(n),
            levels: (0..LEVELS.len()).map(|_| OnceLock::new()).collect(),
        })
    }

    /// The first truncation level tried for an N-coefficient form: the
    /// first with at least 2N regular multipoles when N ≥ 3 (the Lewis
    /// form, N = 2, starts at the first level as [`heave`] does).
    pub fn start_level(n: usize) -> usize {
        if n <= 2 {
            return 0;
        }
        LEVELS
            .iter()
            .position(|&(nr, _)| nr >= 2 * n)
            .unwrap_or(LEVELS.len() - 1)
    }

    /// The prepared form.
    pub fn form(&self) -> &ConformalForm {
        &self.form
    }

    fn form_level(&self, index: usize) -> &FormLevel {
        self.levels[index].get_or_init(|| {
            let lev = level(index);
            let a = &self.form.coefficients;
            let (np, nt) = (lev.np, lev.nt);
            // (2n+1) aₙ once (the same products as forming them per entry)
            let q: Vec<f64> = a
                .iter()
                .enumerate()
                .map(|(n, &an)| (2 * n + 1) as f64 * an)
                .collect();
            let combine = |t: &[f64; W]| {
                let mut acc = t[1];
                for (qn, tn) in q.iter().zip(&t[2..]) {
                    acc -= qn * tn;
                }
                acc
            };
            let a1 = lev.stream.iter().map(combine).collect();
            let p1 = lev.pot.iter().map(combine).collect();
            let mut ws = [0.0; MAX_COEFFICIENTS];
            ws[0] = 1.0 + a[0];
            for (n, &an) in a.iter().enumerate().skip(1) {
                ws[n] = (2 * n + 1) as f64 * an;
            }
            let (mut f0, mut f1) = (Vec::with_capacity(nt), Vec::with_capacity(nt));
            for mom in &lev.moments {
                let (mut s0, mut s1) = (0.0, 0.0);
                for (m, w) in mom.iter().zip(&ws).take(a.len()) {
                    s0 += w * m[0];
                    s1 += w * combine(m);
                }
                f0.push(s0);
                f1.push(s1);
            }
            let geom = (0..np)
                .map(|i| {
                    let (x, y, dx, dy) = contour(a, &lev.trig[i]);
                    [x, y, dx, dy]
                })
                .collect();
            FormLevel {
                a1,
                p1,
                f0,
                f1,
                geom,
                s0: lev.stream.iter().map(|t| t[0]).collect(),
                q0: lev.pot.iter().map(|t| t[0]).collect(),
            }
        })
    }

    fn system(&self, index: usize, k: f64) -> System<'_> {
        let lev = level(index);
        let fl = self.form_level(index);
        let haskind_on = k * half_beam(&self.form.coefficients) > XI_HASKIND;
        let np = lev.np;
        // room for the three extra columns of the least squares
        // ([`sequence`] works in this storage)
        let mut a: Vec<f64> = Vec::with_capacity((lev.nt + 3) * np);
        a.extend(fl.s0.iter().zip(&fl.a1).map(|(s, a1)| s - k * a1));
        let force = fl
            .f0
            .iter()
            .zip(&fl.f1)
            .map(|(f0, f1)| f0 + k * f1)
            .collect();
        let geom = fl.geom.iter().copied();
        let re_t = |j: usize, i: usize| fl.q0[j * np + i] + k * fl.p1[j * np + i];
        let mut sys = wave_system(lev, k, a, force, geom, haskind_on, re_t, Some(&fl.p1));
        sys.form = Some(fl);
        sys
    }

    fn solve(&self, xi: f64) -> Result<(MultipoleHeave, System<'_>, Sequence), SectionError> {
        validate_xi(xi)?;
        let a = &self.form.coefficients;
        let k = xi / half_beam(a);
        solve_from(a, xi, self.start, &|index| self.system(index, k), &|| {
            mapped_name(&self.form)
        })
    }

    /// C and Ā at ξ (see [`heave_mapped`]).
    pub fn heave(&self, xi: f64) -> Result<HeaveCoefficients, SectionError> {
        Ok(self.solve(xi)?.0.coefficients)
    }

    /// As [`Self::heave`], with diagnostics.
    pub fn heave_detailed(&self, xi: f64) -> Result<MultipoleHeave, SectionError> {
        Ok(self.solve(xi)?.0)
    }

    /// As [`Self::heave`], and the radiation potential on the contour (see
    /// [`heave_with_potential`]).
    pub fn heave_with_potential(
        &self,
        xi: f64,
        beam_m: f64,
        g_m_s2: f64,
    ) -> Result<(HeaveCoefficients, ContourPotential), SectionError> {
        check_beam_g(beam_m, g_m_s2)?;
        let (result, sys, seq) = self.solve(xi)?;
        Ok((
            result.coefficients,
            potential_output(&self.form.coefficients, xi, beam_m, &sys, &seq),
        ))
    }
}

fn with_potential(
    a: &[f64],
    xi: f64,
    beam_m: f64,
    g_m_s2: f64,
    name: &dyn Fn() -> String,
) -> Result<(HeaveCoefficients, ContourPotential), SectionError> {
    check_beam_g(beam_m, g_m_s2)?;
    let (result, sys, seq) = solve(a, xi, name)?;
    Ok((
        result.coefficients,
        potential_output(a, xi, beam_m, &sys, &seq),
    ))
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

/// The radiation potential of a solved system on the contour (see
/// [`heave_with_potential`]).
fn potential_output(
    a: &[f64],
    xi: f64,
    beam_m: f64,
    sys: &System,
    seq: &Sequence,
) -> ContourPotential {
    let b = half_beam(a);
    let m = beam_m / (2.0 * b);
    let k = xi / b;
    let lev = sys.lev;
    let np = lev.np;
    let mut cp = ContourPotential::default();
    if let (Some(fl), Some(p1)) = (sys.form, sys.p1) {
        // a prepared form: the same sums, node geometry from the form and
        // the tables read contiguously per basis function
        let mut phi: Vec<Complex64> = sys.pot_src.iter().map(|&src| seq.p0 * src).collect();
        for (j, pj) in seq.p.iter().enumerate() {
            let (q, p1) = (&fl.q0[j * np..(j + 1) * np], &p1[j * np..(j + 1) * np]);
            for ((phi, &q), &p1) in phi.iter_mut().zip(q).zip(p1) {
                *phi += pj * (q + k * p1);
            }
        }
        cp.points_m.reserve(np);
        cp.normals.reserve(np);
        cp.lengths_m.reserve(np);
        cp.potential_m.reserve(np);
        for ((&[x, yd, dx, dy], &(_, wt)), phi) in fl.geom.iter().zip(&lev.nodes).zip(phi) {
            let len = (dx * dx + dy * dy).sqrt();
            let (nx, ny) = (dy / len, -dx / len);
            cp.points_m.push((m * x, -m * yd));
            cp.normals.push((nx, -ny));
            cp.lengths_m.push(m * len * wt);
            cp.potential_m.push((phi * m).conj());
        }
        return cp;
    }
    // Gauss nodes are in increasing ψ: waterline → keel.
    for (i, &(_, wt)) in lev.nodes.iter().enumerate() {
        let (x, yd, dx, dy) = contour(a, &lev.trig[i]);
        let len = (dx * dx + dy * dy).sqrt();
        // Normal into the fluid (x, y down): the tangent (dx, dy) runs
        // towards the keel, the fluid is on its left when y points down.
        let (nx, ny) = (dy / len, -dx / len);
        let mut phi = seq.p0 * sys.pot_src[i];
        for (j, pj) in seq.p.iter().enumerate() {
            let re_t = match sys.p1 {
                Some(p1) => lev.pot[j * np + i][0] + k * p1[j * np + i],
                None => real_t(&lev.pot[j * np + i], a, k),
            };
            phi += pj * re_t;
        }
        cp.points_m.push((m * x, -m * yd));
        cp.normals.push((nx, -ny));
        cp.lengths_m.push(m * len * wt);
        // e^{-iωt} → e^{+iωt}: complex conjugate; potential scales with M.
        cp.potential_m.push((phi * m).conj());
    }
    cp
}

/// Half beam b = 1 + a1 + a3 + … of the mapping (summed in this order).
fn half_beam(a: &[f64]) -> f64 {
    a.iter().fold(1.0, |s, x| s + x)
}

/// Contour point (x, y down) and tangent (dx/dψ, dy/dψ) from a node's
/// trigonometric table (cos, sin of (2n+1)ψ, n = 0 …).
fn contour(a: &[f64], t: &[f64; 2 * MAX_COEFFICIENTS]) -> (f64, f64, f64, f64) {
    let (c, s) = (t[0], t[1]);
    let a1 = a[0];
    let (mut x, mut y) = ((1.0 + a1) * c, (1.0 - a1) * s);
    let (mut dx, mut dy) = (-(1.0 + a1) * s, (1.0 - a1) * c);
    for (n, &an) in a.iter().enumerate().skip(1) {
        let m = (2 * n + 1) as f64;
        let (cm, sm) = (t[2 * n], t[2 * n + 1]);
        x += an * cm;
        y -= an * sm;
        dx -= m * an * sm;
        dy -= m * an * cm;
    }
    (x, y, dx, dy)
}

/// Re T[f] = Re f + k Im(I₀ − Σₙ (2n+1) aₙ I_{2n+2}) from a potential
/// table entry [Re f, Im I₀, Im I₂, …].
fn real_t(q: &[f64; W], a: &[f64], k: f64) -> f64 {
    let mut inner = q[1];
    for (n, &an) in a.iter().enumerate() {
        inner -= (2 * n + 1) as f64 * an * q[2 + n];
    }
    q[0] + k * inner
}

fn lewis_name(form: &LewisForm) -> String {
    let (lo, hi) = LewisForm::sigma_range(form.h0);
    format!(
        "H0 = {}, sigma = {} (sigma limits here {}..={})",
        crate::error::num(form.h0),
        crate::error::num(form.sigma),
        crate::error::num(lo),
        crate::error::num(hi)
    )
}

fn mapped_name(form: &ConformalForm) -> String {
    format!(
        "conformal form of {} coefficients (B/T = {})",
        form.coefficients.len(),
        crate::error::num(2.0 * form.half_beam() / form.draught())
    )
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

/// Number of corner-singular basis functions g_k, k = 2 ..= NS + 1.
const NS: usize = 5;

/// Truncation levels tried in turn: (regular multipoles N, Gauss points).
/// Every level carries the [`NS`] corner functions in addition.
const LEVELS: [(usize, usize); 10] = [
    (12, 32),
    (16, 40),
    (24, 56),
    (32, 72),
    (48, 104),
    (64, 136),
    (96, 200),
    (128, 264),
    (192, 392),
    (256, 520),
];

/// The self-convergence estimate compares N with N − 1, …, N − `DELTA_N`
/// regular multipoles of the same least-squares solution.
const DELTA_N: usize = 4;

/// Table entries per basis column and node: f, I₀, I₂, …, I_{2·MAX}.
const W: usize = 2 + MAX_COEFFICIENTS;

/// Form- and frequency-independent tables of one truncation level at its
/// Gauss nodes. Every basis function is
/// T[f] = f − iKM·(I₀ − Σₙ (2n−1) a_{2n−1} I_{2n}) with
/// I_j(ζ) = ∫_ζ^∞ f(t) t^{−j} dt, so it is stored as (f, I₀, I₂, …) up to
/// the largest mapping ([`MAX_COEFFICIENTS`]); a solve reads the first
/// 2 + N entries of its N-coefficient form.
struct Level {
    np: usize,
    nt: usize,
    /// (ψ, weight) increasing ψ.
    nodes: Vec<(f64, f64)>,
    /// cos((2n+1)ψ), sin((2n+1)ψ), n = 0 … MAX − 1, per node.
    trig: Vec<[f64; 2 * MAX_COEFFICIENTS]>,
    /// √weight per node.
    sw: Vec<f64>,
    /// Column-major `nt × np`: √w·[Im f, Re I₀, Re I₂, …] (stream function).
    stream: Vec<[f64; W]>,
    /// Column-major `nt × np`: [Re f, Im I₀, Im I₂, …] (potential).
    pot: Vec<[f64; W]>,
    /// Per column and n = 0 … MAX − 1: Σ w sin((2n+1)ψ)·(pot entries).
    moments: Vec<[[f64; W]; MAX_COEFFICIENTS]>,
}

impl Level {
    fn new(nr: usize, np: usize) -> Self {
        let nt = NS + nr;
        let nodes = gauss_legendre_n(np);
        let mut trig = Vec::with_capacity(np);
        let mut sw = Vec::with_capacity(np);
        let mut stream = vec![[0.0; W]; nt * np];
        let mut pot = vec![[0.0; W]; nt * np];
        let mut moments = vec![[[0.0; W]; MAX_COEFFICIENTS]; nt];
        for (i, &(psi, wt)) in nodes.iter().enumerate() {
            let mut t = [0.0; 2 * MAX_COEFFICIENTS];
            for n in 0..MAX_COEFFICIENTS {
                let (sm, cm) = ((2 * n + 1) as f64 * psi).sin_cos();
                t[2 * n] = cm;
                t[2 * n + 1] = sm;
            }
            trig.push(t);
            let w = wt.sqrt();
            sw.push(w);
            let zeta = Complex64::from_polar(1.0, psi);
            for j in 0..nt {
                let v = basis_column(j, zeta);
                let (st, p) = (&mut stream[j * np + i], &mut pot[j * np + i]);
                st[0] = w * v[0].im;
                p[0] = v[0].re;
                for e in 1..W {
                    st[e] = w * v[e].re;
                    p[e] = v[e].im;
                }
                for (n, mom) in moments[j].iter_mut().enumerate() {
                    let sn = t[2 * n + 1];
                    for e in 0..W {
                        mom[e] += wt * sn * p[e];
                    }
                }
            }
        }
        Self {
            np,
            nt,
            nodes,
            trig,
            sw,
            stream,
            pot,
            moments,
        }
    }
}

fn level(index: usize) -> &'static Level {
    static TABLES: [OnceLock<Level>; LEVELS.len()] = [const { OnceLock::new() }; LEVELS.len()];
    TABLES[index].get_or_init(|| Level::new(LEVELS[index].0, LEVELS[index].1))
}

/// (f, I₀, I₂, …, I_{2·MAX}) at ζ of basis function `j`: j < NS the corner
/// function g_k = (1 − ζ^{−2})^k ln(1 − ζ^{−2}), k = j + 2; otherwise the
/// regular multipole f = ζ^{−2m}, m = j − NS + 1.
fn basis_column(j: usize, zeta: Complex64) -> [Complex64; W] {
    let v = zeta.inv();
    let one = Complex64::new(1.0, 0.0);
    let mut out = [Complex64::default(); W];
    if j < NS {
        let k = j + 2;
        let u = v * v;
        let l = (one - u).ln();
        let atanh = 0.5 * ((one + v).ln() - (one - v).ln());
        // J_n = ∫_ζ^∞ t^{−n} ln(1 − t^{−2}) dt, n = 0, 2, …, 2k + 2·MAX.
        let nmax = 2 * k + 2 * MAX_COEFFICIENTS;
        let mut jn = Vec::with_capacity(nmax / 2 + 1);
        let mut odd_sum = Complex64::new(0.0, 0.0); // Σ_{q odd ≤ n−1} v^q/q
        for n in (0..=nmax).step_by(2) {
            if n >= 2 {
                odd_sum += v.powu(n as u32 - 1) / (n - 1) as f64;
            }
            let s_n = atanh - odd_sum;
            jn.push((v.powi(n as i32 - 1) * l + 2.0 * s_n) / (n as f64 - 1.0));
        }
        out[0] = (one - u).powu(k as u32) * l;
        let mut binom = 1.0;
        for i in 0..=k {
            let c = if i % 2 == 0 { binom } else { -binom };
            for q in 0..=MAX_COEFFICIENTS {
                out[1 + q] += c * jn[i + q];
            }
            binom = binom * (k - i) as f64 / (i + 1) as f64;
        }
    } else {
        let n = 2 * (j - NS + 1) as u32;
        out[0] = v.powu(n);
        for q in 0..=MAX_COEFFICIENTS as u32 {
            let e = n + 2 * q - 1;
            out[1 + q as usize] = v.powu(e) / e as f64;
        }
    }
    out
}

/// The least-squares system of one (form, ξ, level), rows weighted by √w.
struct System<'a> {
    lev: &'a Level,
    /// Column-major `nt × np` stream functions of the basis.
    a: Vec<f64>,
    /// Source stream function (time-real part u, time-imaginary part v) and
    /// right-hand side x(ψ), all weighted.
    src_u: Vec<f64>,
    src_v: Vec<f64>,
    rhs: Vec<f64>,
    /// Force integrals J_j = ∫ Re T[f_j] (−dx/dψ) dψ; `force_src` for p₀.
    force: Vec<f64>,
    force_src: Complex64,
    /// Haskind functionals h_j = ∫ Re T[f_j] ∂φ₀/∂n ds of the basis, `haskind_src`
    /// of the source term, and the Froude–Krylov part ∫ φ₀ ∂φ/∂n ds (half contour).
    haskind: Vec<f64>,
    haskind_src: Complex64,
    froude_krylov: f64,
    /// Unweighted source potential at the nodes (for the contour output).
    pot_src: Vec<Complex64>,
    /// The prepared form's potential tables (`nt × np`, Re T[f] = Re f +
    /// k·p1), `None` when built from the level tables directly.
    p1: Option<&'a [f64]>,
    /// The prepared form's level (its node geometry and contiguous
    /// tables), `None` when built from the level tables directly.
    form: Option<&'a FormLevel>,
}

/// Largest ξ at which Ā is taken from the far field alone (the rule
/// validated up to ξ = 10 against N = 48 / 160 points, error < 1.2e-5);
/// above it the Haskind Ā and the consistency check are added.
const XI_HASKIND: f64 = 10.0;

fn build<'a>(a_map: &[f64], k: f64, lev: &'a Level) -> System<'a> {
    let haskind_on = k * half_beam(a_map) > XI_HASKIND;
    let (np, nt) = (lev.np, lev.nt);
    let nm = a_map.len();
    // c = [k, −k a1, −3k a3, −5k a5, …]: Im T[f] = Im f − Σ c_e Re(table e),
    // Re T[f] = Re f + Σ c_e Im(table e).
    let mut cc = [0.0; W];
    cc[1] = k;
    for (n, &an) in a_map.iter().enumerate() {
        cc[2 + n] = -((2 * n + 1) as f64) * k * an;
    }
    let ne = 2 + nm;
    let mut a = Vec::with_capacity((nt + 3) * np);
    a.resize(nt * np, 0.0);
    for (dst, s) in a.iter_mut().zip(&lev.stream) {
        let mut acc = s[0];
        for e in 1..ne {
            acc -= cc[e] * s[e];
        }
        *dst = acc;
    }
    // −dx/dψ = (1 + a1) sin ψ + Σ_{n≥1} (2n+1) aₙ sin((2n+1)ψ)
    let mut ws = [0.0; MAX_COEFFICIENTS];
    ws[0] = 1.0 + a_map[0];
    for (n, &an) in a_map.iter().enumerate().skip(1) {
        ws[n] = (2 * n + 1) as f64 * an;
    }
    let mut force = Vec::with_capacity(nt);
    for mom in &lev.moments {
        let mut f = 0.0;
        for (m, w) in mom.iter().zip(&ws).take(nm) {
            let mut acc = m[0];
            for e in 1..ne {
                acc += cc[e] * m[e];
            }
            f += w * acc;
        }
        force.push(f);
    }
    let geom = lev.trig.iter().map(|t| {
        let (x, y, dx, dy) = contour(a_map, t);
        [x, y, dx, dy]
    });
    wave_system(
        lev,
        k,
        a,
        force,
        geom,
        haskind_on,
        |j, i| real_t(&lev.pot[j * np + i], a_map, k),
        None,
    )
}

/// The source-term part of a level's system at wave number `k` (mapping
/// units), shared by the level tables ([`build`]) and a prepared form
/// ([`MappedMultipole`]): per node the weighted source stream functions,
/// the right-hand side x(ψ), the source potential and its force integral,
/// and (when `haskind_on`) the Haskind functionals, with Re T[f_j] at node
/// i from `re_t(j, i)`. `geom` gives (x, y, dx/dψ, dy/dψ) per node.
#[allow(clippy::too_many_arguments)]
fn wave_system<'a>(
    lev: &'a Level,
    k: f64,
    a: Vec<f64>,
    force: Vec<f64>,
    geom: impl Iterator<Item = [f64; 4]>,
    haskind_on: bool,
    re_t: impl Fn(usize, usize) -> f64,
    p1: Option<&'a [f64]>,
) -> System<'a> {
    let (np, nt) = (lev.np, lev.nt);
    let mut src_u = Vec::with_capacity(np);
    let mut src_v = Vec::with_capacity(np);
    let mut rhs = Vec::with_capacity(np);
    let mut pot_src = Vec::with_capacity(np);
    let mut force_src = Complex64::new(0.0, 0.0);
    let mut haskind_src = Complex64::new(0.0, 0.0);
    let mut froude_krylov = 0.0;
    let mut gw = Vec::with_capacity(if haskind_on { np } else { 0 });
    for (([x, y, dx, dy], &sw), &(_, wt)) in geom.zip(&lev.sw).zip(&lev.nodes) {
        let qw = -wt * dx;
        rhs.push(x * sw);
        // w = −iKZ = K(y − ix)
        let w = Complex64::new(k * y, -k * x);
        let (ei, e_mw) = exp_ei_and_exp(w);
        if haskind_on {
            // φ₀ = e^{−Ky} cos Kx = Re e^{−w}; ∂φ₀/∂n ds and φ₀ ∂φ/∂n ds with
            // n ds = (dy, −dx) dψ and ∂φ/∂n ds = −qw (unit heave velocity).
            let g = wt * k * (e_mw.re * dx - e_mw.im * dy);
            gw.push(g);
            froude_krylov -= e_mw.re * qw;
        }
        let src = -ei;
        let wave = PI * e_mw;
        src_u.push(src.im * sw);
        src_v.push(wave.im * sw);
        let p = Complex64::new(src.re, wave.re);
        pot_src.push(p);
        force_src += p * qw;
    }
    for (p, g) in pot_src.iter().zip(&gw) {
        haskind_src += p * g;
    }
    let mut haskind = Vec::with_capacity(if haskind_on { nt } else { 0 });
    for j in (0..nt).filter(|_| haskind_on) {
        let h: f64 = gw.iter().enumerate().map(|(i, g)| g * re_t(j, i)).sum();
        haskind.push(h);
    }
    System {
        lev,
        a,
        src_u,
        src_v,
        rhs,
        force,
        force_src,
        haskind,
        haskind_src,
        froude_krylov,
        pot_src,
        p1,
        form: None,
    }
}

/// C and Ā for every truncation (first `n` basis columns, n = 1..=nt) from
/// one Householder QR, plus the raw coefficients with all columns.
struct Sequence {
    values: Vec<(f64, f64)>,
    /// Near-field Ā (from Im I) for every truncation.
    near: Vec<f64>,
    /// Far-field Ā = πK|p₀| for every truncation.
    far: Vec<f64>,
    /// Source coefficient and basis coefficients with all columns.
    p0: Complex64,
    p: Vec<Complex64>,
    integral: Complex64,
    residual_rms: f64,
}

/// Σ aᵢbᵢ with four partial sums (lanes of the same index mod 4, summed as
/// (l0 + l2) + (l1 + l3)), then the remainder in order, so that the loop
/// vectorises ([`reflect_columns`] sums its blocked columns the same way).
#[inline]
pub(crate) fn dot4(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for l in 0..4 {
            acc[l] += x[l] * y[l];
        }
    }
    let mut sum = (acc[0] + acc[2]) + (acc[1] + acc[3]);
    for (x, y) in ra.iter().zip(rb) {
        sum += x * y;
    }
    sum
}

/// Applies the Householder reflector I − β v vᵀ (v = `hv`, acting on rows
/// `j..np`) to every column of `rest` (column-major, `np` rows each), four
/// columns per pass over v. Each column's dot product vᵀc is summed as
/// [`dot4`] sums it, so the result does not depend on the blocking.
pub(crate) fn reflect_columns(hv: &[f64], beta: f64, rest: &mut [f64], np: usize, j: usize) {
    let len = hv.len();
    let mut r = rest;
    while r.len() >= 4 * np {
        let (blk, tail) = r.split_at_mut(4 * np);
        let (c0, b) = blk.split_at_mut(np);
        let (c1, b) = b.split_at_mut(np);
        let (c2, c3) = b.split_at_mut(np);
        let (c0, c1, c2, c3) = (
            &mut c0[j..j + len],
            &mut c1[j..j + len],
            &mut c2[j..j + len],
            &mut c3[j..j + len],
        );
        // four dot products, each with four partial sums (lanes of the
        // same index mod 4) so that the loop vectorises
        let mut acc = [[0.0; 4]; 4];
        let whole = len - len % 4;
        for ((((h, x0), x1), x2), x3) in hv[..whole]
            .chunks_exact(4)
            .zip(c0[..whole].chunks_exact(4))
            .zip(c1[..whole].chunks_exact(4))
            .zip(c2[..whole].chunks_exact(4))
            .zip(c3[..whole].chunks_exact(4))
        {
            for l in 0..4 {
                acc[0][l] += h[l] * x0[l];
                acc[1][l] += h[l] * x1[l];
                acc[2][l] += h[l] * x2[l];
                acc[3][l] += h[l] * x3[l];
            }
        }
        let mut d = [0.0; 4];
        for (dc, a) in d.iter_mut().zip(&acc) {
            *dc = (a[0] + a[2]) + (a[1] + a[3]);
        }
        for i in whole..len {
            let h = hv[i];
            d[0] += h * c0[i];
            d[1] += h * c1[i];
            d[2] += h * c2[i];
            d[3] += h * c3[i];
        }
        let [d0, d1, d2, d3] = d;
        let (f0, f1, f2, f3) = (beta * d0, beta * d1, beta * d2, beta * d3);
        for ((((h, x0), x1), x2), x3) in hv
            .iter()
            .zip(c0.iter_mut())
            .zip(c1.iter_mut())
            .zip(c2.iter_mut())
            .zip(c3.iter_mut())
        {
            *x0 -= f0 * h;
            *x1 -= f1 * h;
            *x2 -= f2 * h;
            *x3 -= f3 * h;
        }
        r = tail;
    }
    for col in r.chunks_exact_mut(np) {
        let col = &mut col[j..j + len];
        let dot = dot4(hv, col);
        let f = beta * dot;
        for (c, p) in col.iter_mut().zip(hv) {
            *c -= f * p;
        }
    }
}

/// The least-squares sequence of `sys`, whose basis matrix `sys.a` it
/// consumes (the QR works in place; `sys.a` is left empty).
fn sequence(sys: &mut System, b: f64, k: f64) -> Result<Sequence, SectionError> {
    let (np, nt) = (sys.lev.np, sys.lev.nt);
    // The basis columns and, transformed along, the extra columns u, v, x
    // (one matrix of nt + 3 columns, column-major), in the basis matrix's
    // own storage.
    let mut m = std::mem::take(&mut sys.a);
    m.reserve_exact(3 * np);
    m.extend_from_slice(&sys.src_u);
    m.extend_from_slice(&sys.src_v);
    m.extend_from_slice(&sys.rhs);
    let mut diag = vec![0.0; nt];
    for j in 0..nt {
        let (done, rest) = m.split_at_mut((j + 1) * np);
        let hv = &mut done[j * np + j..];
        let norm = dot4(hv, hv).sqrt();
        if !(norm.is_finite() && norm > 1e-300) {
            return Err(SectionError::NoConvergence {
                what: "multipole least squares",
                detail: format!("basis column {} is numerically zero", j + 1),
            });
        }
        let alpha = if hv[0] > 0.0 { -norm } else { norm };
        // v = x − α e1, stored in place; β = 2/(vᵀv)
        hv[0] -= alpha;
        let vtv = dot4(hv, hv);
        reflect_columns(hv, 2.0 / vtv, rest, np, j);
        diag[j] = alpha;
    }
    let (a, extra) = m.split_at(nt * np);
    let (eu, extra) = extra.split_at(np);
    let (ev, ex) = extra.split_at(np);
    // R (upper): R[i][j] = a[j*np + i] for i < j, R[j][j] = diag[j].
    // y = R^{-T} J (forward substitution) gives Σ p_m J_m = yᵀ (Qᵀ rhs).
    let mut y = vec![0.0; nt];
    for i in 0..nt {
        let col = &a[i * np..i * np + i];
        let acc = sys.force[i] - col.iter().zip(&y).map(|(r, yl)| r * yl).sum::<f64>();
        y[i] = acc / diag[i];
    }
    // The same for the Haskind functional h (when evaluated, ξ > XI_HASKIND).
    let haskind_on = !sys.haskind.is_empty();
    let mut yh = vec![0.0; if haskind_on { nt } else { 0 }];
    for i in (0..yh.len()).filter(|_| haskind_on) {
        let col = &a[i * np..i * np + i];
        let acc = sys.haskind[i] - col.iter().zip(&yh).map(|(r, yl)| r * yl).sum::<f64>();
        yh[i] = acc / diag[i];
    }
    let mut far = Vec::with_capacity(nt);
    let (mut hx, mut hu, mut hv) = (0.0, 0.0, 0.0);
    let mut values = Vec::with_capacity(nt);
    let mut near = Vec::with_capacity(nt);
    let (mut uu, mut vv, mut ux, mut vx) = (0.0, 0.0, 0.0, 0.0);
    // Tail sums over rows n..np, updated as n grows.
    for r in 0..np {
        uu += eu[r] * eu[r];
        vv += ev[r] * ev[r];
        ux += eu[r] * ex[r];
        vx += ev[r] * ex[r];
    }
    let (mut sx, mut su, mut sv) = (0.0, 0.0, 0.0);
    let mut last = (Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0));
    for r in 0..nt {
        uu -= eu[r] * eu[r];
        vv -= ev[r] * ev[r];
        ux -= eu[r] * ex[r];
        vx -= ev[r] * ex[r];
        sx += y[r] * ex[r];
        su += y[r] * eu[r];
        sv += y[r] * ev[r];
        if let Some(&yr) = yh.get(r) {
            hx += yr * ex[r];
            hu += yr * eu[r];
            hv += yr * ev[r];
        }
        let den = uu + vv;
        let alpha = ux / den;
        let beta = -vx / den;
        // Σ p_m J_m: Re part yᵀ(x − αu + βv), Im part yᵀ(−αv − βu)
        let multi = Complex64::new(sx - alpha * su + beta * sv, -alpha * sv - beta * su);
        let p0 = Complex64::new(alpha, beta);
        let integral = p0 * sys.force_src + multi;
        let far_field = PI * k * p0.norm();
        let amplitude = if haskind_on {
            let multi_h = Complex64::new(hx - alpha * hu + beta * hv, -alpha * hv - beta * hu);
            let body = p0 * sys.haskind_src + multi_h;
            2.0 * k * (body - sys.froude_krylov).norm()
        } else {
            far_field
        };
        values.push((4.0 * integral.re / (PI * b * b), amplitude));
        far.push(far_field);
        near.push(k * (2.0 * integral.im.max(0.0)).sqrt());
        last = (p0, integral);
    }
    let (p0, integral) = last;
    // Coefficients with all columns by back substitution of R p = Qᵀ(rhs − p0 a0).
    let mut p = vec![Complex64::new(0.0, 0.0); nt];
    for i in (0..nt).rev() {
        let mut acc = Complex64::new(
            ex[i] - p0.re * eu[i] + p0.im * ev[i],
            -p0.re * ev[i] - p0.im * eu[i],
        );
        for (jj, pj) in p.iter().enumerate().skip(i + 1) {
            acc -= a[jj * np + i] * pj;
        }
        p[i] = acc / diag[i];
    }
    // Residual of the (weighted) stream-function condition, in the QR basis.
    let rr: f64 = (nt..np)
        .map(|r| {
            let re = ex[r] - p0.re * eu[r] + p0.im * ev[r];
            let im = -p0.re * ev[r] - p0.im * eu[r];
            re * re + im * im
        })
        .sum();
    Ok(Sequence {
        values,
        near,
        far,
        p0,
        p,
        integral,
        residual_rms: (rr / FRAC_PI_2).sqrt() / b,
    })
}

/// The automatic truncation for the mapping `a` (validated by the caller);
/// `name` describes the form in the error message.
fn solve(
    a: &[f64],
    xi: f64,
    name: &dyn Fn() -> String,
) -> Result<(MultipoleHeave, System<'static>, Sequence), SectionError> {
    let k = xi / half_beam(a);
    solve_from(a, xi, 0, &|index| build(a, k, level(index)), name)
}

/// The automatic truncation from level `start` on, each level's system
/// from `system`.
fn solve_from<'a>(
    a: &[f64],
    xi: f64,
    start: usize,
    system: &dyn Fn(usize) -> System<'a>,
    name: &dyn Fn() -> String,
) -> Result<(MultipoleHeave, System<'a>, Sequence), SectionError> {
    let b = half_beam(a);
    let k = xi / b;
    let mut last_change = f64::NAN;
    for index in start..LEVELS.len() {
        let mut sys = system(index);
        let seq = sequence(&mut sys, b, k)?;
        let nt = sys.lev.nt;
        let fine = seq.values[nt - 1];
        // Largest change against N − 1, …, N − DELTA_N (the sequence may
        // alternate between even and odd N). Absolute on Ā (≤ ~1.2) and on
        // C up to 1, relative for larger C.
        let change = seq.values[nt - 1 - DELTA_N..nt - 1]
            .iter()
            .map(|coarse| {
                ((fine.0 - coarse.0) / fine.0.abs().max(1.0))
                    .abs()
                    .max((fine.1 - coarse.1).abs())
            })
            .fold(0.0, f64::max);
        let far = seq.far[nt - 1];
        let far_change = seq.far[nt - 1 - DELTA_N..nt - 1]
            .iter()
            .map(|coarse| (far - coarse).abs())
            .fold((far - fine.1).abs(), f64::max);
        let change = change.max(far_change);
        last_change = change;
        if !(fine.0.is_finite() && fine.1.is_finite()) {
            break;
        }
        if change < TOLERANCE {
            let expected = 0.5 * PI * PI * seq.p0.norm_sqr();
            let energy_defect = if expected > 0.0 {
                (seq.integral.im - expected).abs() / expected
            } else {
                seq.integral.im.abs()
            };
            let result = MultipoleHeave {
                coefficients: HeaveCoefficients {
                    xi,
                    added_mass_coefficient: fine.0,
                    amplitude_ratio: fine.1.max(0.0),
                },
                terms: nt,
                amplitude_ratio_near_field: seq.near[nt - 1],
                amplitude_ratio_far_field: seq.far[nt - 1],
                energy_defect,
                residual_rms: seq.residual_rms,
            };
            return Ok((result, sys, seq));
        }
    }
    Err(SectionError::NoConvergence {
        what: "Ursell-Tasai multipole series",
        detail: format!(
            "{}, xi = {}: C, A-bar change by {last_change:.1e} > {TOLERANCE:e} at {} terms; \
             Lewis forms converge for xi <= {} if B/T in 0.2..=6, sigma in 0.5..=1",
            name(),
            crate::error::num(xi),
            MAX_TERMS,
            crate::error::num(XI_MAX),
        ),
    })
}

/// Convergence study: (C, Ā) for N = 1..=max_terms regular multipoles
/// (always with the corner functions) from one least-squares solution with
/// `points` Gauss points. Not part of the stable API.
#[doc(hidden)]
pub fn convergence_sequence(
    form: &LewisForm,
    xi: f64,
    max_terms: usize,
    points: usize,
) -> Result<Vec<(f64, f64)>, SectionError> {
    validate(form, xi)?;
    let a = [form.a1, form.a3];
    let b = half_beam(&a);
    let lev = Level::new(max_terms, points);
    let sys = build(&a, xi / b, &lev);
    let mut sys = sys;
    Ok(sequence(&mut sys, b, xi / b)?.values[NS..].to_vec())
}

fn gauss_legendre_n(n: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        // Newton on P_n from the Chebyshev-like initial guess.
        let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (p, d) = legendre(n, x);
            dp = d;
            let dx = p / d;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        let (_, d) = legendre(n, x);
        dp = if d.is_finite() { d } else { dp };
        let w = 2.0 / ((1.0 - x * x) * dp * dp);
        // map x ∈ (−1, 1) → ψ ∈ (0, π/2)
        out.push((FRAC_PI_2 * 0.5 * (x + 1.0), FRAC_PI_2 * 0.5 * w));
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

/// P_n(x) and P_n'(x) by the three-term recurrence.
fn legendre(n: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    for k in 2..=n {
        let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
        p0 = p1;
        p1 = p2;
    }
    let d = n as f64 * (x * p1 - p0) / (x * x - 1.0);
    (p1, d)
}

/// e^{−w} Ei(w) for Re w ≥ 0, w ≠ 0, with Ei(w) = γ + ln w + Σ wⁿ/(n·n!)
/// (principal logarithm). Power series for |w| ≤ 12; otherwise, for
/// Im w ≤ 0, e^{−w}Ei(w) = −∫₀^∞ e^{−t}/(t − w) dt − iπ e^{−w} with the
/// integral taken along the ray arg t = π/4 (no pole crossed) by
/// Gauss–Laguerre quadrature; Im w > 0 by Schwarz reflection.
#[cfg(test)]
pub(crate) fn exp_ei(w: Complex64) -> Complex64 {
    exp_ei_and_exp(w).0
}

/// (e^{−w} Ei(w), e^{−w}) as in [`exp_ei`]; the power series is summed by
/// Horner's rule with a number of terms fixed by |w| (remainder < 1e-17
/// relative to max(1, |Σ|)).
fn exp_ei_and_exp(w: Complex64) -> (Complex64, Complex64) {
    const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;
    let e_mw = (-w).exp();
    let r = w.norm();
    if r <= SERIES_RADIUS {
        let (coef, count) = series_tables();
        let n = count[r.ceil() as usize];
        // Σ_{n≥1} wⁿ/(n·n!) = w (c₁ + w (c₂ + …))
        let mut acc = Complex64::new(coef[n], 0.0);
        for &c in coef[1..n].iter().rev() {
            acc = acc * w + c;
        }
        let sum = acc * w;
        return (
            // ln w = ln|w| + i arg w, with the |w| already at hand (the
            // same expressions as Complex64::ln, bit for bit)
            e_mw * (Complex64::new(EULER_GAMMA, 0.0) + Complex64::new(r.ln(), w.arg()) + sum),
            e_mw,
        );
    }
    (exp_ei_far(w), e_mw)
}

/// 1/(n·n!) for n = 0..=SERIES_TERMS (entry 0 unused) and, for each
/// integer radius R = 0..=SERIES_RADIUS, the number of terms needed for
/// |w| ≤ R.
#[allow(clippy::type_complexity)]
fn series_tables() -> &'static ([f64; SERIES_TERMS + 1], [usize; SERIES_RADIUS as usize + 1]) {
    static T: OnceLock<([f64; SERIES_TERMS + 1], [usize; SERIES_RADIUS as usize + 1])> =
        OnceLock::new();
    T.get_or_init(|| {
        let mut coef = [0.0; SERIES_TERMS + 1];
        let mut fact = 1.0;
        for (n, c) in coef.iter_mut().enumerate().skip(1) {
            fact *= n as f64;
            *c = 1.0 / (n as f64 * fact);
        }
        let mut count = [1; SERIES_RADIUS as usize + 1];
        for (rad, cnt) in count.iter_mut().enumerate() {
            // terms rad^n/(n n!) until below 1e-17 (Σ ≥ ~1 there) plus margin
            let r = rad as f64;
            let mut n = 1;
            let mut t = r;
            while n < SERIES_TERMS && (t / n as f64 > 1e-17 || (n as f64) < 2.0 * r) {
                n += 1;
                t *= r / n as f64;
            }
            *cnt = (n + 2).min(SERIES_TERMS);
        }
        (coef, count)
    })
}

const SERIES_TERMS: usize = 120;

/// e^{−w} Ei(w) for |w| > SERIES_RADIUS (rotated-ray Gauss–Laguerre).
fn exp_ei_far(w: Complex64) -> Complex64 {
    if w.im > 0.0 {
        return exp_ei_far(w.conj()).conj();
    }
    let rot = Complex64::from_polar(1.0, RAY_ANGLE);
    let scale = 1.0 / RAY_ANGLE.cos();
    let mut acc = Complex64::new(0.0, 0.0);
    // t = u (1 + i tan φ): e^{-t} = e^{-u} e^{-i u tan φ}; dt = rot·scale du.
    for &(u, wt) in gauss_laguerre() {
        let t = rot * (u * scale);
        let osc = Complex64::from_polar(1.0, -u * RAY_ANGLE.tan());
        acc += wt * osc / (t - w);
    }
    let integral = acc * rot * scale;
    -integral - Complex64::new(0.0, PI) * (-w).exp()
}

const SERIES_RADIUS: f64 = 12.0;

const RAY_ANGLE: f64 = PI / 6.0;
const LAGUERRE_POINTS: usize = 40;

/// Gauss–Laguerre nodes and weights (weight e^{−u}) by Newton iteration.
fn gauss_laguerre() -> &'static [(f64, f64)] {
    static NODES: OnceLock<Vec<(f64, f64)>> = OnceLock::new();
    NODES.get_or_init(|| {
        let n = LAGUERRE_POINTS;
        let mut out: Vec<(f64, f64)> = Vec::with_capacity(n);
        let mut z = 0.0;
        for i in 0..n {
            // Initial guesses (Stroud & Secrest).
            if i == 0 {
                z = 3.0 / (1.0 + 2.4 * n as f64);
            } else if i == 1 {
                z += 15.0 / (1.0 + 2.5 * n as f64);
            } else {
                let ai = (i - 1) as f64;
                z += (1.0 + 2.55 * ai) / (1.9 * ai) * (z - out[i - 2].0);
            }
            let mut pp = 1.0;
            for _ in 0..200 {
                let (mut p1, mut p2) = (1.0, 0.0);
                for j in 0..n {
                    let p3 = p2;
                    p2 = p1;
                    p1 = ((2 * j + 1) as f64 - z) * p2 / (j + 1) as f64
                        - j as f64 * p3 / (j + 1) as f64;
                }
                pp = n as f64 * (p1 - p2) / z;
                let dz = p1 / pp;
                z -= dz;
                if dz.abs() <= 1e-15 * z.abs() {
                    break;
                }
            }
            // weight: 1/(z [L_n'(z)]²)
            out.push((z, 1.0 / (z * pp * pp)));
        }
        out
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exp_ei_series_and_quadrature_agree() {
        // At |w| just above the series radius, compare with the series
        // evaluated there (series converges everywhere; loses < 2 digits).
        for &(r, a) in &[
            (12.01, 0.0),
            (12.5, -0.3),
            (13.0, -1.0),
            (12.5, -FRAC_PI_2),
            (14.0, -0.7),
            (12.1, -1.5),
            (13.0, -0.05),
        ] {
            let w = Complex64::from_polar(r, a);
            let q = exp_ei(w);
            let mut term = Complex64::new(1.0, 0.0);
            let mut sum = Complex64::new(0.0, 0.0);
            for n in 1..300 {
                term *= w / n as f64;
                sum += term / n as f64;
            }
            let s = (-w).exp() * (Complex64::new(0.577_215_664_901_532_9, 0.0) + w.ln() + sum);
            assert!((q - s).norm() < 1e-11, "w={w} quad={q} series={s}");
        }
        // Far out: asymptotic series Σ n!/w^{n+1} − iπe^{−w}.
        for &(r, a) in &[(40.0, 0.0), (45.0, -0.8), (40.0, -FRAC_PI_2), (60.0, -1.2)] {
            let w = Complex64::from_polar(r, a);
            let q = exp_ei(w);
            let mut term = 1.0 / w;
            let mut sum = term;
            for n in 1..30 {
                term *= n as f64 / w;
                sum += term;
            }
            let asym = sum - Complex64::new(0.0, PI) * (-w).exp();
            assert!((q - asym).norm() < 1e-11, "w={w} quad={q} asym={asym}");
        }
    }
}
