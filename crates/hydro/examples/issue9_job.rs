//! The job of issue 9 (Wigley III, 41 stations, 7 headings 0–180°, 20 wave
//! lengths λ/L 0.4–3, Fn 0, 0.2, 0.3) with the default section rule: wall
//! time of repeated runs, the section methods used and the largest
//! difference of the default (adaptive) sweep from the exact one. Timing
//! for orientation only; the measurement is the criterion bench
//! `coupled/issue 9 job`.
//!
//! `cargo run --release -p hydro --example issue9_job [hull-file]`
//! (`SEAKEEP_JOB_DEFAULT_ONLY=1`: without the exact sweep, e.g. for
//! `perf stat`; `SEAKEEP_JOB_REPEAT=1`: one solve, e.g. for
//! `valgrind --tool=callgrind`; `SEAKEEP_JOB_TOLERANCE=…`: the adaptive
//! sampling tolerance; `SEAKEEP_JOB_DUMP=file`: the default sweep's complex
//! heave and pitch of every row written to `file`, full precision, to
//! compare two builds; `SEAKEEP_JOB_WHOLE=1`: only the whole job — hull,
//! model and solve — on one thread, best of 20).

use std::time::Instant;

use hydro::coupled::{
    CoupledConditions, CoupledOptions, DirectSections, SectionSampling, StripModel, solve,
};
use hydro::{Hull, WigleyVariant};

fn main() {
    let hull = match std::env::args().nth(1) {
        Some(path) => {
            let text = std::fs::read_to_string(&path).expect("hull file");
            Hull::from_toml_str(&text).expect("hull")
        }
        None => Hull::wigley(WigleyVariant::III, 41).expect("Wigley III"),
    };
    let t0 = Instant::now();
    let model = StripModel::from_hull(&hull).expect("strip model");
    let build = t0.elapsed();
    let (g, l) = (model.g_m_s2, model.length_m);
    let cond = CoupledConditions {
        omegas_rad_s: (0..20)
            .map(|i| {
                let r = 0.4 + 2.6 * i as f64 / 19.0;
                (g * 2.0 * std::f64::consts::PI / (r * l)).sqrt()
            })
            .collect(),
        headings_deg: (0..7).map(|i| 30.0 * i as f64).collect(),
        speeds_m_s: [0.0, 0.2, 0.3].iter().map(|f| f * (g * l).sqrt()).collect(),
    };
    let provider = DirectSections::auto();
    let mut options = CoupledOptions::default();
    if let Some(t) = std::env::var("SEAKEEP_JOB_TOLERANCE")
        .ok()
        .and_then(|t| t.parse().ok())
    {
        options.sampling = SectionSampling::Adaptive { tolerance: t };
    }
    if std::env::var_os("SEAKEEP_JOB_WHOLE").is_some() {
        // the whole job (built-in hull, model, solve) on one thread, best
        // of the repeats: the figure of issue 9's "< 40 ms CPU on one core"
        let one = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .expect("one-thread pool");
        let mut best_whole = f64::INFINITY;
        for _ in 0..20 {
            let t = Instant::now();
            one.install(|| {
                let h = Hull::wigley(WigleyVariant::III, 41).expect("hull");
                let m = StripModel::from_hull(&h).expect("model");
                solve(&m, &provider, &cond, &CoupledOptions::default()).expect("sweep")
            });
            best_whole = best_whole.min(t.elapsed().as_secs_f64());
        }
        println!(
            "whole job (hull + model + solve, one thread, best of 20): {:.2} ms",
            1e3 * best_whole
        );
        return;
    }
    let mut best = f64::INFINITY;
    let mut result = None;
    let repeat: usize = std::env::var("SEAKEEP_JOB_REPEAT")
        .ok()
        .and_then(|t| t.parse().ok())
        .unwrap_or(5);
    for _ in 0..repeat {
        let t = Instant::now();
        let r = solve(&model, &provider, &cond, &options).expect("sweep");
        best = best.min(t.elapsed().as_secs_f64());
        result = Some(r);
    }
    let r = result.expect("ran");
    println!("model build: {:.2} ms", 1e3 * build.as_secs_f64());
    println!(
        "solve (default, best of 5): {:.2} ms; {} section frequencies solved",
        1e3 * best,
        r.section_frequencies_solved
    );
    if let Some(path) = std::env::var_os("SEAKEEP_JOB_DUMP") {
        let text: String = r
            .rows
            .iter()
            .map(|row| {
                format!(
                    "{:e} {:e} {:e} {:e}\n",
                    row.heave_complex.re,
                    row.heave_complex.im,
                    row.pitch_complex.re,
                    row.pitch_complex.im
                )
            })
            .collect();
        std::fs::write(path, text).expect("dump file");
    }
    for m in &r.station_methods {
        println!("  {}", m.label());
    }
    if std::env::var_os("SEAKEEP_JOB_DEFAULT_ONLY").is_some() {
        return;
    }
    let exact = CoupledOptions {
        sampling: SectionSampling::EveryFrequency,
        ..CoupledOptions::default()
    };
    let t = Instant::now();
    let e = solve(&model, &provider, &cond, &exact).expect("exact sweep");
    println!(
        "solve (exact sections): {:.2} ms",
        1e3 * t.elapsed().as_secs_f64()
    );
    let mut worst: f64 = 0.0;
    let mut at = String::new();
    for (a, b) in r.rows.iter().zip(&e.rows) {
        let d = (a.heave_complex - b.heave_complex)
            .norm()
            .max((a.pitch_over_wave_slope - b.pitch_over_wave_slope).abs());
        if d > worst {
            worst = d;
            at = format!(
                "Fn {:.2}, heading {} deg, lambda/L {:.3}, |omega_e| {:.4} rad/s",
                a.froude_number,
                a.heading_deg,
                a.wavelength_over_length,
                a.omega_e_rad_s.abs()
            );
        }
    }
    println!("largest difference at {at}");
    println!(
        "rows {} / {}; largest |difference| adaptive vs exact: {worst:.2e}",
        r.rows.len(),
        e.rows.len()
    );
}
