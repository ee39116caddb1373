//! N-parameter conformal sections ("close-fit conformal mapping"): the
//! generalisation of the Lewis form to as many odd terms as the contour
//! needs (von Kerczek & Tuck 1969; de Jong 1973; Journée & Adegeest 2003,
//! SEAWAY theoretical manual §3.1), so that the Ursell–Tasai multipole
//! solution of [`crate::multipole`] applies to the real shape of a section,
//! not to a two-parameter stand-in.
//!
//! # Mapping (internal plane of [`crate::multipole`])
//! Z = x + i y, x horizontal (the project's y), **y down** (minus the
//! project's z), fluid in y > 0, scale factor M = 1:
//!
//! Z(ζ) = ζ + Σ_{n=1}^{N} a_{2n−1} ζ^{−(2n−1)},  ζ = e^{iψ} on the body,
//!
//! ψ = 0 at the waterline, ψ = π/2 at the keel. Hence
//! x(ψ) = cos ψ + Σ a_{2n−1} cos((2n−1)ψ),
//! y(ψ) = sin ψ − Σ a_{2n−1} sin((2n−1)ψ),
//! half beam b = 1 + Σ a_{2n−1}, draught d = 1 + Σ (−1)^n a_{2n−1}
//! (= 1 − a1 + a3 − a5 + …), dZ/dζ = 1 − Σ (2n−1) a_{2n−1} ζ^{−2n}.
//! The Lewis form is N = 2 (a1, a3). In metres the contour is M·Z with
//! M = (B/2)/b.
//!
//! # Close-fit mapping of a contour ([`fit`])
//! The idea is that of von Kerczek & Tuck (1969, *J. Ship Res.* 13) and
//! de Jong (1973, Delft report 314), as described in Journée's SEAWAY
//! manual (TU Delft report 1370, §3): choose the coefficients so that the
//! mapped unit circle passes as close as possible to the offsets. The code
//! here is this crate's own:
//!
//! * **Points.** The offsets polyline P (validated by the contour rules of
//!   [`crate::closefit`], closed by a flat bottom when the last point is off
//!   the centreplane), its vertices plus [`FIT_SAMPLES`] = 128 points
//!   spaced uniformly in arc length, each weighted by its share of the arc
//!   length (so the fit sees the shape between sparse offsets, and a
//!   cluster of offsets does not dominate it).
//! * **Unknowns.** c₀ = M and c_n = M a_{2n−1}, n = 1 … N; the mapped point
//!   at angle ψ is linear in c: x = c₀ cos ψ + Σ c_n cos((2n−1)ψ),
//!   y = c₀ sin ψ − Σ c_n sin((2n−1)ψ) (internal axes, y down = −z).
//! * **Constraints, exact.** x(0) = c₀ + Σ c_n = B/2 and
//!   y(π/2) = c₀ − c₁ + c₂ − … = T are eliminated:
//!   c₀ = (B/2 + T)/2 − Σ_{n even} c_n, c₁ = (B/2 − T)/2 − Σ_{n odd ≥ 3} c_n,
//!   leaving N − 1 free unknowns; the waterline point and the keel point are
//!   met to round-off. The **area is not imposed** (it is quadratic in c;
//!   imposing it would trade shape for one integral, while the multipole
//!   solution depends on the shape): [`ConformalFit::area_mismatch`]
//!   reports it (−0.09 … +0.20 % for every shape the default tolerance
//!   accepts in the study below; |ΔA| ≲ d_H × girth).
//! * **Iteration.** Initial angles ψ_i ∝ arc length (0 at the waterline,
//!   π/2 at the keel). Each iteration (a) solves the linear least-squares
//!   problem for c at fixed ψ_i (nalgebra SVD), with one row per point along
//!   the current curve's normal at ψ_i and one along its tangent weighted by
//!   μ, and (b) moves each ψ_i to the nearest point of the new curve (Newton
//!   on |Z(ψ) − P_i|²/2 from the old angle, steps ≤ 0.1 rad, kept in
//!   [ψ_{i−1}, π/2] so ψ stays monotone; ψ = 0 and π/2 fixed at the ends).
//!   μ = 1 is the plain alternation (a step that cannot increase the sum of
//!   squared distances F); small μ is the tangent-distance (Gauss–Newton)
//!   step, much faster near the solution. μ starts at 0.1, is divided by 4
//!   after a step that lowers F (down to 1e-3) and multiplied by 4 after one
//!   that does not (which is then rejected), as in Levenberg–Marquardt; once
//!   a full-weight step succeeds after a rejected one, the rest of that N
//!   keeps μ = 1 (on some stations the tangent steps keep failing, and
//!   alternating would waste every other iteration: a Wigley III station
//!   took 40 iterations without converging, now 29 to convergence). Both
//!   steps have the same fixed points (residuals normal to the curve).
//!   **Converged** when an accepted step lowers F by less than
//!   [`FIT_CONVERGENCE`] = 1e-7 of F, or a full-weight step does not lower
//!   it; at most [`MAX_FIT_ITERATIONS`] = 40 (a fit that has not converged
//!   by then is still measured and judged like any other). Measured: 3–7
//!   iterations per N on most shapes (1 where the added coefficient is zero
//!   by symmetry, 31 on the skeg station at N = 3, no convergence on the
//!   bulb at high N); converging to 1e-15 instead changes no d_H/B of the
//!   study by more than 1e-5.
//! * **N.** N = 2, 4, 6, … up to [`FitOptions::max_coefficients`], each warm
//!   started from the previous N (its coefficients and angles); the first
//!   **admissible** ([`ConformalForm::defect`]) fit with d_H/B ≤ the
//!   tolerance is returned, else the admissible one of least deviation
//!   (then [`ConformalFit::accepted`] is false). The least-squares fit is
//!   an L2 fit: d_H (an L∞ measure) is not monotone in N, and between
//!   offsets a high-N curve may wiggle; the Hausdorff distance is measured
//!   in both directions against the polyline, so a wiggle that leaves it
//!   counts.
//! * **Deviation.** d_H/B between the offsets polyline and the mapped curve
//!   by the branch and bound of [`crate::lewis_fit`] (shared code), the
//!   mapped curve sampled adaptively in ψ with chords within 4e-5·B (d_H/B
//!   to ~1e-4), and within 2e-6·B (to ~1e-5) for an admissible N within
//!   2·4e-5 of the tolerance, where the finer value decides.
//! * **Cost.** An N whose fitted points alone are farther than 1.1 × the
//!   tolerance from the curve is not measured further
//!   ([`ConformalTrial::screened`]); N goes in steps of [`FIT_STEP`] = 2;
//!   the least-squares step uses the normal equations (Cholesky; SVD if
//!   they are singular); a polyline already denser than [`FIT_SAMPLES`]
//!   segments is not densified; a monotone contour skips the O(n²)
//!   self-intersection test. [`fit_from`] starts at the N and coefficients
//!   of a neighbouring station. Measured on the 41 stations of Wigley III
//!   (81-point solver polylines): 0.5–0.7 ms per station with the
//!   neighbour's start, 1.2 ms from scratch (`benches/solvers.rs`,
//!   `conformal_fit/*`).
//!
//! **Study** (`tests/conformal_fit.rs`, ignored test `study_table`):
//! 100·d_H/B (per cent of the beam) of the fit for each N, "inadm." where
//! the fitted mapping is not admissible, "~" where it did not converge;
//! last column the N chosen at the default tolerance (0.3 %), "no" where
//! no N ≤ 12 meets it. Shapes: Wigley sections y = b(1 − (z/T)²), points
//! equally spaced in z; box of B/T 2 with bilge radius r (16 points on the
//! bilge); a 21-point semicircle (its chords are 0.038 % of B from the
//! circle, the floor of every N); a straight V of B/T 2; knuckled flare
//! (waterline half beam 1, 0.85 at 0.3 T) and tumblehome (0.9, 1); a bulb
//! (half beam 0.4 at the waterline, circle of radius 0.5 below); the 24
//! S-175 stations of `hulls/s175.toml` (aft to fore; st 4 has the skeg,
//! 21–24 the bulbous bow).
//!
//! | shape | N=2 | 3 | 4 | 5 | 6 | 7 | 8 | 9 | 10 | 11 | 12 | N at 0.3 % |
//! |---|---|---|---|---|---|---|---|---|---|---|---|---|
//! | Wigley B/T 0.3 11 pt | 2.819 | 1.318 | 0.737 | 0.498 | 0.328 | 0.256 | 0.178 | 0.155 | 0.116 | 0.120 | 0.106 | 7 |
//! | Wigley B/T 0.3 21 pt | 2.766 | 1.286 | 0.748 | 0.502 | 0.355 | 0.272 | 0.209 | 0.172 | 0.138 | 0.120 | 0.100 | 7 |
//! | Wigley B/T 0.5 11 pt | 2.979 | 1.475 | 0.866 | 0.599 | 0.413 | 0.324 | 0.237 | 0.200 | 0.153 | 0.142 | 0.119 | 8 |
//! | Wigley B/T 0.5 21 pt | 2.912 | 1.434 | 0.867 | 0.595 | 0.431 | 0.334 | 0.262 | 0.217 | 0.178 | 0.154 | 0.130 | 8 |
//! | Wigley B/T 1 11 pt | 2.882 | 1.586 | 1.012 | 0.734 | 0.542 | 0.436 | 0.343 | 0.291 | 0.235 | 0.207 | 0.172 | 9 |
//! | Wigley B/T 1 21 pt | 2.860 | 1.528 | 0.992 | 0.716 | 0.543 | 0.434 | 0.353 | 0.297 | 0.251 | 0.219 | 0.190 | 9 |
//! | Wigley B/T 1.5 11 pt | 2.548 | 1.493 | 0.999 | 0.748 | 0.572 | 0.470 | 0.381 | 0.329 | 0.275 | 0.243 | 0.207 | 10 |
//! | Wigley B/T 1.5 21 pt | 2.552 | 1.436 | 0.969 | 0.722 | 0.563 | 0.459 | 0.381 | 0.326 | 0.281 | 0.248 | 0.218 | 10 |
//! | Wigley B/T 2 11 pt | 2.232 | 1.354 | 0.932 | 0.711 | 0.556 | 0.462 | 0.382 | 0.332 | 0.283 | 0.252 | 0.219 | 10 |
//! | Wigley B/T 2 21 pt | 2.243 | 1.317 | 0.899 | 0.683 | 0.542 | 0.448 | 0.377 | 0.326 | 0.283 | 0.252 | 0.224 | 10 |
//! | box B/T 2 r/T 0.1 | 1.426 | 1.426 | 0.189 | 0.189 | 0.126 | 0.126 | 0.130 | 0.130 | 0.099 | 0.099 | 0.063 | 4 |
//! | box B/T 2 r/T 0.25 | 0.390 | 0.390 | 0.329 | 0.329 | 0.173 | 0.173 | 0.060 | 0.060 | 0.060 | 0.060 | 0.048 | 6 |
//! | box B/T 2 r/T 0.5 | 0.785 | 0.785 | 0.198 | 0.198 | 0.126 | 0.126 | 0.060 | 0.060 | 0.053 | 0.053 | 0.034 | 4 |
//! | semicircle 21 pt | 0.038 | 0.038 | 0.038 | 0.038 | 0.037 | 0.037 | 0.037 | 0.037 | 0.036 | 0.036 | 0.035 | 2 |
//! | V B/T 2 11 pt | 1.333 | 1.333 | 0.564 | 0.564 | 0.329 | 0.329 | 0.222 | 0.222 | 0.162 | 0.162 | 0.126 | 8 |
//! | flare 0.85 B/T 2 | 6.787 | 4.675 | 2.857 | 1.697 | 0.954 | 0.715 | 0.652 | 0.659 | 0.654 | 0.630 | 0.587 | no |
//! | tumblehome 0.9 B/T 2 | 5.075 | 4.560 | 4.019 | 3.408 | 2.916 | 2.345 | 1.925 | 1.671 | 1.485 | 1.348 | 1.252 | no |
//! | bulb R/bw 1.25 neck 30 | 20.938 | 21.130 | 28.984~ | inadm. | inadm. | inadm. | inadm. | inadm. | inadm. | inadm. | inadm. | no |
//! | S-175 st 1 x -89.1625 | 1.639 | 1.215 | 0.710 | 0.579 | 0.427 | 0.371 | 0.298 | 0.263 | 0.222 | 0.202 | 0.177 | 8 |
//! | S-175 st 2 x -87.5 | 2.155 | 1.738 | 0.958 | 0.609 | 0.373 | 0.311 | 0.270 | 0.259 | 0.233 | 0.211 | 0.187 | 8 |
//! | S-175 st 3 x -83.125 | 1.088 | 0.985 | 0.640 | 0.575 | 0.420 | 0.326 | 0.261 | 0.243 | 0.215 | 0.202 | 0.188 | 8 |
//! | S-175 st 4 x -78.75 | inadm. | 13.535 | 2.655 | 2.605 | 1.908 | 1.563 | 1.538 | 1.282 | 1.006 | 0.999 | 0.958 | no |
//! | S-175 st 5 x -70 | 4.932 | 1.056 | 0.765 | 0.749 | 0.696 | 0.420 | 0.356 | 0.318 | 0.305 | 0.269 | 0.290 | 11 |
//! | S-175 st 6 x -61.25 | 3.159 | 0.741 | 0.614 | 0.649 | 0.499 | 0.368 | 0.268 | 0.256 | 0.234 | 0.196 | 0.208 | 8 |
//! | S-175 st 7 x -52.5 | 2.431 | 0.958 | 0.685 | 0.542 | 0.444 | 0.362 | 0.286 | 0.280 | 0.276 | 0.204 | 0.181 | 8 |
//! | S-175 st 8 x -43.75 | 1.799 | 0.880 | 0.744 | 0.568 | 0.430 | 0.324 | 0.244 | 0.209 | 0.209 | 0.186 | 0.190 | 8 |
//! | S-175 st 9 x -35 | 1.360 | 0.462 | 0.337 | 0.248 | 0.226 | 0.225 | 0.233 | 0.202 | 0.190 | 0.177 | 0.168 | 5 |
//! | S-175 st 10 x -26.25 | 1.068 | 0.399 | 0.396 | 0.344 | 0.264 | 0.227 | 0.226 | 0.219 | 0.148 | 0.142 | 0.141 | 6 |
//! | S-175 st 11 x -17.5 | 0.467 | 0.599 | 0.487 | 0.288 | 0.289 | 0.290 | 0.288 | 0.264 | 0.213 | 0.209 | 0.177 | 5 |
//! | S-175 st 12 x -8.75 | 1.030 | 0.671 | 0.458 | 0.292 | 0.253 | 0.194 | 0.155 | 0.172 | 0.165 | 0.152 | 0.152 | 5 |
//! | S-175 st 13 x 0 | 1.151 | 0.569 | 0.412 | 0.283 | 0.215 | 0.148 | 0.168 | 0.161 | 0.164 | 0.145 | 0.139 | 5 |
//! | S-175 st 14 x 8.75 | 0.658 | 0.468 | 0.386 | 0.184 | 0.174 | 0.181 | 0.155 | 0.155 | 0.184 | 0.178 | 0.148 | 5 |
//! | S-175 st 15 x 17.5 | 0.949 | 0.473 | 0.431 | 0.271 | 0.153 | 0.138 | 0.159 | 0.160 | 0.123 | 0.125 | 0.128 | 5 |
//! | S-175 st 16 x 26.25 | 1.693 | 0.612 | 0.478 | 0.435 | 0.346 | 0.348 | 0.306 | 0.299 | 0.202 | 0.193 | 0.200 | 9 |
//! | S-175 st 17 x 35 | 2.392 | 1.072 | 0.847 | 0.645 | 0.522 | 0.460 | 0.387 | 0.363 | 0.298 | 0.285 | 0.250 | 10 |
//! | S-175 st 18 x 43.75 | 3.111 | 1.511 | 1.079 | 0.793 | 0.602 | 0.487 | 0.394 | 0.333 | 0.325 | 0.266 | 0.219 | 11 |
//! | S-175 st 19 x 52.5 | 3.880 | 1.994 | 1.475 | 1.072 | 0.854 | 0.761 | 0.665 | 0.510 | 0.473 | 0.411 | 0.375 | no |
//! | S-175 st 20 x 61.25 | 5.403 | 3.220 | 2.116 | 1.562 | 1.218 | 1.070 | 0.872 | 0.728 | 0.656 | 0.538 | 0.505 | no |
//! | S-175 st 21 x 70 | 7.784 | 5.236 | 3.236 | 2.777 | 2.493 | 2.364 | 2.133 | 1.988 | 1.833 | 1.648 | 1.466 | no |
//! | S-175 st 22 x 78.75 | 10.201 | 9.172 | 6.652 | 5.197 | 4.245 | 4.016 | 3.693 | 3.483 | 3.271 | 3.024 | 2.807 | no |
//! | S-175 st 23 x 83.125 | 11.963 | 12.415 | 11.618 | 10.448 | 8.769 | 7.499 | 5.682 | 4.558 | 3.365 | 2.929 | 2.528 | no |
//! | S-175 st 24 x 87.5 | 235.465 | 68.183 | 25.536 | 32.481 | 25.653 | 28.132 | 24.591 | 24.419 | 25.750 | 24.605 | 19.687 | no |
//!
//! Findings. Boxes with a bilge radius r/T ≥ 0.1 reach 0.06–0.13 % by
//! N = 6–8. Wigley sections converge slowly (0.12–0.28 % at N = 10,
//! 0.10–0.22 % at 12): the parabola meets the centreplane at a finite
//! angle, a corner at the keel of the whole section, which a mapping of
//! finitely many terms rounds off (every mapped contour crosses the
//! centreplane at right angles unless dZ/dζ vanishes there); the V section
//! and the fine S-175 stations fore and aft behave alike. The S-175
//! midbody (stations 9–15) is within 0.3 % at N = 5–6 and levels out at
//! 0.14–0.2 %, where the smooth curve cannot follow the polyline's kinks
//! at the sparse offsets. The bulbous bow (stations 21–24: 1.5–20 % at
//! N = 12), the skeg (st 4: 0.96 %), the knuckled flare (0.59 %) and
//! tumblehome (1.25 %) are not represented at any N ≤ 12, nor are the
//! fine forward stations 19 and 20 (0.38 %, 0.51 %). For the bulb section
//! the fits with N ≥ 5 are not admissible (loops).
//!
//! **Default tolerance** [`CONFORMAL_FIT_TOLERANCE`] = 0.003 (0.3 % of B,
//! 0.076 m on the S-175's 25.4 m). In the Lewis-form study of
//! [`crate::lewis_fit`] every shape within 0.61 % of B met the bound of
//! 5 % in C and Ā against close-fit, and the first failure was at 0.84 %;
//! 0.3 % keeps a factor of two below the largest deviation that passed
//! (so the mapped-multipole answer is at least as close to close-fit as
//! that of the Lewis rule, [`crate::lewis_fit::LEWIS_FIT_TOLERANCE`] =
//! 0.7 %), and it is the smallest round value at which every Wigley
//! section of the study and the S-175 stations without a bulb, skeg or
//! fine V-shaped forebody are accepted at N ≤ 11 (N ≤ 10 for the Wigley
//! sections). 0.2 % would reject the Wigley sections of B/T ≥ 1 at N ≤ 10
//! and half the S-175 stations, sending them to close-fit with no gain in
//! accuracy that the Lewis study could resolve. The rejected shapes above
//! exceed it by 25 % (st 19) to two orders of magnitude (bulbs). Caveat:
//! the hydrodynamic bound behind it was measured for Lewis forms, not for
//! N-term forms; a study of the mapped multipoles against close-fit should
//! confirm it once that solver exists.
//!
//! **Cost** (criterion, `benches/solvers.rs`, `conformal_fit/*`, on the
//! 2-core machine where `lewis_fit/*` takes 25–50 µs): 8.2 ms for the
//! 21-point Wigley section of B/T 1.5 (N = 2 … 10 tried), 1.9 ms for the
//! S-175 midship station (N = 2 … 5), i.e. ~0.4–0.8 ms per N tried. It is
//! computed once per station, not per frequency; a station that no N
//! meets costs all 11 N (~10 ms).

use std::f64::consts::FRAC_PI_2;

use crate::multipole::dot4;
use crate::{LewisForm, SectionError};

/// Largest number of mapping coefficients a_1 … a_{2N−1} a form may have.
pub const MAX_COEFFICIENTS: usize = 16;

/// An N-parameter conformal section, dimensionless (scale factor M = 1).
#[derive(Debug, Clone, PartialEq)]
pub struct ConformalForm {
    /// The mapping coefficients [a_1, a_3, …, a_{2N−1}], dimensionless,
    /// 1 ≤ N ≤ [`MAX_COEFFICIENTS`].
    pub coefficients: Vec<f64>,
}

impl ConformalForm {
    /// The two-coefficient form of a Lewis section (a1, a3).
    pub fn from_lewis(form: &LewisForm) -> Self {
        Self {
            coefficients: vec![form.a1, form.a3],
        }
    }

    /// Half beam at the waterline in mapping units, b = 1 + Σ a_{2n−1}.
    pub fn half_beam(&self) -> f64 {
        1.0 + self.coefficients.iter().sum::<f64>()
    }

    /// Draught in mapping units, d = 1 − a1 + a3 − a5 + …
    pub fn draught(&self) -> f64 {
        1.0 + self
            .coefficients
            .iter()
            .enumerate()
            .map(|(i, a)| if i % 2 == 0 { -a } else { *a })
            .sum::<f64>()
    }

    /// Scale factor M = (B/2)/b in metres for a waterline beam `beam_m`.
    pub fn scale_factor(&self, beam_m: f64) -> f64 {
        0.5 * beam_m / self.half_beam()
    }

    /// The contour point (x, y) (y down) and its derivative
    /// (dx/dψ, dy/dψ) at the mapping angle ψ, mapping units.
    pub fn point_and_tangent(&self, psi: f64) -> ((f64, f64), (f64, f64)) {
        let (s, c) = psi.sin_cos();
        let (mut x, mut y, mut dx, mut dy) = (c, s, -s, c);
        for (n, a) in self.coefficients.iter().enumerate() {
            let m = (2 * n + 1) as f64;
            let (sm, cm) = (m * psi).sin_cos();
            x += a * cm;
            y -= a * sm;
            dx -= m * a * sm;
            dy -= m * a * cm;
        }
        ((x, y), (dx, dy))
    }

    /// Checks the form: 1 ≤ N ≤ [`MAX_COEFFICIENTS`] finite coefficients,
    /// b > 0 and d > 0.
    pub fn validate(&self) -> Result<(), SectionError> {
        let n = self.coefficients.len();
        if n == 0 || n > MAX_COEFFICIENTS {
            return Err(SectionError::OutOfRange {
                what: "number of conformal mapping coefficients",
                value: n as f64,
                min: 1.0,
                max: MAX_COEFFICIENTS as f64,
            });
        }
        for &a in &self.coefficients {
            if !a.is_finite() {
                return Err(SectionError::NotFinite {
                    what: "conformal mapping coefficient",
                    value: a,
                });
            }
        }
        if !(self.half_beam() > 0.0 && self.draught() > 0.0) {
            return Err(SectionError::InvalidContour {
                reason: format!(
                    "conformal mapping with half beam {} and draught {} (mapping units): both must be > 0",
                    self.half_beam(),
                    self.draught()
                ),
            });
        }
        Ok(())
    }
}

impl ConformalForm {
    /// `n` ≥ 2 points (y, z) in metres of the mapped contour for the
    /// waterline beam `beam_m` (m, > 0), in project axes (y half-breadth,
    /// z up), from the waterline (ψ = 0: y = B/2, z = 0) to the keel
    /// (ψ = π/2: y = 0, z = −T), equally spaced in the mapping angle ψ:
    /// y = M x(ψ), z = −M y(ψ) with M = (B/2)/b (module docs). The end
    /// points are set exactly (x(π/2) = 0, y(0) = 0 hold only to round-off
    /// in the trigonometric sums). (Unlike [`LewisForm::contour`], whose θ
    /// runs from the keel, ψ runs from the waterline; both lists start at
    /// the waterline.)
    pub fn contour(&self, beam_m: f64, n: usize) -> Vec<(f64, f64)> {
        let m = self.scale_factor(beam_m);
        let n = n.max(2);
        let mut out: Vec<(f64, f64)> = (0..n)
            .map(|i| {
                let psi = FRAC_PI_2 * i as f64 / (n - 1) as f64;
                let ((x, y), _) = self.point_and_tangent(psi);
                (m * x, -m * y)
            })
            .collect();
        out[0] = (0.5 * beam_m, 0.0);
        out[n - 1].0 = 0.0;
        out
    }

    /// Why this form is not an admissible ship section, or `None` if it is.
    ///
    /// The checks, in order (mapping units, M = 1):
    /// 1. [`ConformalForm::validate`]: 1 ≤ N ≤ [`MAX_COEFFICIENTS`] finite
    ///    coefficients, half beam b > 0, draught d > 0
    ///    ([`ConformalDefect::Invalid`]);
    /// 2. half-breadth x(ψ) ≥ 0 on [0, π/2] (no crossing of the
    ///    centreplane): x(ψ)/cos ψ = 1 + Σ a_{2n−1} cos((2n−1)ψ)/cos ψ (a
    ///    polynomial in sin²ψ of degree N − 1, limit
    ///    1 + Σ (−1)^{n+1} (2n−1) a_{2n−1} at ψ = π/2) must be ≥ −1e-12 at
    ///    [`DEFECT_SAMPLES_PER_COEFFICIENT`]·N + 1 equally spaced angles
    ///    ([`ConformalDefect::CrossesCentreplane`]);
    /// 3. depth y(ψ) ≥ 0 (nothing above the waterline): likewise
    ///    y(ψ)/sin ψ, limit 1 − Σ (2n−1) a_{2n−1} at ψ = 0
    ///    ([`ConformalDefect::AboveWaterline`]);
    /// 4. conformal outside the unit circle: dZ/dζ = 1 − Σ (2n−1) a_{2n−1}
    ///    ζ^{−2n} has no zero for |ζ| ≥ 1. With w = ζ² its zeros are those
    ///    of the monic polynomial Q(w) = w^N − Σ_{n=1}^{N} (2n−1) a_{2n−1}
    ///    w^{N−n}, found as the eigenvalues of its companion matrix (real
    ///    Schur form, nalgebra); every root must satisfy
    ///    |w| < 1 − [`CUSP_MARGIN`] ([`ConformalDefect::CriticalPoint`]: a
    ///    root on |w| = 1 is a cusp of the contour, outside it a loop; the
    ///    Lewis check [`crate::lewis::geometry_defect`] accepts the cusp
    ///    itself as the limit, this one does not);
    /// 5. the half contour sampled at 1 + [`DEFECT_SAMPLES_PER_COEFFICIENT`]·N
    ///    angles is a simple polyline by the contour rules of
    ///    [`crate::closefit`] ([`ConformalDefect::SelfIntersecting`]): a
    ///    non-vanishing dZ/dζ makes the mapping locally, not globally,
    ///    one-to-one; with x ≥ 0 and y ≥ 0 the whole symmetric contour is
    ///    simple iff this half is (up to loops finer than the sampling).
    ///
    /// For N = 2 checks 2–4 are those of [`crate::lewis::geometry_defect`]
    /// (compared over a grid of (a1, a3) in `tests/conformal_fit.rs`).
    pub fn defect(&self) -> Option<ConformalDefect> {
        if let Err(e) = self.validate() {
            return Some(ConformalDefect::Invalid(e));
        }
        let a = &self.coefficients;
        let n = a.len();
        let samples = DEFECT_SAMPLES_PER_COEFFICIENT * n;
        const EPS: f64 = 1e-12;
        // (x, y) at the sample angles, by the angle-addition recurrence
        let mut c = Vec::with_capacity(n + 1);
        c.push(1.0);
        c.extend_from_slice(a);
        let xy: Vec<(f64, f64)> = (0..=samples)
            .map(|i| {
                let psi = FRAC_PI_2 * i as f64 / samples as f64;
                let z = eval_z(&c, psi);
                (z[0], z[1])
            })
            .collect();
        // 2. x(ψ)/cos ψ ≥ 0
        let lim_keel = 1.0
            + a.iter()
                .enumerate()
                .map(|(k, ak)| {
                    let m = (2 * k + 1) as f64;
                    if k % 2 == 0 { m * ak } else { -m * ak }
                })
                .sum::<f64>();
        for (i, p) in xy.iter().enumerate() {
            let psi = FRAC_PI_2 * i as f64 / samples as f64;
            let v = if i == samples {
                lim_keel
            } else {
                p.0 / psi.cos()
            };
            if v.is_nan() || v < -EPS {
                return Some(ConformalDefect::CrossesCentreplane { psi });
            }
        }
        // 3. y(ψ)/sin ψ ≥ 0
        let lim_wl = 1.0
            - a.iter()
                .enumerate()
                .map(|(k, ak)| (2 * k + 1) as f64 * ak)
                .sum::<f64>();
        for (i, p) in xy.iter().enumerate() {
            let psi = FRAC_PI_2 * i as f64 / samples as f64;
            let v = if i == 0 { lim_wl } else { p.1 / psi.sin() };
            if v.is_nan() || v < -EPS {
                return Some(ConformalDefect::AboveWaterline { psi });
            }
        }
        // 4. roots of Q(w): companion matrix, first row holds the coefficients
        let mut comp = nalgebra::DMatrix::<f64>::zeros(n, n);
        for (k, ak) in a.iter().enumerate() {
            comp[(0, k)] = (2 * k + 1) as f64 * ak;
        }
        for r in 1..n {
            comp[(r, r - 1)] = 1.0;
        }
        let largest = match nalgebra::linalg::Schur::try_new(comp, 1e-15, 10_000) {
            Some(s) => s
                .complex_eigenvalues()
                .iter()
                .map(|w| w.norm())
                .fold(0.0_f64, f64::max),
            None => f64::INFINITY,
        };
        if largest.is_nan() || largest >= 1.0 - CUSP_MARGIN {
            return Some(ConformalDefect::CriticalPoint {
                modulus: largest.sqrt(),
            });
        }
        // 5. simple half contour: a contour whose half-breadth never grows
        // and whose depth never shrinks from the waterline to the keel (most
        // ship sections) is a monotone staircase and cannot cross itself;
        // any other is checked segment against segment
        let monotone = xy.windows(2).all(|w| w[1].0 <= w[0].0 && w[1].1 >= w[0].1);
        if !monotone
            && crate::closefit::validate_contour(&self.contour(2.0 * self.half_beam(), samples + 1))
                .is_err()
        {
            return Some(ConformalDefect::SelfIntersecting);
        }
        None
    }
}

/// Smallest admissible distance of the critical points of the mapping from
/// the unit circle, in w = ζ² (see [`ConformalForm::defect`]): a root with
/// |w| ≥ 1 − 1e-6 is taken as a cusp. At |w| = 1 − ε the contour's
/// curvature radius near the critical direction is O(ε) of the half beam,
/// and series in ζ^{−n} on the contour converge like (1 − ε)^{n/2}.
pub const CUSP_MARGIN: f64 = 1e-6;

/// Sample angles per coefficient of the sampled checks of
/// [`ConformalForm::defect`] (the highest harmonic of an N-term form is
/// 2N − 1, so 64·N angles on [0, π/2] are ≥ 16 per half period of it).
pub const DEFECT_SAMPLES_PER_COEFFICIENT: usize = 64;

/// Why a [`ConformalForm`] is not an admissible section (see
/// [`ConformalForm::defect`]).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ConformalDefect {
    /// The form fails [`ConformalForm::validate`] (coefficient count,
    /// non-finite coefficient, b ≤ 0 or d ≤ 0).
    Invalid(SectionError),
    /// The half-breadth x(ψ) is negative at the mapping angle `psi` (rad):
    /// the contour crosses the centreplane.
    CrossesCentreplane { psi: f64 },
    /// The depth y(ψ) is negative at `psi` (rad): the contour rises above
    /// the still waterline.
    AboveWaterline { psi: f64 },
    /// dZ/dζ vanishes at a critical point with |ζ| = `modulus` ≥
    /// √(1 − [`CUSP_MARGIN`]): a cusp (|ζ| ≈ 1) or a loop (|ζ| > 1).
    CriticalPoint { modulus: f64 },
    /// The sampled half contour crosses or touches itself.
    SelfIntersecting,
}

impl std::fmt::Display for ConformalDefect {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        use crate::error::num;
        match self {
            Self::Invalid(e) => write!(f, "{e}"),
            Self::CrossesCentreplane { psi } => write!(
                f,
                "the mapped contour crosses the centreplane (half-breadth < 0) at mapping angle psi = {} rad",
                num(*psi)
            ),
            Self::AboveWaterline { psi } => write!(
                f,
                "the mapped contour rises above the waterline at mapping angle psi = {} rad",
                num(*psi)
            ),
            Self::CriticalPoint { modulus } => write!(
                f,
                "the mapping is not conformal outside the unit circle: dZ/dzeta = 0 at |zeta| = {} (admissible only < {}): a cusp or a loop",
                num(*modulus),
                num((1.0 - CUSP_MARGIN).sqrt())
            ),
            Self::SelfIntersecting => write!(f, "the mapped half contour crosses itself"),
        }
    }
}

// ---------------------------------------------------------------------------
// Close-fit conformal mapping of a contour
// ---------------------------------------------------------------------------

type Point = (f64, f64);

/// Default largest relative Hausdorff deviation d_H/B of the mapped
/// contour from the offsets at which [`fit`] accepts a mapping (see the
/// module docs for the study behind the value).
pub const CONFORMAL_FIT_TOLERANCE: f64 = 0.003;

/// Default largest number of mapping coefficients tried by [`fit`].
pub const DEFAULT_MAX_FIT_COEFFICIENTS: usize = 12;

/// Smallest number of coefficients [`fit`] tries (the two of a Lewis form;
/// N = 1, the ellipse, has no free parameter once B and T are imposed).
pub const MIN_FIT_COEFFICIENTS: usize = 2;

/// Number of points sampled uniformly in arc length along the offsets
/// polyline, in addition to its vertices, for the least-squares fit.
pub const FIT_SAMPLES: usize = 64;

/// Largest number of iterations of the alternating fit for one N.
pub const MAX_FIT_ITERATIONS: usize = 40;

/// The fit for one N has converged when an accepted iteration lowers the
/// weighted sum of squared distances F by less than this fraction of F (or
/// F is below (1e-13 B)² per unit weight).
pub const FIT_CONVERGENCE: f64 = 1e-7;

/// Largest distance of a chord of the sampled mapped curve from the curve
/// (at its mid-angle) in the deviation, relative to the beam: 2e-6, so that
/// d_H/B is accurate to ~1e-5 (it bounds the error of the deviation
/// together with the 1e-6 of the branch and bound).
const CURVE_SAMPLING: f64 = 2e-6;

/// The chord accuracy of the first, coarse deviation of each N (that of
/// [`crate::lewis_fit`]: d_H/B to ~1e-4); the fine one ([`CURVE_SAMPLING`])
/// is computed for the N that decide and for the N returned.
const COARSE_SAMPLING: f64 = crate::lewis_fit::LEWIS_SAMPLING;

/// Smallest weight of the tangential rows in the least-squares step (the
/// damping μ of the module docs).
const MU_MIN: f64 = 1e-3;

/// Options of [`fit`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitOptions {
    /// Target relative deviation d_H/B, dimensionless, in
    /// [`crate::lewis_fit::TOLERANCE_RANGE`] (0 < tolerance ≤ 1); default
    /// [`CONFORMAL_FIT_TOLERANCE`].
    pub tolerance: f64,
    /// Largest number N of coefficients tried,
    /// [`MIN_FIT_COEFFICIENTS`] ≤ N ≤ [`MAX_COEFFICIENTS`]; default
    /// [`DEFAULT_MAX_FIT_COEFFICIENTS`].
    pub max_coefficients: usize,
}

impl Default for FitOptions {
    fn default() -> Self {
        Self {
            tolerance: CONFORMAL_FIT_TOLERANCE,
            max_coefficients: DEFAULT_MAX_FIT_COEFFICIENTS,
        }
    }
}

/// One N tried by [`fit`].
#[derive(Debug, Clone, PartialEq)]
pub struct ConformalTrial {
    /// Number of coefficients N.
    pub coefficients: usize,
    /// Hausdorff d_H/B of the fitted mapping (admissible or not), within
    /// 1e-4 (within 1e-5 for every admissible N that came within 8e-5 of
    /// the tolerance); for a `screened` N the
    /// largest distance of the fitted points from the curve instead.
    pub deviation_over_beam: f64,
    /// True when this N was screened out without the Hausdorff distance
    /// and the admissibility check: its fitted points alone are farther
    /// than [`SCREENING_FACTOR`] × the tolerance from the curve, a lower
    /// bound of d_H (the points lie on the offsets polyline).
    pub screened: bool,
    /// Why the fitted mapping is inadmissible, `None` if it is admissible.
    pub defect: Option<ConformalDefect>,
    /// Iterations of the alternating fit for this N.
    pub iterations: usize,
    /// Whether the fit met [`FIT_CONVERGENCE`] within
    /// [`MAX_FIT_ITERATIONS`].
    pub converged: bool,
}

/// Result of [`fit`]: the fitted mapping of the chosen N and how close it
/// is to the offsets.
#[derive(Debug, Clone, PartialEq)]
pub struct ConformalFit {
    /// The fitted form (admissible: [`ConformalForm::defect`] is `None`).
    pub form: ConformalForm,
    /// Scale factor M, m (the contour in metres is M·Z(e^{iψ})).
    pub scale_m: f64,
    /// Waterline beam B = 2 y₀ of the offsets, m (the form's, exactly up
    /// to round-off).
    pub beam_m: f64,
    /// Draught T = −z of the keel point, m (the form's, likewise).
    pub draught_m: f64,
    /// Submerged area of both sides of the offsets polyline, m².
    pub area_m2: f64,
    /// (A_map − A)/A with A_map = (π/2) M² (1 − Σ (2n−1) a_{2n−1}²) the
    /// area of the mapped form (not imposed by the fit), signed.
    pub area_mismatch: f64,
    /// Hausdorff distance d_H/B between the offsets polyline and the
    /// mapped curve, both directions, within
    /// [`crate::lewis_fit::DEVIATION_ACCURACY`].
    pub deviation_over_beam: f64,
    /// Half-breadth y of the point where d_H is attained, m.
    pub y_m: f64,
    /// Vertical coordinate z (up positive) of that point, m.
    pub z_m: f64,
    /// Iterations of the alternating fit for the chosen N.
    pub iterations: usize,
    /// The tolerance the fit was made against (d_H/B).
    pub tolerance: f64,
    /// Every N tried, in order (the chosen one included).
    pub trials: Vec<ConformalTrial>,
}

impl ConformalFit {
    /// Whether the mapping represents the contour: d_H/B ≤ the tolerance
    /// of the [`FitOptions`] used (the form is admissible by construction).
    pub fn accepted(&self) -> bool {
        self.deviation_over_beam <= self.tolerance
    }
}

/// The close-fit conformal mapping of a half contour: the admissible
/// N-parameter form (module docs) of the smallest N in
/// [`MIN_FIT_COEFFICIENTS`] ..= `options.max_coefficients` whose Hausdorff
/// deviation d_H/B from the offsets is within `options.tolerance`, else the
/// admissible one of smallest deviation (not [`ConformalFit::accepted`]).
/// The waterline half beam B/2 and the draught T are imposed exactly; the
/// area is not (it is reported). Method: module docs, after von Kerczek &
/// Tuck (1969), de Jong (1973) and Journée, SEAWAY report 1370 §3.
///
/// * `contour_m` — half-section points (y, z) in metres from the waterline
///   (first point y = B/2 > 0, z = 0) to the keel (last point z = −T < 0,
///   y ≥ 0; a flat bottom to the centreplane is added when y > 0), with
///   exactly the rules of [`crate::lewis_fit::lewis_fit`] and
///   [`crate::closefit::heave`] (one function checks all three).
/// * `options` — tolerance and largest N, see [`FitOptions`].
///
/// Errors: those of [`crate::lewis_fit::lewis_fit`] for the contour
/// ([`SectionError::InvalidContour`], [`SectionError::InvalidContourPoint`],
/// [`SectionError::OutOfRange`], [`SectionError::TooMany`]);
/// [`SectionError::NotFinite`] / [`SectionError::OutOfRange`] for the
/// options; [`SectionError::NoConvergence`] when no N gives an admissible
/// mapping (naming each N's defect).
pub fn fit(contour_m: &[(f64, f64)], options: &FitOptions) -> Result<ConformalFit, SectionError> {
    fit_impl(contour_m, options, None)
}

/// As [`fit`], starting from a form fitted to a similar contour (e.g. the
/// neighbouring station of a hull): the fit first tries N = the start's,
/// N + 2, … up to the largest, warm-started from its coefficients (scaled
/// to this contour's beam and draught); if none of those meets the
/// tolerance it runs [`fit`] from scratch. The returned fit is one [`fit`]
/// could have returned except that N may be larger than the smallest
/// that meets the tolerance. About 4× faster than [`fit`] along a hull.
pub fn fit_from(
    contour_m: &[(f64, f64)],
    options: &FitOptions,
    start: &ConformalForm,
) -> Result<ConformalFit, SectionError> {
    let n = start.coefficients.len();
    if (MIN_FIT_COEFFICIENTS..=options.max_coefficients).contains(&n)
        && start.validate().is_ok()
        && let Ok(f) = fit_impl(contour_m, options, Some(start))
        && f.accepted()
    {
        return Ok(f);
    }
    fit_impl(contour_m, options, None)
}

fn fit_impl(
    contour_m: &[(f64, f64)],
    options: &FitOptions,
    start: Option<&ConformalForm>,
) -> Result<ConformalFit, SectionError> {
    let tolerance = options.tolerance;
    let what = "conformal fit tolerance d_H/B";
    if !tolerance.is_finite() {
        return Err(SectionError::NotFinite {
            what,
            value: tolerance,
        });
    }
    let (tmin, tmax) = crate::lewis_fit::TOLERANCE_RANGE;
    if !(tmin..=tmax).contains(&tolerance) {
        return Err(SectionError::OutOfRange {
            what,
            value: tolerance,
            min: tmin,
            max: tmax,
        });
    }
    let max_n = options.max_coefficients;
    if !(MIN_FIT_COEFFICIENTS..=MAX_COEFFICIENTS).contains(&max_n) {
        return Err(SectionError::OutOfRange {
            what: "largest number of conformal mapping coefficients max_coefficients",
            value: max_n as f64,
            min: MIN_FIT_COEFFICIENTS as f64,
            max: MAX_COEFFICIENTS as f64,
        });
    }
    let offsets = crate::closefit::validate_contour(contour_m)?;
    let half_beam_m = offsets[0].0;
    let draught_m = -offsets[offsets.len() - 1].1;
    let beam_m = 2.0 * half_beam_m;
    let area_m2: f64 = offsets
        .windows(2)
        .map(|w| (w[0].0 + w[1].0) * (w[0].1 - w[1].1))
        .sum();
    let mut problem = Problem::new(&offsets, half_beam_m, draught_m);

    let mut trials = Vec::new();
    // screened N: (point distance, unknowns, iterations)
    let mut screened_out: Vec<(f64, Vec<f64>, usize)> = Vec::new();
    let mut best: Option<(f64, Candidate)> = None;
    let mut c = Vec::new();
    // N = 2, 4, 6, … (and max_n): a coefficient more often changes little
    // on its own (for a form symmetric about ψ = π/4 every other one is zero)
    let first = start.map_or(MIN_FIT_COEFFICIENTS, |s| s.coefficients.len());
    let sequence: Vec<usize> = (first..=max_n)
        .filter(|n| (n - first).is_multiple_of(FIT_STEP) || *n == max_n)
        .collect();
    if let Some(s) = start {
        // the start's shape at this contour's scale, with the waterline
        // and keel constraints of the least-squares step
        let m = half_beam_m / s.half_beam();
        c = std::iter::once(m)
            .chain(s.coefficients.iter().map(|a| m * a))
            .collect();
        c[0] = problem.alpha;
        c[1] = problem.beta;
        for k in 2..c.len() {
            let ck = c[k];
            c[k % 2] -= ck;
        }
    }
    for &n in &sequence {
        c.resize(n + 1, 0.0);
        let (iterations, converged) = problem.iterate(&mut c);
        let screen = problem.largest_distance(&c) / beam_m;
        if screen > SCREENING_FACTOR * tolerance && n < max_n {
            trials.push(ConformalTrial {
                coefficients: n,
                deviation_over_beam: screen,
                screened: true,
                defect: None,
                iterations,
                converged,
            });
            screened_out.push((screen, c.clone(), iterations));
            continue;
        }
        // coarse deviation first (chords within 4e-5 B: ±1e-4), the fine
        // one (±1e-5) only where it decides or is reported
        let mut cand = Candidate::new(&c, &offsets, beam_m, iterations, COARSE_SAMPLING);
        let defect = cand.form.defect();
        let admissible = defect.is_none();
        if admissible && (cand.relative - tolerance).abs() <= 2.0 * COARSE_SAMPLING {
            cand = Candidate::new(&c, &offsets, beam_m, iterations, CURVE_SAMPLING);
        }
        trials.push(ConformalTrial {
            coefficients: n,
            deviation_over_beam: cand.relative,
            screened: false,
            defect,
            iterations,
            converged,
        });
        if admissible {
            let met = cand.relative <= tolerance;
            if best.as_ref().is_none_or(|(d, _)| cand.relative < *d) {
                best = Some((cand.relative, cand));
            }
            if met {
                break;
            }
        }
    }
    if best.as_ref().is_none_or(|(d, _)| *d > tolerance) {
        // nothing met the tolerance: the screened N compete too (fully
        // evaluated, nearest first, while they can still beat the best)
        screened_out.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (screen, cs, iterations) in screened_out {
            if best.as_ref().is_some_and(|(d, _)| *d <= screen) {
                break;
            }
            let cand = Candidate::new(&cs, &offsets, beam_m, iterations, COARSE_SAMPLING);
            let Some(k) = trials.iter().position(|t| t.coefficients == cs.len() - 1) else {
                continue;
            };
            let defect = cand.form.defect();
            trials[k].deviation_over_beam = cand.relative;
            trials[k].screened = false;
            trials[k].defect = defect.clone();
            if defect.is_none() && best.as_ref().is_none_or(|(d, _)| cand.relative < *d) {
                best = Some((cand.relative, cand));
            }
        }
    }
    let best = best.map(|(d, cand)| {
        if cand.fine || (d - tolerance).abs() > 2.0 * COARSE_SAMPLING {
            (d, cand)
        } else {
            let fine = cand.refined(&offsets, beam_m);
            let n = cand.form.coefficients.len();
            if let Some(t) = trials.iter_mut().find(|t| t.coefficients == n) {
                t.deviation_over_beam = fine.relative;
            }
            (fine.relative, fine)
        }
    });
    let Some((_, cand)) = best else {
        let detail = trials
            .iter()
            .map(|t| {
                format!(
                    "N = {}: {}",
                    t.coefficients,
                    t.defect.as_ref().map_or(String::new(), |d| d.to_string())
                )
            })
            .collect::<Vec<_>>()
            .join("; ");
        return Err(SectionError::NoConvergence {
            what: "close-fit conformal mapping (no admissible mapping)",
            detail,
        });
    };
    let a = &cand.form.coefficients;
    let map_area = std::f64::consts::FRAC_PI_2
        * cand.scale_m
        * cand.scale_m
        * (1.0
            - a.iter()
                .enumerate()
                .map(|(k, ak)| (2 * k + 1) as f64 * ak * ak)
                .sum::<f64>());
    Ok(ConformalFit {
        scale_m: cand.scale_m,
        beam_m,
        draught_m,
        area_m2,
        area_mismatch: (map_area - area_m2) / area_m2,
        deviation_over_beam: cand.relative,
        y_m: cand.at.0,
        z_m: cand.at.1,
        iterations: cand.iterations,
        tolerance,
        trials,
        form: cand.form,
    })
}

/// A fitted mapping and its deviation.
struct Candidate {
    /// the unknowns c (metres)
    c: Vec<f64>,
    form: ConformalForm,
    scale_m: f64,
    relative: f64,
    at: Point,
    iterations: usize,
    /// whether the deviation is the fine one ([`CURVE_SAMPLING`])
    fine: bool,
}

impl Candidate {
    fn new(c: &[f64], offsets: &[Point], beam_m: f64, iterations: usize, sampling: f64) -> Self {
        let scale_m = c[0];
        let form = ConformalForm {
            coefficients: c[1..].iter().map(|ck| ck / scale_m).collect(),
        };
        let curve = mapped_polyline(c, sampling * beam_m);
        let h =
            crate::lewis_fit::hausdorff(offsets, &curve, crate::lewis_fit::BOUND_ACCURACY * beam_m);
        Self {
            c: c.to_vec(),
            form,
            scale_m,
            relative: h.distance_m / beam_m,
            at: h.at,
            iterations,
            fine: sampling <= CURVE_SAMPLING,
        }
    }

    /// The same mapping with the fine deviation.
    fn refined(&self, offsets: &[Point], beam_m: f64) -> Self {
        Self::new(&self.c, offsets, beam_m, self.iterations, CURVE_SAMPLING)
    }
}

/// Point, first and second derivative of the mapped curve in metres,
/// internal axes (x half-breadth, y down), for the unknowns c (c0 = M,
/// c_k = M a_{2k−1}) at ψ.
fn eval(c: &[f64], psi: f64) -> ([f64; 2], [f64; 2], [f64; 2]) {
    let (s1, c1) = psi.sin_cos();
    let (s2, c2) = (2.0 * s1 * c1, c1 * c1 - s1 * s1);
    let mut z = [c[0] * c1, c[0] * s1];
    let mut d = [-c[0] * s1, c[0] * c1];
    let mut dd = [-c[0] * c1, -c[0] * s1];
    let (mut sm, mut cm) = (s1, c1);
    for (k, ck) in c.iter().enumerate().skip(1) {
        let m = (2 * k - 1) as f64;
        z[0] += ck * cm;
        z[1] -= ck * sm;
        d[0] -= m * ck * sm;
        d[1] -= m * ck * cm;
        dd[0] -= m * m * ck * cm;
        dd[1] += m * m * ck * sm;
        (sm, cm) = (sm * c2 + cm * s2, cm * c2 - sm * s2);
    }
    (z, d, dd)
}

/// The point of [`eval`] alone (the same arithmetic, bit for bit), for the
/// distance evaluations that need no derivatives.
fn eval_z(c: &[f64], psi: f64) -> [f64; 2] {
    let (s1, c1) = psi.sin_cos();
    let (s2, c2) = (2.0 * s1 * c1, c1 * c1 - s1 * s1);
    let mut z = [c[0] * c1, c[0] * s1];
    let (mut sm, mut cm) = (s1, c1);
    for ck in c.iter().skip(1) {
        z[0] += ck * cm;
        z[1] -= ck * sm;
        (sm, cm) = (sm * c2 + cm * s2, cm * c2 - sm * s2);
    }
    z
}

/// The mapped curve (project axes, y and z up, metres) from the waterline
/// to the keel as a polyline whose chords are within `eps` m of the curve
/// at their mid-angles (bisection of 8N + 24 equal ψ intervals, at most 12
/// levels), end points exact.
fn mapped_polyline(c: &[f64], eps: f64) -> Vec<Point> {
    let n = c.len() - 1;
    let start = 8 * n + 24;
    let point = |psi: f64| {
        let z = eval_z(c, psi);
        (z[0], -z[1])
    };
    fn refine(
        point: &dyn Fn(f64) -> Point,
        (ta, pa): (f64, Point),
        (tb, pb): (f64, Point),
        depth: u32,
        eps2: f64,
        out: &mut Vec<Point>,
    ) {
        let tm = 0.5 * (ta + tb);
        let pm = point(tm);
        if depth < 12 && crate::lewis_fit::segment_nearest(pm, pa, pb).0 > eps2 {
            refine(point, (ta, pa), (tm, pm), depth + 1, eps2, out);
            refine(point, (tm, pm), (tb, pb), depth + 1, eps2, out);
        } else {
            out.push(pb);
        }
    }
    let mut out = Vec::with_capacity(2 * start);
    let b = c.iter().sum::<f64>();
    let mut prev = (0.0, (b, 0.0));
    out.push(prev.1);
    for k in 1..=start {
        let t = FRAC_PI_2 * k as f64 / start as f64;
        let p = point(t);
        refine(&point, prev, (t, p), 0, eps * eps, &mut out);
        prev = (t, p);
    }
    let last = out.len() - 1;
    out[last].0 = 0.0;
    out
}

/// Step of the numbers of coefficients tried by [`fit`]: N = 2, 4, 6, …
/// (and the largest).
pub const FIT_STEP: usize = 2;

/// An N whose fitted points are farther than this factor times the
/// tolerance from the mapped curve (largest |Z(ψᵢ) − Pᵢ|/B, a lower bound
/// of d_H/B up to the accuracy of the projection) is not checked further
/// ([`ConformalTrial::screened`]); the margin covers projections that have
/// not quite found the nearest point.
pub const SCREENING_FACTOR: f64 = 1.1;

/// The least-squares problem of [`fit`]: the densified contour points in
/// internal axes, their weights and mapping angles.
struct Problem {
    /// points (x half-breadth, y down), m; first the waterline point, last
    /// the keel point
    pts: Vec<[f64; 2]>,
    /// √(arc length share) of each point
    w: Vec<f64>,
    /// current mapping angle of each point
    psi: Vec<f64>,
    /// (b + T)/2 and (b − T)/2: c0 and c1 when every other c is 0
    alpha: f64,
    beta: f64,
    /// F below this counts as converged (m²)
    f_floor: f64,
}

impl Problem {
    fn new(offsets: &[Point], half_beam_m: f64, draught_m: f64) -> Self {
        let mut arc = vec![0.0];
        for w in offsets.windows(2) {
            let l = (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1);
            arc.push(arc[arc.len() - 1] + l);
        }
        let total = arc[arc.len() - 1];
        let h = total / FIT_SAMPLES as f64;
        // vertices plus uniform arc-length samples (skipping samples within
        // h/100 of a vertex) on the segments longer than h: a polyline that
        // is already as dense (e.g. a hull's solver polyline of ≥ 64
        // segments) is taken as it is
        let mut pts: Vec<(f64, [f64; 2])> = Vec::with_capacity(offsets.len() + FIT_SAMPLES);
        for (j, w) in offsets.windows(2).enumerate() {
            pts.push((arc[j], [w[0].0, -w[0].1]));
            if arc[j + 1] - arc[j] <= h {
                continue;
            }
            let k0 = (arc[j] / h).floor() as usize + 1;
            let mut k = k0;
            while (k as f64) * h < arc[j + 1] - 0.01 * h {
                let s = k as f64 * h;
                if s > arc[j] + 0.01 * h {
                    let t = (s - arc[j]) / (arc[j + 1] - arc[j]);
                    pts.push((
                        s,
                        [
                            w[0].0 + t * (w[1].0 - w[0].0),
                            -(w[0].1 + t * (w[1].1 - w[0].1)),
                        ],
                    ));
                }
                k += 1;
            }
        }
        let lastp = offsets[offsets.len() - 1];
        pts.push((total, [lastp.0, -lastp.1]));
        let n = pts.len();
        let w: Vec<f64> = (0..n)
            .map(|i| {
                let lo = pts[i.saturating_sub(1)].0;
                let hi = pts[(i + 1).min(n - 1)].0;
                (0.5 * (hi - lo) / total).sqrt()
            })
            .collect();
        let psi = pts.iter().map(|(s, _)| FRAC_PI_2 * s / total).collect();
        let wsum: f64 = w.iter().map(|x| x * x).sum();
        Self {
            pts: pts.into_iter().map(|(_, p)| p).collect(),
            w,
            psi,
            alpha: 0.5 * (half_beam_m + draught_m),
            beta: 0.5 * (half_beam_m - draught_m),
            f_floor: (1e-13 * half_beam_m).powi(2) * wsum,
        }
    }

    /// Largest distance |Z(ψᵢ) − Pᵢ| of the points from the curve at their
    /// mapping angles, m.
    fn largest_distance(&self, c: &[f64]) -> f64 {
        (0..self.pts.len())
            .map(|i| {
                let z = eval_z(c, self.psi[i]);
                (z[0] - self.pts[i][0]).hypot(z[1] - self.pts[i][1])
            })
            .fold(0.0, f64::max)
    }

    /// The constrained least-squares step: new c (length of `c`) for the
    /// current angles, rows per point along the current curve's normal
    /// (weight 1) and tangent (weight μ) at ψ_i.
    fn solve(&self, c: &[f64], psi: &[f64], mu: f64) -> Option<Vec<f64>> {
        let nk = c.len();
        let free = nk - 2;
        let inner = self.pts.len() - 2;
        let mut c_new = vec![0.0; nk];
        c_new[0] = self.alpha;
        c_new[1] = self.beta;
        if free > 0 {
            let mut a = nalgebra::DMatrix::<f64>::zeros(2 * inner, free);
            let mut rhs = nalgebra::DVector::<f64>::zeros(2 * inner);
            let mut gx = vec![0.0; nk];
            let mut gy = vec![0.0; nk];
            for (i, &t) in psi.iter().enumerate().take(inner + 1).skip(1) {
                basis(t, &mut gx, &mut gy);
                let d = tangent_from_basis(c, &gx, &gy);
                let len = d[0].hypot(d[1]);
                let (tx, ty) = if len > 1e-12 * self.alpha.abs().max(1e-300) {
                    (d[0] / len, d[1] / len)
                } else {
                    (1.0, 0.0)
                };
                let dirs = [((-ty, tx), self.w[i]), ((tx, ty), mu * self.w[i])];
                for (r, ((ex, ey), wt)) in dirs.into_iter().enumerate() {
                    let row = 2 * (i - 1) + r;
                    let g = |k: usize| ex * gx[k] + ey * gy[k];
                    let target = ex * self.pts[i][0] + ey * self.pts[i][1]
                        - self.alpha * g(0)
                        - self.beta * g(1);
                    rhs[row] = wt * target;
                    for k in 2..nk {
                        a[(row, k - 2)] = wt * (g(k) - g(k % 2));
                    }
                }
            }
            // normal equations by Cholesky (N − 1 ≤ 15 well-scaled
            // columns); SVD only if they are numerically singular
            let ata = gram(&a);
            let atb = nalgebra::DVector::from_iterator(
                free,
                (0..free).map(|p| dot4(a.column(p).as_slice(), rhs.as_slice())),
            );
            let x = match nalgebra::linalg::Cholesky::new(ata) {
                Some(ch) if ch.l_dirty().diagonal().iter().all(|d| *d > 1e-8) => ch.solve(&atb),
                _ => a.svd(true, true).solve(&rhs, 1e-13).ok()?,
            };
            for k in 2..nk {
                c_new[k] = x[k - 2];
                c_new[k % 2] -= x[k - 2];
            }
        }
        c_new.iter().all(|v| v.is_finite()).then_some(c_new)
    }

    /// Each inner point's angle moved to the nearest point of the curve `c`
    /// (Newton on |Z(ψ) − P|²/2 from the current angle, steps ≤ 0.1 rad,
    /// kept in [ψ_{i−1}, π/2] so that ψ stays monotone; the old angle is
    /// kept when Newton does not improve on it).
    /// Also returns, per point, |Z(ψᵢ) − Pᵢ|² at the returned angle (0 at
    /// the two end points, which the objective F leaves out).
    fn project_with_distances(&self, c: &[f64], psi: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let n = self.pts.len();
        let mut d2_out = vec![0.0; n];
        let mut out = psi.to_vec();
        out[0] = 0.0;
        out[n - 1] = FRAC_PI_2;
        let dist2 = |t: f64, p: &[f64; 2]| {
            let z = eval_z(c, t);
            (z[0] - p[0]).powi(2) + (z[1] - p[1]).powi(2)
        };
        for i in 1..n - 1 {
            let p = &self.pts[i];
            let lo = out[i - 1];
            let start = psi[i].clamp(lo, FRAC_PI_2);
            let mut t = start;
            // |Z − P|² at the start, from the first Newton step's point
            let mut d2_start = None;
            for _ in 0..NEWTON_STEPS {
                let (z, d, dd) = eval(c, t);
                let (ex, ey) = (z[0] - p[0], z[1] - p[1]);
                if d2_start.is_none() {
                    d2_start = Some(ex.powi(2) + ey.powi(2));
                }
                let g = ex * d[0] + ey * d[1];
                let h = d[0] * d[0] + d[1] * d[1] + ex * dd[0] + ey * dd[1];
                let step = if h > 0.0 { -g / h } else { -0.01 * g.signum() };
                let step = step.clamp(-0.1, 0.1);
                let next = (t + step).clamp(lo, FRAC_PI_2);
                let moved = (next - t).abs();
                t = next;
                if moved < 1e-11 {
                    break;
                }
            }
            let d2_start = d2_start.unwrap_or_else(|| dist2(start, p));
            let d2_end = dist2(t, p);
            (out[i], d2_out[i]) = if d2_end <= d2_start {
                (t, d2_end)
            } else {
                (start, d2_start)
            };
        }
        (out, d2_out)
    }

    /// The objective F: the weighted sum of squared distances of the inner
    /// points from the curve at their mapping angles, from the distances of
    /// [`Self::project_with_distances`].
    fn objective_from(&self, d2: &[f64]) -> f64 {
        (1..self.pts.len() - 1)
            .map(|i| self.w[i] * self.w[i] * d2[i])
            .sum()
    }

    /// Alternating fit for the length of `c` (N + 1 unknowns), from the
    /// current angles (and, when c is all zero, a first step at them);
    /// returns (iterations, converged) and leaves the result in `c` and the
    /// angles in `self.psi`.
    fn iterate(&mut self, c: &mut Vec<f64>) -> (usize, bool) {
        let mut psi = self.psi.clone();
        let fresh = c.iter().all(|v| *v == 0.0);
        let mut cur = if fresh {
            // first step at the initial angles: all rows at full weight
            match self.solve(&vec![0.0; c.len()], &psi, 1.0) {
                Some(v) => v,
                None => return (0, false),
            }
        } else {
            c.clone()
        };
        let (p, d2) = self.project_with_distances(&cur, &psi);
        psi = p;
        let mut f = self.objective_from(&d2);
        let mut mu = 0.1;
        let mut converged = false;
        let mut rejected = false;
        let mut full_only = false;
        let mut it = 0;
        while it < MAX_FIT_ITERATIONS {
            it += 1;
            if f <= self.f_floor {
                converged = true;
                break;
            }
            let Some(next) = self.solve(&cur, &psi, mu) else {
                break;
            };
            let (psi_next, d2) = self.project_with_distances(&next, &psi);
            let f_next = self.objective_from(&d2);
            if f_next <= f {
                let decrease = f - f_next;
                cur = next;
                psi = psi_next;
                f = f_next;
                // once a full-weight step succeeds after a rejected tangent
                // step, the rest of this N keeps the full weight (the
                // tangent steps fail here; alternating between them would
                // waste every other iteration)
                full_only |= mu >= 1.0 && rejected;
                if !full_only {
                    mu = (0.25 * mu).max(MU_MIN);
                }
                rejected = false;
                if decrease <= FIT_CONVERGENCE * f {
                    converged = true;
                    break;
                }
            } else if mu >= 1.0 {
                // the full-weight step cannot increase F: F is at its
                // minimum to round-off
                converged = true;
                break;
            } else {
                mu = (4.0 * mu).min(1.0);
                rejected = true;
            }
        }
        *c = cur;
        self.psi = psi;
        (it, converged)
    }
}

/// AᵀA of a (column-major) matrix by column dot products
/// ([`crate::multipole::dot4`]),
/// symmetric by construction.
fn gram(a: &nalgebra::DMatrix<f64>) -> nalgebra::DMatrix<f64> {
    let n = a.ncols();
    let mut g = nalgebra::DMatrix::<f64>::zeros(n, n);
    for p in 0..n {
        for q in p..n {
            let v = dot4(a.column(p).as_slice(), a.column(q).as_slice());
            g[(p, q)] = v;
            g[(q, p)] = v;
        }
    }
    g
}

/// The basis of the mapped point: x = Σ c_k gx[k], y = Σ c_k gy[k] at ψ
/// (gx = [cos ψ, cos ψ, cos 3ψ, …], gy = [sin ψ, −sin ψ, −sin 3ψ, …]).
fn basis(psi: f64, gx: &mut [f64], gy: &mut [f64]) {
    let (s1, c1) = psi.sin_cos();
    let (s2, c2) = (2.0 * s1 * c1, c1 * c1 - s1 * s1);
    gx[0] = c1;
    gy[0] = s1;
    let (mut sm, mut cm) = (s1, c1);
    for k in 1..gx.len() {
        gx[k] = cm;
        gy[k] = -sm;
        (sm, cm) = (sm * c2 + cm * s2, cm * c2 - sm * s2);
    }
}

/// dZ/dψ of [`eval`] from the basis values of [`basis`] at the same ψ
/// (cos and sin of the odd multiples), the same arithmetic bit for bit
/// (cos((2k−1)ψ) = gx[k], sin((2k−1)ψ) = −gy[k]) without a second
/// evaluation of the trigonometric functions.
fn tangent_from_basis(c: &[f64], gx: &[f64], gy: &[f64]) -> [f64; 2] {
    let (s1, c1) = (gy[0], gx[0]);
    let mut d = [-c[0] * s1, c[0] * c1];
    for (k, ck) in c.iter().enumerate().skip(1) {
        let m = (2 * k - 1) as f64;
        let (sm, cm) = (-gy[k], gx[k]);
        d[0] -= m * ck * sm;
        d[1] -= m * ck * cm;
    }
    d
}

/// Newton steps per point of the angle projection in each iteration (the
/// angles start from the previous iteration's, so a few steps suffice;
/// the next iteration continues from where they stopped).
const NEWTON_STEPS: usize = 3;
