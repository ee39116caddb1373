//! One test per validation case: first the tolerance against the reference
//! (a case marked `expected` must PASS; an `expected-fail` case must not
//! turn into a FAIL of something expected), then an insta snapshot of the
//! full computed result, rounded to 6 significant digits (well below every
//! tolerance), named after the case.
//!
//! A case that is NOT-COMPUTABLE (its API does not exist yet) is snapshotted
//! as such, so the day it becomes computable the snapshot changes visibly.

use std::path::Path;

use validation::{Status, Verdict};

fn cases_dir() -> &'static Path {
    // tests never read /work/shared: cases and their data live in the crate
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/cases"))
}

fn check(id: &str) {
    let (loaded, result) = match validation::run_case_by_id(cases_dir(), id) {
        Ok(r) => r,
        Err(e) => panic!("case {id} could not be loaded: {e}"),
    };
    for q in &result.quantities {
        eprintln!(
            "{id}: {} ({}) reference {} computed {} difference {} tolerance {} -> {}",
            q.name,
            q.measure,
            q.reference,
            q.computed,
            q.difference,
            q.tolerance,
            q.verdict.as_str()
        );
    }
    // Every quantity that must pass passes (PASS); quantities marked
    // expected-fail may miss (EXPECTED-FAIL) or meet (UNEXPECTED-PASS) their
    // tolerance; a NOT-COMPUTABLE case is recorded in its snapshot.
    assert!(
        result.verdict != Verdict::Fail,
        "case {id} ({:?}) fails: {:?}\n{}",
        loaded.case.status,
        result.error,
        validation::report::text_table(std::slice::from_ref(&result)),
    );
    if loaded.case.status == Status::Expected && result.verdict == Verdict::NotComputable {
        eprintln!("{id}: NOT-COMPUTABLE: {:?}", result.error);
    }
    if result.verdict == Verdict::UnexpectedPass {
        eprintln!("{id}: UNEXPECTED-PASS — promote it to status = \"expected\"");
    }
    insta::assert_json_snapshot!(id, validation::snapshot::snapshot_value(&result));
}

macro_rules! cases {
    ($($id:ident),* $(,)?) => {
        $( #[test] fn $id() { check(stringify!($id)); } )*

        /// Every case folder has a test here and a registry entry, and
        /// every registry entry has a case folder.
        #[test]
        fn every_case_has_a_test_and_a_registry_entry() {
            let tests: &[&str] = &[$(stringify!($id)),*];
            let loaded = validation::loader::load_cases(cases_dir()).expect("case folders load");
            for l in &loaded {
                assert!(tests.contains(&l.case.id.as_str()), "case {} has no test in tests/cases.rs", l.case.id);
                assert!(validation::registry::lookup(&l.case.id).is_some(), "case {} has no registry entry", l.case.id);
            }
            for (id, _) in validation::registry::CASES {
                assert!(loaded.iter().any(|l| l.case.id == *id), "registry entry {id} has no case folder");
            }
            for t in tests {
                assert!(loaded.iter().any(|l| l.case.id == *t), "test {t} has no case folder");
            }
        }
    };
}

cases!(
    bhattacharyya_a_damping_waterplane_square,
    bhattacharyya_b_v_sections_damp_more,
    bhattacharyya_c_damping_maximum,
    box_barge_natural_periods,
    coupled_fore_aft_symmetry,
    coupled_long_wave_limit,
    coupled_stf_speed_identities,
    coupled_zero_speed_equals_seed,
    chart_beta070_added_mass,
    chart_beta070_amplitude_ratio,
    ikeda_eddy_2d_cylinders,
    kvlcc2_roll_decay_ikeda,
    lewis_faust_testvectors,
    lewis_infinite_frequency_limits,
    operability_still_ship_deck_wetness,
    seed_damped_period,
    seed_phase_undamped,
    seed_resonance_peak,
    seed_static_limit,
    semicircle_ursell_closefit,
    semicircle_ursell_multipole,
    semicircle_sway_vugts,
    semicircle_vugts,
    wigley3_fn03_forced_heave,
    wigley3_fn03_wave_loads,
    wigley3_forward_speed_heave,
    s175_hydrostatics,
    s175_veres_added_resistance_gb,
    s175_veres_heave_pitch,
    s175_added_resistance_fn015,
    wigley3_hydrostatics,
    wigley3_added_resistance_near_far,
    wigley_added_resistance_peaks,
    wigley_added_resistance_curves,
    wigley3_pitch_damping,
    wigley3_rms_benchmarks,
    wigley3_zero_speed_coupled,
    wigley3_zero_speed_seed,
);
