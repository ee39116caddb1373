//! Sectional wave-exciting force per unit length and unit wave amplitude,
//! time factor e^{iωe t}, wave ζ = Re{ζa e^{iωe t} e^{−ik(x cos μ + y sin μ)}}
//! (theory.md §1), deep water, k = ω²/g.
//!
//! Froude–Krylov (exact linear pressure p = ρ g ζa e^{kz} e^{−ik(x cos μ + y sin μ)}
//! integrated over the section contour, force up = −∫ p n_z dl with n out
//! of the body):
//!
//! f3(x) = ρ g e^{−ikx cos μ} K_FK,   K_FK = ∫_C (−n_z) e^{kz} e^{−iky sin μ} dl
//!
//! (real for a symmetric section: 2 ∫_half (−n_z) e^{kz} cos(k y sin μ) dl;
//! = B for k → 0).
//!
//! Diffraction, STF (Salvesen, Tuck & Faltinsen 1970, §3, with the 2D
//! Haskind/Green reduction): the diffraction potential is eliminated with
//! Green's second identity against the 2D heave radiation potential ψ3
//! (per unit heave velocity, at the encounter frequency, ∂ψ3/∂n = n_z):
//!
//! h3(x) = ρ ωe ω e^{−ikx cos μ} K_D,
//! K_D = ∫_C ψ3 (n_z − i n_y sin μ) e^{kz} e^{−iky sin μ} dl
//!     = 2 ∫_half ψ3 [n_z cos(k y sin μ) − n_y sin μ sin(k y sin μ)] e^{kz} dl.
//!
//! (Derivation: p_D = −ρ(iωe − U∂x)φ_D, ∫φ_D n_z dl = ∫ψ3 ∂φ_D/∂n dl =
//! −∫ψ3 ∂φ_I/∂n dl, ∂φ_I/∂n = iω ζa (n_z − i n_y sin μ) e^{kz} e^{−ik(...)},
//! φ_I = (i g ζa/ω) e^{kz} e^{−ik(...)}.) The U∂x part is integrated by
//! parts along the hull; it gives STF's −(U/(iωe))∫h3 dx in the pitch
//! moment and transom terms (see [`mod@super::solve`]).
//!
//! Relative motion (the alternative): h3(x) = (iωe a33 + b33) · w*(x), with
//! w* = iω ζa e^{−ikx cos μ} (K_FK/B) the vertical orbital velocity reduced by
//! the section's own Froude–Krylov (Smith) factor K_FK/B. For a shallow
//! section (ψ3 constant over the contour) it equals the STF form exactly.

use num_complex::Complex64;
use sections::ContourPotential;

/// K_FK of a half contour (y ≥ 0, z ≤ 0, waterline → keel), m: exact
/// integral of e^{kz} cos(k y sin μ) (−n_z) dl along straight segments,
/// doubled for both sides.
///
/// * `contour_m` — half contour points, m
/// * `k_rad_m` — wave number, rad/m, ≥ 0
/// * `sin_mu` — sin of the heading, dimensionless
pub fn froude_krylov_kernel(contour_m: &[(f64, f64)], k_rad_m: f64, sin_mu: f64) -> f64 {
    // On a segment from p0 to p1 (parameter t ∈ [0,1]), (−n_z) dl = −dy,
    // and e^{kz + iksy} = e^{α + βt}: ∫₀¹ e^{α+βt} dt = (e^{α₁} − e^{α₀})/β
    // with α₁ = α + β; e^{α} is evaluated once per contour point. For
    // |β| < 1e-4 the series e^{α₀}(1 + β/2 + β²/6) avoids the cancellation.
    let alpha = |(y, z): (f64, f64)| Complex64::new(k_rad_m * z, k_rad_m * sin_mu * y);
    let mut sum = 0.0;
    let Some(&first) = contour_m.first() else {
        return 0.0;
    };
    let mut e0 = alpha(first).exp();
    for seg in contour_m.windows(2) {
        let (y0, z0) = seg[0];
        let (y1, z1) = seg[1];
        let dy = y1 - y0;
        let e1 = alpha(seg[1]).exp();
        let beta = Complex64::new(k_rad_m * (z1 - z0), k_rad_m * sin_mu * dy);
        let b2 = beta.norm_sqr();
        let mean_re = if b2 < 1e-8 {
            (e0 * (Complex64::new(1.0, 0.0) + beta / 2.0 + beta * beta / 6.0)).re
        } else {
            // Re[(e1 − e0)/β] = Re[(e1 − e0) conj β]/|β|²
            let d = e1 - e0;
            (d.re * beta.re + d.im * beta.im) / b2
        };
        sum += -dy * mean_re;
        e0 = e1;
    }
    2.0 * sum
}

/// The longitudinal Froude–Krylov kernels of a section, both sides:
/// (K1 in m², K15 in m³),
///
/// K1 = ∫∫_A e^{kz} cos(k y sin μ) dA,   K15 = ∫∫_A z e^{kz} cos(k y sin μ) dA,
///
/// by Green's theorem along the half contour (waterline → keel; the
/// centreline and the waterline add nothing):
/// ∫∫_half f dA = −∫_C [∫₀^y f dy′] dz, with ∫₀^y cos(k y′ sin μ) dy′ =
/// y·sinc(k y sin μ); 3-point Gauss–Legendre on each straight segment.
/// For k → 0, K1 → A and K15 → A z_c (the sectional area and its moment
/// about the waterline).
///
/// **Why (the wave pitch moment consistent with C55).** The linear
/// Froude–Krylov pressure p = ρgζa e^{kz} e^{−ik(x cos μ + y sin μ)} on the
/// hull gives, by the divergence theorem over the submerged volume, the
/// longitudinal force F1 = −∫_V ∂p/∂x dV = iρgk cos μ ∫ K1 e^{−ikx cos μ} dx
/// and, besides the moment −∫x f3 dx of the vertical force, the moment of
/// F1 about the waterline, M = −∫_V z ∂p/∂x dV = iρgk cos μ ∫ K15
/// e^{−ikx cos μ} dx (pitch bow down = right-handed about +y: moment
/// z F_x − x F_z). The ship is free to surge: with surge eliminated
/// (m(ξ̈1 + z_G θ̈) = F1; no surge restoring, the small surge added mass
/// neglected) the pitch equation about the origin has inertia
/// m(k_yy² + x_G²) — the mass matrix of [`super::StripModel::mass_matrix`]
/// — and the moment M − z_G F1:
///
/// ΔF5 = iρgk cos μ ∫ (K15 − z_G K1) e^{−ikx cos μ} dx.
///
/// In long waves it tends to the wave slope times ρg∇z_B − ρg∇z_G, the
/// part of C55 = ρg∫x²B dx + ρg∇z_B − mgz_G that the waterplane does not
/// give (m = ρ∇ free floating), so the ship follows the wave slope
/// whatever its KG (theory.md §5). Without it the pitch in long waves
/// depended on KG (Wigley III at λ/L = 30: θ/(kζ) = 1.016 at KG 0.17 m,
/// 1.039 at KG 0.25 m).
///
/// * `contour_m` — half contour points, m
/// * `k_rad_m` — wave number, rad/m, ≥ 0
/// * `sin_mu` — sin of the heading
pub fn longitudinal_kernels(contour_m: &[(f64, f64)], k_rad_m: f64, sin_mu: f64) -> (f64, f64) {
    // 3-point Gauss–Legendre on [0, 1]
    const NODES: [(f64, f64); 3] = [
        (0.112_701_665_379_258_3, 5.0 / 18.0),
        (0.5, 8.0 / 18.0),
        (0.887_298_334_620_741_7, 5.0 / 18.0),
    ];
    let ks = k_rad_m * sin_mu;
    let strip = |y: f64| {
        // ∫₀^y cos(ks y′) dy′ = y sinc(ks y)
        let t = ks * y;
        if t.abs() < 1e-4 {
            y * (1.0 - t * t / 6.0)
        } else {
            t.sin() / ks
        }
    };
    let (mut k1, mut k15) = (0.0, 0.0);
    for seg in contour_m.windows(2) {
        let (y0, z0) = seg[0];
        let (y1, z1) = seg[1];
        let dz = z1 - z0;
        if dz == 0.0 {
            continue;
        }
        for (t, w) in NODES {
            let y = y0 + t * (y1 - y0);
            let z = z0 + t * dz;
            let f = (k_rad_m * z).exp() * strip(y) * w * dz;
            k1 -= f;
            k15 -= z * f;
        }
    }
    (2.0 * k1, 2.0 * k15)
}

/// K_D of a contour potential (one side given; heave is symmetric), m²/s per
/// (m/s) · m = m², midpoint rule on the potential's own elements.
///
/// * `k_rad_m` — wave number of the incident wave, rad/m
/// * `sin_mu` — sin of the heading
pub fn diffraction_kernel(potential: &ContourPotential, k_rad_m: f64, sin_mu: f64) -> Complex64 {
    let mut weights = Vec::new();
    diffraction_weights(potential, k_rad_m, sin_mu, &mut weights);
    weighted_potential_sum(potential, &weights)
}

/// The real quadrature weights of [`diffraction_kernel`] at the points of
/// `potential`, w_j = [n_z cos(k y sin μ) − n_y sin μ sin(k y sin μ)] e^{kz} dl
/// (m), written into `out`. They depend only on the contour geometry, k and
/// sin μ — not on the potential values or the encounter frequency — so the
/// coupled solver reuses them across speeds.
pub(crate) fn diffraction_weights(
    potential: &ContourPotential,
    k_rad_m: f64,
    sin_mu: f64,
    out: &mut Vec<f64>,
) {
    let mut decay = Vec::new();
    diffraction_decay(potential, k_rad_m, &mut decay);
    diffraction_weights_from_decay(potential, k_rad_m, sin_mu, &decay, out);
}

/// The factor e^{kz} dl (m) of the weights of [`diffraction_weights`] at the
/// points of `potential`, written into `out`: independent of the heading,
/// so the coupled solver shares it between the headings' sin μ.
pub(crate) fn diffraction_decay(potential: &ContourPotential, k_rad_m: f64, out: &mut Vec<f64>) {
    out.clear();
    out.extend(
        potential
            .points_m
            .iter()
            .zip(&potential.lengths_m)
            .map(|(&(_, z), &dl)| (k_rad_m * z).exp() * dl),
    );
}

/// The weights of [`diffraction_weights`] from the factors e^{kz} dl of
/// [`diffraction_decay`] (`decay`, one per point): w_j = n_z e^{kz} dl for
/// sin μ = 0 (no trigonometric function), else
/// [n_z cos(k y sin μ) − n_y sin μ sin(k y sin μ)] e^{kz} dl.
pub(crate) fn diffraction_weights_from_decay(
    potential: &ContourPotential,
    k_rad_m: f64,
    sin_mu: f64,
    decay: &[f64],
    out: &mut Vec<f64>,
) {
    out.clear();
    let geometry = potential.points_m.iter().zip(&potential.normals).zip(decay);
    if sin_mu == 0.0 {
        out.extend(geometry.map(|((_, &(_, nz)), &ed)| nz * ed));
    } else {
        out.extend(geometry.map(|((&(y, _), &(ny, nz)), &ed)| {
            let (s, c) = (k_rad_m * sin_mu * y).sin_cos();
            (nz * c - ny * sin_mu * s) * ed
        }));
    }
}

/// K_D = 2 Σ ψ_j w_j with the weights of [`diffraction_weights`].
pub(crate) fn weighted_potential_sum(potential: &ContourPotential, weights: &[f64]) -> Complex64 {
    let mut sum = Complex64::new(0.0, 0.0);
    for (&psi, &w) in potential.potential_m.iter().zip(weights) {
        sum += psi * w;
    }
    2.0 * sum
}

/// K_FK, K1 and K15 of a half contour in one pass ([`froude_krylov_kernel`]
/// and [`longitudinal_kernels`] together, for the coupled sweep): one
/// complex exponential E = e^{kz + iky sin μ} per contour point (a real one
/// e^{kz} for sin μ = 0), shared by the three kernels. K_FK is
/// [`froude_krylov_kernel`] bit for bit (the same expressions); K1 and K15
/// are the exact segment integrals instead of the 3-point Gauss rule of
/// [`longitudinal_kernels`] (they agree to rounding-level quadrature error,
/// ~1e-13 relative on the hulls checked).
///
/// On a straight segment y = y0 + t Δy, z = z0 + t Δz (t ∈ [0, 1]),
/// E(t) = E0 e^{βt}, β = (kΔz, k sin μ Δy), and with
/// J_n = ∫₀¹ tⁿ E(t) dt (J0 = (E1 − E0)/β, J1 = (E1 − J0)/β,
/// J2 = (E1 − 2 J1)/β; for |β| < 0.05, where these lose digits to
/// cancellation: about the midpoint, with x = β/2 and Ē = (E0 + E1)/2,
/// J0 = Ē tanh(x)/x = Ē (1 − x² R) and J1 = J0/2 + Ē (x/2) R,
/// R = (x − tanh x)/x³ by five terms of its series in x² ([`TANH_R`]); for
/// sin μ = 0, E0 times the Taylor series of ∫₀¹ tⁿ e^{βt} dt with as many
/// terms as |β| needs, [`series_terms`]):
///
/// * ∫₀^y cos(k sin μ y′) dy′ e^{kz} = Im E/(k sin μ) (k sin μ ≠ 0), so
///   K1 = −2 Σ Δz Im J0/(k sin μ), K15 = −2 Σ Δz Im(z0 J0 + Δz J1)/(k sin μ);
/// * for sin μ = 0 it is y e^{kz} (E and β real): K1 = −2 Σ Δz (y0 J0 + Δy J1),
///   K15 = −2 Σ Δz (z0 y0 J0 + (z0 Δy + Δz y0) J1 + Δz Δy J2).
///
/// Cost per segment: one exponential (complex: exp and sincos) and, on the
/// short segments of a dense polyline in long waves, one complex series of
/// five terms in x² (three real ones of [`series_terms`] terms for
/// sin μ = 0).
///
/// * `contour_m` — half contour points, m
/// * `k_rad_m` — wave number, rad/m, ≥ 0
/// * `sin_mu` — sin of the heading
pub fn wave_kernels(contour_m: &[(f64, f64)], k_rad_m: f64, sin_mu: f64) -> (f64, f64, f64) {
    let mut decay = Vec::new();
    contour_decay(contour_m, k_rad_m, &mut decay);
    wave_kernels_with_decay(contour_m, &decay, k_rad_m, sin_mu)
}

/// e^{kz} at the points of a contour, written into `out` (the real factor
/// of E = e^{kz + iky sin μ}, the same for every heading).
pub(crate) fn contour_decay(contour_m: &[(f64, f64)], k_rad_m: f64, out: &mut Vec<f64>) {
    out.clear();
    out.extend(contour_m.iter().map(|&(_, z)| (k_rad_m * z).exp()));
}

/// [`wave_kernels`] with e^{kz} of every contour point given (`decay`, from
/// [`contour_decay`] at the same k; shared by the headings of one ω):
/// E = e^{kz} (cos(k y sin μ), sin(k y sin μ)), bit for bit the complex
/// exponential.
pub(crate) fn wave_kernels_with_decay(
    contour_m: &[(f64, f64)],
    decay: &[f64],
    k_rad_m: f64,
    sin_mu: f64,
) -> (f64, f64, f64) {
    let n = contour_m.len().min(decay.len());
    let (contour_m, decay) = (&contour_m[..n], &decay[..n]);
    let ks = k_rad_m * sin_mu;
    if ks == 0.0 {
        return wave_kernels_real(contour_m, decay, k_rad_m);
    }
    let point = |j: usize| Complex64::from_polar(decay[j], ks * contour_m[j].0);
    if contour_m.is_empty() {
        return (0.0, 0.0, 0.0);
    }
    let one = Complex64::new(1.0, 0.0);
    let (mut fk, mut k1, mut k15) = (0.0, 0.0, 0.0);
    let mut e0 = point(0);
    for (j, seg) in contour_m.windows(2).enumerate() {
        let (y0, z0) = seg[0];
        let (y1, z1) = seg[1];
        let dy = y1 - y0;
        let dz = z1 - z0;
        let e1 = point(j + 1);
        let beta = Complex64::new(k_rad_m * (z1 - z0), k_rad_m * sin_mu * dy);
        let b2 = beta.norm_sqr();
        // the Froude–Krylov kernel exactly as froude_krylov_kernel
        let mean_re = if b2 < 1e-8 {
            (e0 * (one + beta / 2.0 + beta * beta / 6.0)).re
        } else {
            let d = e1 - e0;
            (d.re * beta.re + d.im * beta.im) / b2
        };
        fk += -dy * mean_re;
        if dz != 0.0 {
            let (j0, j1) = if b2 < SERIES_LIMIT {
                // about the segment's midpoint, x = β/2, Ē = (E0 + E1)/2:
                // J0 = Ē tanh(x)/x = Ē (1 − x² R), J1 = J0/2 + Ē (x/2) R,
                // R = (x − tanh x)/x³ by its series in x² (TANH_R)
                let x = beta * 0.5;
                let w = x * x;
                let mut r = Complex64::new(TANH_R[TANH_R.len() - 1], 0.0);
                for &c in TANH_R[..TANH_R.len() - 1].iter().rev() {
                    r = r * w + c;
                }
                let mean = (e0 + e1) * 0.5;
                let j0 = mean * (one - w * r);
                (j0, j0 * 0.5 + mean * (x * r) * 0.5)
            } else {
                let inv = beta.inv();
                let j0 = (e1 - e0) * inv;
                (j0, (e1 - j0) * inv)
            };
            k1 -= dz * j0.im / ks;
            k15 -= dz * (z0 * j0 + dz * j1).im / ks;
        }
        e0 = e1;
    }
    (2.0 * fk, 2.0 * k1, 2.0 * k15)
}

/// [`wave_kernels`] for sin μ = 0 (head and following seas, and k = 0):
/// E = e^{kz} and β = kΔz are real, so the same expressions in real
/// arithmetic (K_FK bit for bit as [`froude_krylov_kernel`], whose complex
/// operations on numbers with zero imaginary parts round alike).
fn wave_kernels_real(contour_m: &[(f64, f64)], decay: &[f64], k_rad_m: f64) -> (f64, f64, f64) {
    let Some(&first) = decay.first() else {
        return (0.0, 0.0, 0.0);
    };
    let (mut fk, mut k1, mut k15) = (0.0, 0.0, 0.0);
    let mut e0 = first;
    for (seg, &e1) in contour_m.windows(2).zip(&decay[1..]) {
        let (y0, z0) = seg[0];
        let (y1, z1) = seg[1];
        let dy = y1 - y0;
        let dz = z1 - z0;
        let beta = k_rad_m * (z1 - z0);
        let b2 = beta * beta;
        let mean = if b2 < 1e-8 {
            e0 * (1.0 + beta / 2.0 + beta * beta / 6.0)
        } else {
            ((e1 - e0) * beta) / b2
        };
        fk += -dy * mean;
        if dz != 0.0 {
            let (j0, j1, j2) = if b2 < SERIES_LIMIT {
                let m = series_terms(b2);
                let (mut s0, mut s1, mut s2) =
                    (SERIES_T0[m - 1], SERIES_T1[m - 1], SERIES_T2[m - 1]);
                for j in (0..m - 1).rev() {
                    s0 = s0 * beta + SERIES_T0[j];
                    s1 = s1 * beta + SERIES_T1[j];
                    s2 = s2 * beta + SERIES_T2[j];
                }
                (e0 * s0, e0 * s1, e0 * s2)
            } else {
                let inv = 1.0 / beta;
                let j0 = (e1 - e0) * inv;
                let j1 = (e1 - j0) * inv;
                (j0, j1, (e1 - 2.0 * j1) * inv)
            };
            k1 -= dz * (y0 * j0 + dy * j1);
            k15 -= dz * (z0 * y0 * j0 + (z0 * dy + dz * y0) * j1 + dz * dy * j2);
        }
        e0 = e1;
    }
    (2.0 * fk, 2.0 * k1, 2.0 * k15)
}

/// Most terms of the Taylor series of ∫₀¹ tⁿ e^{βt} dt = Σ_m βᵐ/(m! (m + n + 1))
/// used for |β| < 0.05 (the first left out, 0.05⁹/9!, is below 1e-17).
const SERIES: usize = 9;

/// The Taylor coefficients of R(x) = (x − tanh x)/x³ = Σ_m r_m x^{2m}
/// (from tanh x = x − x³/3 + 2x⁵/15 − 17x⁷/315 + 62x⁹/2835
/// − 1382x¹¹/155925 + …), for the midpoint form of J0, J1 in
/// [`wave_kernels`]: at |β| < 0.05 (|x| < 0.025, |x²| < 6.3e-4) the first
/// term left out, (21844/6081075)|x|^{10} ≈ 3e-19, is below 1e-17 of
/// R ≈ 1/3, and R enters J0 multiplied by x².
const TANH_R: [f64; 5] = [
    1.0 / 3.0,
    -2.0 / 15.0,
    17.0 / 315.0,
    -62.0 / 2835.0,
    1382.0 / 155_925.0,
];

/// |β|² below which the series replace the closed forms (|β| < 0.05: the
/// closed forms lose about log10(1/|β|) digits to cancellation).
const SERIES_LIMIT: f64 = 0.0025;

/// Upper bounds on |β|² for m = 1 … [`SERIES`] − 1 series terms:
/// |β|^m/m! < 1e-17 (the first term left out, which bounds the ones after
/// it, below 1e-17 relative to the leading term 1/(n + 1) ≥ 1/3), i.e.
/// |β|² < (1e-17 m!)^{2/m}, rounded down (test `series_limits_bound_the_first_omitted_term`).
const SERIES_TERM_LIMITS: [f64; SERIES - 1] = [
    1.0e-34, 1.99e-17, 1.53e-11, 1.54e-8, 1.07e-6, 1.93e-5, 1.58e-4, 7.96e-4,
];

/// The number of series terms for |β|² = `b2` < [`SERIES_LIMIT`]: the
/// fewest whose first left-out term is below 1e-17 (e.g. 6 for |β| = 0.004,
/// 8 for |β| = 0.02, [`SERIES`] up to |β| = 0.05).
fn series_terms(b2: f64) -> usize {
    SERIES_TERM_LIMITS
        .iter()
        .position(|&l| b2 < l)
        .map_or(SERIES, |i| i + 1)
}

/// The coefficients 1/(m! (m + n + 1)), m = 0 … [`SERIES`] − 1.
const fn series_coefficients(n: usize) -> [f64; SERIES] {
    let mut c = [0.0; SERIES];
    let mut fact = 1.0;
    let mut m = 0;
    while m < SERIES {
        c[m] = 1.0 / (fact * (m + n + 1) as f64);
        fact *= (m + 1) as f64;
        m += 1;
    }
    c
}

const SERIES_T0: [f64; SERIES] = series_coefficients(0);
const SERIES_T1: [f64; SERIES] = series_coefficients(1);
const SERIES_T2: [f64; SERIES] = series_coefficients(2);

#[cfg(test)]
mod tests {
    use super::*;

    /// A half contour: y = b(1 − (z/t)²)^p sampled at n points.
    fn contour(n: usize, b: f64, t: f64, p: f64) -> Vec<(f64, f64)> {
        (0..=n)
            .map(|i| {
                let z = -t * i as f64 / n as f64;
                (b * (1.0 - (z / t).powi(2)).max(0.0).powf(p), z)
            })
            .collect()
    }

    #[test]
    fn wave_kernels_match_the_separate_kernels() {
        // fine (series branch) and coarse (closed forms) segments
        for c in [contour(64, 0.15, 0.1875, 0.5), contour(6, 10.0, 5.0, 1.0)] {
            for k in [1e-3, 0.3, 2.0, 5.2, 40.0] {
                for mu in [0.0_f64, 30.0, 90.0, 150.0, 180.0] {
                    let s = mu.to_radians().sin();
                    let (fk, k1, k15) = wave_kernels(&c, k, s);
                    assert_eq!(fk.to_bits(), froude_krylov_kernel(&c, k, s).to_bits());
                    // the 3-point Gauss rule on the polyline refined 256
                    // times (exact to O((k h/256)^6) per segment)
                    let fine: Vec<(f64, f64)> = c
                        .windows(2)
                        .flat_map(|w| {
                            (0..256).map(move |j| {
                                let t = j as f64 / 256.0;
                                (
                                    w[0].0 + t * (w[1].0 - w[0].0),
                                    w[0].1 + t * (w[1].1 - w[0].1),
                                )
                            })
                        })
                        .chain(c.last().copied())
                        .collect();
                    let (g1, g15) = longitudinal_kernels(&fine, k, s);
                    let tol = if k > 10.0 || c.len() < 10 {
                        1e-9
                    } else {
                        1e-11
                    };
                    assert!(
                        (k1 - g1).abs() <= tol * g1.abs().max(1e-300),
                        "{k} {mu}: {k1} {g1}"
                    );
                    assert!(
                        (k15 - g15).abs() <= tol * g15.abs().max(1e-300),
                        "{k} {mu}: {k15} {g15}"
                    );
                }
            }
        }
    }

    #[test]
    fn series_limits_bound_the_first_omitted_term() {
        // m terms below SERIES_TERM_LIMITS[m − 1]: |β|^m/m! < 1e-17 at the
        // limit, and the limit is within 1 % of the exact bound (not needlessly
        // small); beyond the last limit all SERIES terms (SERIES_LIMIT)
        let mut fact = 1.0;
        for (i, &l) in SERIES_TERM_LIMITS.iter().enumerate() {
            let m = i + 1;
            fact *= m as f64;
            let exact = (1e-17 * fact).powf(2.0 / m as f64);
            assert!(l <= exact && l > 0.99 * exact, "{m}: {l} {exact}");
            assert!(l.sqrt().powi(m as i32) / fact < 1e-17);
            assert_eq!(series_terms(0.999 * l), m);
            assert_eq!(series_terms(l), m + 1);
        }
        fact *= SERIES as f64;
        assert!(SERIES_LIMIT.sqrt().powi(SERIES as i32) / fact < 1e-17);
        assert_eq!(series_terms(0.9 * SERIES_LIMIT), SERIES);
    }

    #[test]
    fn wave_kernels_series_match_the_full_series() {
        // the truncated series against all SERIES terms, on segments at
        // each term count (|β| from 1e-9 to 0.049)
        for &b in &[1e-9, 1e-6, 1e-4, 3e-3, 0.01, 0.02, 0.03, 0.049] {
            for &(re, im) in &[(1.0, 0.0), (0.6, 0.8), (0.0, 1.0), (-0.3, 0.95)] {
                let beta = Complex64::new(b * re, b * im);
                let m = series_terms(beta.norm_sqr());
                for c in [&SERIES_T0, &SERIES_T1, &SERIES_T2] {
                    let horner = |n: usize| {
                        let mut s = Complex64::new(c[n - 1], 0.0);
                        for &cm in c[..n - 1].iter().rev() {
                            s = s * beta + cm;
                        }
                        s
                    };
                    let (short, full) = (horner(m), horner(SERIES));
                    assert!((short - full).norm() <= 4e-16 * full.norm(), "{b}: {m}");
                }
                // the midpoint (tanh) form of the complex path against the
                // full Taylor series, with e^β = 1 + β S0 (E0 = 1)
                let full = |c: &[f64; SERIES]| {
                    let mut s = Complex64::new(c[SERIES - 1], 0.0);
                    for &cm in c[..SERIES - 1].iter().rev() {
                        s = s * beta + cm;
                    }
                    s
                };
                let (s0, s1) = (full(&SERIES_T0), full(&SERIES_T1));
                let x = beta * 0.5;
                let w = x * x;
                let mut r = Complex64::new(TANH_R[TANH_R.len() - 1], 0.0);
                for &c in TANH_R[..TANH_R.len() - 1].iter().rev() {
                    r = r * w + c;
                }
                let mean = (Complex64::new(2.0, 0.0) + beta * s0) * 0.5;
                let j0 = mean * (Complex64::new(1.0, 0.0) - w * r);
                let j1 = j0 * 0.5 + mean * (x * r) * 0.5;
                assert!((j0 - s0).norm() <= 4e-16 * s0.norm(), "{b}: {j0} {s0}");
                assert!((j1 - s1).norm() <= 4e-16 * s1.norm(), "{b}: {j1} {s1}");
            }
        }
    }

    #[test]
    fn wave_kernels_real_path_matches_the_complex_one() {
        // sin μ = 0 takes the real path; a tiny sin μ the complex one
        // (K1, K15 through Im E/(k sin μ), continuous in sin μ: the kernels
        // change by O((k y sin μ)²) ≤ 1e-12 here)
        for c in [contour(64, 0.15, 0.1875, 0.5), contour(6, 10.0, 5.0, 1.0)] {
            for k in [1e-3, 0.3, 2.0, 5.2] {
                let (f0, a0, b0) = wave_kernels(&c, k, 0.0);
                let (f1, a1, b1) = wave_kernels(&c, k, 1e-7);
                for (x, y) in [(f0, f1), (a0, a1), (b0, b1)] {
                    assert!((x - y).abs() <= 1e-9 * y.abs(), "{k}: {x} {y}");
                }
            }
        }
    }

    #[test]
    fn wave_kernels_exact_for_a_box() {
        // box of half beam b, draught t, head seas: K1 = 2 b (1 − e^{−kt})/k,
        // K15 = 2 b ∫_{−t}^0 z e^{kz} dz
        let (b, t) = (10.0, 5.0);
        let c = [(b, 0.0), (b, -t), (0.0, -t)];
        for k in [1e-4, 0.01, 0.1, 1.0] {
            let (_, k1, k15) = wave_kernels(&c, k, 0.0);
            let e = (-k * t).exp();
            let one_minus_e = -(-k * t).exp_m1();
            let want1 = 2.0 * b * one_minus_e / k;
            let want15 = 2.0 * b * (t * e / k - one_minus_e / (k * k));
            assert!((k1 - want1).abs() < 1e-12 * want1.abs(), "{k1} {want1}");
            assert!(
                (k15 - want15).abs() < 1e-11 * want15.abs(),
                "{k15} {want15}"
            );
        }
    }
}
