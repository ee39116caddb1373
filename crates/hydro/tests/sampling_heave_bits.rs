//! The heave side's section sampling (`SectionSampling::Adaptive`, the
//! default, and `Interpolated`) gives bit-for-bit the results it gave
//! before its grid code was generalised to serve the lateral sections too
//! (`hydro::lateral::LateralModel::prepare`): a hash of every heave and
//! pitch transfer function and exciting force of two sweeps, recorded with
//! the code of commit 7849b4c.
//!
//! Re-recorded on branch speed9 (issue 9 point 8) after deliberate
//! numerical changes: the longitudinal Froude–Krylov kernels K1, K15 by
//! exact segment integrals instead of 3-point Gauss (~1e-13 relative),
//! sin μ reduced to [−90°, 90°] (sin 180° = 0 exactly), mirror-twin
//! stations sharing their kernels, and the heave side's adaptive grid with
//! local quintics (fewer grid frequencies; K_D from each grid potential on
//! its own points). The issue 9 job moved by at most 8.9e-16 from the first
//! three (rows of `SEAKEEP_JOB_DUMP`), and its largest difference from the
//! exact sweep went from 2.9e-5 to 7.6e-6 with the quintics.
//!
//! Re-recorded (issue 9 point 8, speed of the section solves and the model
//! build): the multipole least squares sums its Householder dot products
//! in four partial sums (vectorised; rounding-level changes), the conformal
//! fit's normal equations are formed by column dot products and it stops
//! at the documented F decrease of 1e-7 (was 1e-10), with the full-weight
//! step kept once the tangent steps fail. The issue 9 job moved by at most
//! 2.0e-6 (one Wigley station whose fit now converges instead of stopping
//! at 40 iterations); its difference from the exact sweep is unchanged
//! (7.6e-6). The vectorised dot products' remainder order was then made
//! the same for blocked and single columns (rounding-level).
//!
//! Re-recorded on branch rows20 (issue 9 point 8, cheaper rows) after two
//! rounding-level changes: J0, J1 of the longitudinal kernels on short
//! segments (|β| < 0.05, sin μ ≠ 0) in the midpoint form Ē tanh(x)/x
//! instead of the 9-term Taylor series, and the diffraction weights as
//! [n_z cos − n_y sin μ sin](e^{kz} dl) with the factor e^{kz} dl shared by
//! the headings (one rounding in another order). The issue 9 job's rows
//! (`SEAKEEP_JOB_DUMP`) moved by at most 6.8e-16 absolute, 2.7e-16 of the
//! largest heave or pitch of the sweep (2.6e-14 relative on a beam-seas
//! pitch 5e-4 of that largest one).
//!
//! Re-recorded when the conformal fit's normal equations took the
//! multipole's `dot4` instead of a near-copy that summed its remainder
//! apart: the issue 9 job moved by at most 3.5e-12.

use hydro::coupled::*;
use hydro::{Hull, WigleyVariant};

/// FNV-1a over the bits of the rows' complex results and the solve count.
fn digest(model: &StripModel, options: &CoupledOptions) -> u64 {
    let (g, l) = (model.g_m_s2, model.length_m);
    let cond = CoupledConditions {
        omegas_rad_s: (0..40)
            .map(|i| (g / l).sqrt() * (1.5 + 3.0 * i as f64 / 39.0))
            .collect(),
        headings_deg: (0..7).map(|h| 30.0 * h as f64).collect(),
        speeds_m_s: [0.0, 0.2, 0.3].map(|f| f * (g * l).sqrt()).to_vec(),
    };
    let r = solve(model, &DirectSections::auto(), &cond, options).unwrap();
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |x: f64| {
        for b in x.to_bits().to_le_bytes() {
            h ^= b as u64;
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
    };
    eat(r.section_frequencies_solved as f64);
    for row in &r.rows {
        for c in [
            row.heave_complex,
            row.pitch_complex,
            row.excitation.total[0],
            row.excitation.total[1],
        ] {
            eat(c.re);
            eat(c.im);
        }
    }
    h
}

#[test]
fn heave_sampling_results_are_unchanged_bit_for_bit() {
    let wigley = StripModel::from_hull(&Hull::wigley(WigleyVariant::III, 21).unwrap()).unwrap();
    let s175 = StripModel::from_hull(
        &Hull::from_toml_str(include_str!("../../../hulls/s175.toml")).unwrap(),
    )
    .unwrap();
    let adaptive = CoupledOptions::default();
    let interpolated = CoupledOptions {
        sampling: SectionSampling::Interpolated { points: 24 },
        ..Default::default()
    };
    let got = [
        digest(&wigley, &adaptive),
        digest(&wigley, &interpolated),
        digest(&s175, &adaptive),
        digest(&s175, &interpolated),
    ];
    println!("digests {got:#018x?}");
    assert_eq!(got, EXPECTED, "{got:#018x?}");
}

const EXPECTED: [u64; 4] = [
    0xd63de133ac754a1b,
    0x94a961a151e7f14c,
    0x9d324360265d72bd,
    0x03f29a7858fb1960,
];
