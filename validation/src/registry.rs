//! The registry: case id → the function that computes it with the
//! project's crates. A function returns [`ComputeError::NotComputable`]
//! while the API it needs does not exist yet, naming what is missing.

use crate::compare::{ComputeError, Computed};
use crate::loader::LoadedCase;

mod added_resistance;
mod coupled;

/// A registry function.
pub type CaseFn = fn(&LoadedCase) -> Result<Computed, ComputeError>;

/// Every registered case id with its function, in id order.
pub const CASES: &[(&str, CaseFn)] = &[
    (
        "bhattacharyya_a_damping_waterplane_square",
        bhattacharyya::damping_beam_square,
    ),
    (
        "bhattacharyya_b_v_sections_damp_more",
        bhattacharyya::v_damps_more,
    ),
    (
        "bhattacharyya_c_damping_maximum",
        bhattacharyya::damping_maximum,
    ),
    ("box_barge_natural_periods", closed_form::box_barge),
    ("coupled_fore_aft_symmetry", coupled::symmetry),
    ("coupled_long_wave_limit", coupled::long_waves),
    ("coupled_stf_speed_identities", coupled::stf_identities),
    ("coupled_zero_speed_equals_seed", coupled::seed_diagonal),
    ("chart_beta070_added_mass", sections2d::chart_added_mass),
    (
        "chart_beta070_amplitude_ratio",
        sections2d::chart_amplitude_ratio,
    ),
    ("ikeda_eddy_2d_cylinders", ikeda::eddy_2d_cylinders),
    (
        "operability_still_ship_deck_wetness",
        operability::still_ship_deck_wetness,
    ),
    ("lewis_faust_testvectors", lewis::faust_testvectors),
    (
        "lewis_infinite_frequency_limits",
        lewis::infinite_frequency_limits,
    ),
    ("seed_damped_period", seed_statements::damped_period),
    ("seed_phase_undamped", seed_statements::phase_undamped),
    ("seed_resonance_peak", seed_statements::resonance_peak),
    ("seed_static_limit", seed_statements::static_limit),
    (
        "semicircle_ursell_closefit",
        sections2d::semicircle_ursell_closefit,
    ),
    (
        "semicircle_ursell_multipole",
        sections2d::semicircle_ursell_multipole,
    ),
    ("semicircle_sway_vugts", sections2d::semicircle_sway_vugts),
    ("semicircle_vugts", sections2d::semicircle_vugts),
    ("wigley3_fn03_forced_heave", coupled::forced_heave),
    ("wigley3_fn03_wave_loads", coupled::wave_loads),
    ("wigley3_forward_speed_heave", coupled::forward_speed_heave),
    (
        "kvlcc2_roll_decay_ikeda",
        real_ship::kvlcc2_roll_decay_ikeda,
    ),
    ("s175_hydrostatics", real_ship::s175_hydrostatics),
    ("s175_veres_heave_pitch", real_ship::s175_veres_heave_pitch),
    (
        "s175_veres_added_resistance_gb",
        real_ship::s175_veres_added_resistance_gb,
    ),
    (
        "s175_added_resistance_fn015",
        added_resistance::s175_head_seas,
    ),
    ("wigley3_hydrostatics", wigley::hydrostatics),
    (
        "wigley3_added_resistance_near_far",
        added_resistance::near_far,
    ),
    (
        "wigley_added_resistance_peaks",
        added_resistance::wigley_peaks,
    ),
    (
        "wigley_added_resistance_curves",
        added_resistance::wigley_curves,
    ),
    ("wigley3_pitch_damping", coupled::pitch_damping),
    ("wigley3_rms_benchmarks", coupled::rms_benchmarks),
    ("wigley3_zero_speed_coupled", coupled::zero_speed),
    ("wigley3_zero_speed_seed", wigley::zero_speed_seed),
];

/// The function for `id`, if registered.
pub fn lookup(id: &str) -> Option<CaseFn> {
    CASES.iter().find(|(k, _)| *k == id).map(|(_, f)| *f)
}

#[allow(dead_code)] // for cases whose API does not exist yet
fn not_yet(what: &str) -> ComputeError {
    ComputeError::NotComputable(format!(
        "needs {what}, not available in the project's crates yet"
    ))
}

/// A hull file of the repository (`inputs.hull_file`, relative to the
/// workspace root).
fn hull_file(l: &LoadedCase) -> Result<hydro::Hull, ComputeError> {
    let rel = l
        .case
        .input_str("hull_file")
        .map_err(ComputeError::Failed)?;
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join(rel);
    let text = std::fs::read_to_string(&path)
        .map_err(|e| ComputeError::Failed(format!("{}: {e}", path.display())))?;
    hydro::Hull::from_toml_str(&text).map_err(failed)
}

/// The numeric `where.<key>` filter of a curve.
fn where_f64(spec: &crate::case::CurveRef, key: &str) -> Result<f64, ComputeError> {
    spec.filter
        .get(key)
        .and_then(|v| v.parse().ok())
        .ok_or_else(|| failed(format!("curve {} has no numeric where.{key}", spec.name)))
}

/// The reference ordinates of curve `name` (empty if there is none).
fn reference_y<'a>(l: &'a LoadedCase, name: &str) -> &'a [f64] {
    l.curves
        .iter()
        .find(|c| c.name == name)
        .map(|c| c.y.as_slice())
        .unwrap_or(&[])
}

/// Equal to round-off (relative 1e-9, absolute below 1): frequencies,
/// headings and speeds of a solver's rows against the requested ones.
fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * b.abs().max(1.0)
}

mod real_ship {
    use super::*;
    use hydro::Hydrostatics;

    pub fn s175_hydrostatics(l: &LoadedCase) -> Result<Computed, ComputeError> {
        let h = hull_file(l)?;
        let hs = Hydrostatics::of(&h).map_err(failed)?;
        let mut out = Computed::default();
        out.scalars
            .insert("block_coefficient".into(), hs.block_coefficient);
        out.scalars
            .insert("volume_m3_vs_secondary_source".into(), hs.volume_m3);
        out.scalars
            .insert("volume_m3_vs_specified_displacement".into(), hs.volume_m3);
        out.scalars.insert("lcb_m".into(), hs.lcb_m);
        out.scalars.insert("kb_m".into(), hs.kb_m);
        out.scalars.insert("gm_t_m".into(), hs.gm_t_m);
        out.extras.insert("volume_m3".into(), hs.volume_m3);
        out.extras.insert("bm_t_m".into(), hs.bm_t_m);
        out.extras
            .insert("waterplane_area_m2".into(), hs.waterplane_area_m2);
        out.notes.push(format!(
            "hydro::Hull::from_toml_str(hulls/s175.toml, {} stations), hydro::Hydrostatics::of",
            h.stations.len()
        ));
        Ok(out)
    }

    /// KVLCC2 model (1:68) roll damping by Ikeda's method with the wave part
    /// (`hydro::roll_damping::RollDampingModel`, as `seakeep roll-damping`)
    /// at the measured roll frequency and 5 degrees, against the equivalent
    /// linear damping B_e5 of SSPA's roll decay tests. Two hulls: the hull
    /// file as it is (all 21 stations) and the same without the end
    /// stations 0, 1 and 20, where Ikeda's eddy formula is undefined at
    /// this roll axis (suffix `_stations_2_to_19`).
    pub fn kvlcc2_roll_decay_ikeda(l: &LoadedCase) -> Result<Computed, ComputeError> {
        use hydro::roll_damping::{RollCondition, RollDampingModel};
        let hull = hull_file(l)?;
        let input = |k: &str| l.case.input_f64(k).map_err(ComputeError::Failed);
        let phi = input("roll_amplitude_deg")?.to_radians();
        let omega = input("omega_rad_s")?;
        let speed_run3 = input("speed_run3_m_s")?;
        let table_rb = l
            .case
            .input_f64s("table_bilge_radius_m")
            .map_err(ComputeError::Failed)?;
        if table_rb.len() != hull.stations.len() || hull.stations.len() < 5 {
            return Err(failed(format!(
                "inputs.table_bilge_radius_m has {} values for a hull of {} stations; need one per station (21)",
                table_rb.len(),
                hull.stations.len()
            )));
        }
        let mut out = Computed::default();
        let hs = Hydrostatics::of(&hull).map_err(failed)?;
        out.scalars.insert("volume_m3".into(), hs.volume_m3);
        out.scalars.insert("gm_t_m".into(), hs.gm_t_m);
        out.scalars.insert("lcb_m".into(), hs.lcb_m);
        out.extras.insert("kb_m".into(), hs.kb_m);
        out.extras.insert("bm_t_m".into(), hs.bm_t_m);
        out.extras
            .insert("block_coefficient".into(), hs.block_coefficient);
        // stations 0, 1 and 20 are outside the validity of Ikeda's eddy
        // formula at this roll axis (case.toml): the variant without them
        let mut inner = hull.clone();
        let last = inner.stations.len() - 1;
        inner.stations.truncate(last);
        inner.stations.drain(..2);
        let hs_inner = Hydrostatics::of(&inner).map_err(failed)?;
        out.extras
            .insert("volume_m3_stations_2_to_19".into(), hs_inner.volume_m3);
        let conditions = [
            ("fn0_run1", 0.0),
            ("fn0_run2", 0.0),
            ("fn014_run3", speed_run3),
        ];
        // the roll period of the full hull at the measured frequency:
        // T = 2 pi sqrt((I44 + A44(omega)) / C44), I44 = rho V k_xx^2 (free
        // floating), C44 = rho g V GM_T; the wave part needs no Ikeda formula
        let full = RollDampingModel::new(&hull).map_err(failed)?;
        let (b44_wave, a44) = full.wave_damping(omega).map_err(failed)?;
        let mass = hull.rho_kg_m3 * hs.volume_m3;
        let i44 = mass * full.kxx_m().powi(2);
        let c44 = hull.rho_kg_m3 * G * hs.volume_m3 * hs.gm_t_m;
        out.scalars.insert(
            "roll_period_s".into(),
            2.0 * std::f64::consts::PI * ((i44 + a44) / c44).sqrt(),
        );
        out.extras
            .insert("b44_wave_full_hull_n_m_s_per_rad".into(), b44_wave);
        out.extras.insert("a44_full_hull_kg_m2".into(), a44);
        out.extras.insert("i44_kg_m2".into(), i44);
        for (suffix, h, rb) in [
            ("", &hull, &table_rb[..]),
            (
                "_stations_2_to_19",
                &inner,
                &table_rb[2..table_rb.len() - 1],
            ),
        ] {
            let model = match RollDampingModel::new(h) {
                Ok(m) => m,
                Err(e) => {
                    out.notes
                        .push(format!("hull{suffix}: RollDampingModel::new refused: {e}"));
                    continue;
                }
            };
            for n in model.notes() {
                out.notes.push(format!("hull{suffix}: {n}"));
            }
            for (name, u) in conditions {
                let c = RollCondition {
                    roll_amplitude_rad: phi,
                    omega_rad_s: omega,
                    speed_m_s: u,
                };
                match model.row(&c) {
                    Ok(r) => {
                        let v = &r.viscous;
                        out.scalars.insert(
                            format!("b44_total_{name}{suffix}"),
                            r.b44_total_n_m_s_per_rad,
                        );
                        for (part, b) in [
                            ("wave", r.b44_wave_n_m_s_per_rad),
                            ("friction", v.b44_friction_n_m_s_per_rad),
                            ("eddy", v.b44_eddy_n_m_s_per_rad),
                            ("lift", v.b44_lift_n_m_s_per_rad),
                            ("bilge_keel", v.b44_bilge_keel_n_m_s_per_rad),
                        ] {
                            out.extras
                                .insert(format!("b44_{part}_{name}{suffix}_n_m_s_per_rad"), b);
                        }
                        out.extras
                            .insert(format!("b44_total_hat_{name}{suffix}"), r.b44_total_hat);
                        if let Some(k) = r.fraction_of_critical {
                            out.extras
                                .insert(format!("fraction_of_critical_{name}{suffix}"), k);
                        }
                    }
                    Err(e) => out
                        .notes
                        .push(format!("hull{suffix}, {name}: seakeep refuses: {e}")),
                }
            }
            // sensitivity: the eddy part with the carrier's tabulated bilge
            // radii instead of Ikeda's estimate from sigma
            let mut ship = hydro::ikeda::IkedaShip::from_hull(h);
            ship.limit_to_sectional_range();
            if ship.stations.len() == rb.len() {
                for (st, &r) in ship.stations.iter_mut().zip(rb) {
                    st.bilge_radius_m = Some(r);
                }
                for (name, u) in [("fn0", 0.0), ("fn014", speed_run3)] {
                    let motion = hydro::ikeda::RollMotion {
                        roll_amplitude_rad: phi,
                        omega_rad_s: omega,
                        speed_m_s: u,
                    };
                    match hydro::ikeda::eddy(&ship, &motion) {
                        Ok(b) => {
                            out.extras.insert(
                                format!("b44_eddy_table_bilge_radii_{name}{suffix}_n_m_s_per_rad"),
                                b,
                            );
                        }
                        Err(e) => out.notes.push(format!(
                            "hull{suffix}, {name}: eddy part with the table's bilge radii refused: {e}"
                        )),
                    }
                }
            }
        }
        out.notes.push(format!(
            "hydro::Hull::from_toml_str(hulls/kvlcc2_model.toml, {} stations); hydro::roll_damping::RollDampingModel::row at phi_a = {} deg, omega = {omega} rad/s, U = 0 and {speed_run3} m/s (as seakeep roll-damping); no bilge keels",
            hull.stations.len(),
            phi.to_degrees()
        ));
        Ok(out)
    }

    /// Knot, m/s (1852 m per hour).
    const KNOT_M_S: f64 = 1852.0 / 3600.0;

    /// S-175 coupled heave–pitch against ShipX/VERES on the same offsets:
    /// one sweep over every curve's frequencies, headings and speeds; heave
    /// at VERES' motion reference point x_p (`inputs.point_x_m`),
    /// z_p = z − x_p θ (θ bow down), pitch per wave slope.
    pub fn s175_veres_heave_pitch(l: &LoadedCase) -> Result<Computed, ComputeError> {
        use hydro::coupled::{
            CoupledConditions, CoupledOptions, DirectSections, StripModel, solve,
        };
        let hull = hull_file(l)?;
        let x_p = l
            .case
            .input_f64("point_x_m")
            .map_err(ComputeError::Failed)?;
        let model = StripModel::from_hull(&hull).map_err(failed)?;
        let mut omegas: Vec<f64> = Vec::new();
        let mut headings: Vec<f64> = Vec::new();
        let mut speeds: Vec<f64> = Vec::new();
        let push = |v: &mut Vec<f64>, x: f64| {
            if !v.iter().any(|&y| (y - x).abs() <= 1e-12 * x.abs().max(1.0)) {
                v.push(x);
            }
        };
        for spec in &l.case.curve {
            push(&mut headings, where_f64(spec, "heading_deg")?);
            push(&mut speeds, where_f64(spec, "speed_kn")? * KNOT_M_S);
            for &w in l.curve_x(&spec.name) {
                push(&mut omegas, w);
            }
        }
        let cond = CoupledConditions {
            omegas_rad_s: omegas,
            headings_deg: headings,
            speeds_m_s: speeds,
        };
        let resp = solve(
            &model,
            &DirectSections::auto(),
            &cond,
            &CoupledOptions::default(),
        )
        .map_err(failed)?;
        let mut out = Computed::default();
        for spec in &l.case.curve {
            let (mu, u) = (
                where_f64(spec, "heading_deg")?,
                where_f64(spec, "speed_kn")? * KNOT_M_S,
            );
            let heave = spec.name.starts_with("heave");
            let mut values = Vec::new();
            for &w in l.curve_x(&spec.name) {
                let row = resp.rows.iter().find(|r| {
                    same(r.omega_rad_s, w) && same(r.heading_deg, mu) && same(r.speed_m_s, u)
                });
                values.push(match row {
                    Some(r) if heave => (r.heave_complex - x_p * r.pitch_complex).norm(),
                    Some(r) => r.pitch_over_wave_slope,
                    None => {
                        let why = resp
                            .skipped
                            .iter()
                            .find(|s| {
                                same(s.omega_rad_s, w)
                                    && same(s.heading_deg, mu)
                                    && same(s.speed_m_s, u)
                            })
                            .map(|s| s.reason.to_string())
                            .unwrap_or_else(|| "no row returned".into());
                        note_point_error(&mut out, &spec.name, w, &ComputeError::Failed(why));
                        f64::NAN
                    }
                });
            }
            let reference = reference_y(l, &spec.name);
            let computed: Vec<f64> = values
                .iter()
                .zip(reference)
                .filter(|(c, _)| c.is_finite())
                .map(|(c, r)| c - r)
                .collect();
            let n = computed.len().max(1) as f64;
            let rms = (computed.iter().map(|d| d * d).sum::<f64>() / n).sqrt();
            let worst = values
                .iter()
                .zip(reference)
                .filter(|(c, _)| c.is_finite())
                .map(|(c, r)| (c - r).abs())
                .fold(0.0_f64, f64::max);
            out.extras.insert(
                format!("{}_rms_difference_over_computed_points", spec.name),
                rms,
            );
            out.extras.insert(
                format!("{}_max_abs_difference_over_computed_points", spec.name),
                worst,
            );
            out.curves.insert(spec.name.clone(), values);
        }
        out.notes.push(format!(
            "hydro::coupled::solve on hulls/s175.toml ({} stations as drawn), DirectSections::auto(), CoupledOptions::default() (STF 1970, speed terms, STF diffraction, no transom terms); heave at x_p = {x_p} m (VERES' CG), pitch per wave slope; extras: RMS and largest difference per curve over the points that were computed",
            hull.stations.len()
        ));
        Ok(out)
    }
    /// S-175 head-sea added resistance by Gerritsma & Beukelman against
    /// ShipX/VERES: one sweep over the curves' frequencies and speeds
    /// (`hydro::added_resistance::sweep`, exact sections), the GB value
    /// over ρgB²/L with the hull's ρ, B and L.
    pub fn s175_veres_added_resistance_gb(l: &LoadedCase) -> Result<Computed, ComputeError> {
        use hydro::added_resistance::{AddedResistanceMethod, BowGeometry, sweep};
        use hydro::coupled::{CoupledConditions, CoupledOptions, DirectSections, StripModel};
        let hull = hull_file(l)?;
        let model = StripModel::from_hull(&hull).map_err(failed)?;
        let geometry = BowGeometry::from_model(&model).map_err(failed)?;
        let speed = |spec: &crate::case::CurveRef| {
            Ok::<f64, ComputeError>(where_f64(spec, "speed_kn")? * KNOT_M_S)
        };
        let mut omegas: Vec<f64> = Vec::new();
        let mut speeds: Vec<f64> = Vec::new();
        for spec in &l.case.curve {
            speeds.push(speed(spec)?);
            for &w in l.curve_x(&spec.name) {
                if !omegas.iter().any(|&y| (y - w).abs() <= 1e-12) {
                    omegas.push(w);
                }
            }
        }
        let cond = CoupledConditions {
            omegas_rad_s: omegas,
            headings_deg: vec![180.0],
            speeds_m_s: speeds,
        };
        let r = sweep(
            &model,
            &DirectSections::auto(),
            &geometry,
            &cond,
            &CoupledOptions::default(),
            AddedResistanceMethod::GerritsmaBeukelman,
        )
        .map_err(failed)?;
        let scale =
            hull.rho_kg_m3 * model.g_m_s2 * geometry.beam_m * geometry.beam_m / geometry.length_m;
        let mut out = Computed::default();
        for spec in &l.case.curve {
            let u = speed(spec)?;
            let mut values = Vec::new();
            for &w in l.curve_x(&spec.name) {
                match r
                    .rows
                    .iter()
                    .find(|row| same(row.omega_rad_s, w) && same(row.speed_m_s, u))
                {
                    Some(row) => values.push(row.gerritsma_beukelman_n_per_m2 / scale),
                    None => {
                        note_point_error(
                            &mut out,
                            &spec.name,
                            w,
                            &ComputeError::Failed("no row returned (condition skipped)".into()),
                        );
                        values.push(f64::NAN);
                    }
                }
            }
            let reference = reference_y(l, &spec.name);
            let (mut peak_c, mut peak_r) =
                ((f64::NAN, f64::NEG_INFINITY), (f64::NAN, f64::NEG_INFINITY));
            for ((&w, &c), &rv) in l.curve_x(&spec.name).iter().zip(&values).zip(reference) {
                if c > peak_c.1 {
                    peak_c = (w, c);
                }
                if rv > peak_r.1 {
                    peak_r = (w, rv);
                }
            }
            out.extras
                .insert(format!("{}_peak_computed", spec.name), peak_c.1);
            out.extras
                .insert(format!("{}_peak_omega_computed_rad_s", spec.name), peak_c.0);
            out.extras
                .insert(format!("{}_peak_veres", spec.name), peak_r.1);
            out.extras
                .insert(format!("{}_peak_omega_veres_rad_s", spec.name), peak_r.0);
            out.curves.insert(spec.name.clone(), values);
        }
        out.notes.push(format!(
            "hydro::added_resistance::sweep(method GerritsmaBeukelman) on hulls/s175.toml ({} stations as drawn), DirectSections::auto(), CoupledOptions::default(), head seas; nondimensional with rho = {} kg/m3, B = {} m, L = {} m; skipped rows: {}",
            hull.stations.len(),
            hull.rho_kg_m3,
            geometry.beam_m,
            geometry.length_m,
            r.skipped.len()
        ));
        Ok(out)
    }
}

mod ikeda {
    use super::*;
    use hydro::ikeda::{IkedaShip, IkedaStation, RollMotion, eddy, friction, nondimensional};

    /// Density for the dimensional intermediate results (the compared
    /// quantities are non-dimensional and do not depend on it), kg/m³.
    const RHO: f64 = 1000.0;

    /// A 2D section model of length L as an Ikeda ship: two equal stations
    /// at ±L/2 (so ∫ dx = L), roll axis OG = og_over_d·d, the bilge radius
    /// given or (NaN) left to Ikeda's estimate, no contour (the Lewis form of
    /// (B, d, σ) is used where a contour is needed: the friction's girth).
    fn cylinder(len: f64, beam: f64, d: f64, sigma: f64, og_over_d: f64, r: f64) -> IkedaShip {
        let station = |x: f64| IkedaStation {
            x_m: x,
            beam_m: beam,
            draught_m: d,
            area_coefficient: sigma,
            bilge_radius_m: r.is_finite().then_some(r),
            contour_m: None,
        };
        IkedaShip {
            length_m: len,
            og_m: og_over_d * d,
            rho_kg_m3: RHO,
            nu_m2_s: hydro::ikeda::NU_DEFAULT_M2_S,
            stations: vec![station(-0.5 * len), station(0.5 * len)],
            bilge_keels: Vec::new(),
        }
    }

    /// Ikeda's 2D cylinders: per digitised point, B̂_E0 by `hydro::ikeda::eddy`
    /// (curves `b_e0_hat_*`) and B̂_W + B̂_F (curves `bw_plus_bf_hat_*`): the
    /// wave part from `sections::multipole_lateral` on the Lewis form of
    /// (H0, σ) about the waterline (OG = 0), the friction by
    /// `hydro::ikeda::friction`; every B̂ formed with Ikeda's measured Disp.
    pub fn eddy_2d_cylinders(l: &LoadedCase) -> Result<Computed, ComputeError> {
        let mut out = Computed::default();
        for spec in &l.case.curve {
            let name = spec.name.as_str();
            let col = |c: &str| l.curve_column(name, c);
            let (rows, phi, what) = (col("row"), col("phi_a_rad"), col("omega_hat"));
            let (len, beam, d, disp) = (col("L_m"), col("beam_m"), col("d_m"), col("disp_m3"));
            let (sigma, ogd, r) = (col("sigma"), col("og_over_d"), col("R_m"));
            let mut v = Vec::with_capacity(rows.len());
            for i in 0..rows.len() {
                let ship = cylinder(len[i], beam[i], d[i], sigma[i], ogd[i], r[i]);
                let omega = what[i] / (beam[i] / (2.0 * G)).sqrt();
                let motion = RollMotion {
                    roll_amplitude_rad: phi[i],
                    omega_rad_s: omega,
                    speed_m_s: 0.0,
                };
                let hat = |b: f64| nondimensional(b, RHO, disp[i], beam[i]);
                let value = if name.starts_with("b_e0_hat") {
                    eddy(&ship, &motion).map(hat).map_err(failed)
                } else {
                    let form = sections::LewisForm::from_h0_sigma(0.5 * beam[i] / d[i], sigma[i])
                        .map_err(failed);
                    let wave = form.and_then(|f| {
                        sections::multipole_lateral::lateral(&f, what[i] * what[i]).map_err(failed)
                    });
                    let fr = friction(&ship, &motion).map_err(failed);
                    wave.and_then(|c| {
                        let b44 = c.dimensional(RHO, G, beam[i]).b44_kg_m2_per_m_s * len[i];
                        out.extras
                            .insert(format!("bw_hat_row_{}", rows[i]), hat(b44));
                        fr.map(|f| {
                            out.extras.insert(format!("bf_hat_row_{}", rows[i]), hat(f));
                            hat(b44) + hat(f)
                        })
                    })
                };
                match value {
                    Ok(x) => {
                        if name.starts_with("b_e0_hat") {
                            // the C_r this B̂_E0 means, as the digitiser's c_r column
                            let c_r = x * 3.0 * std::f64::consts::PI * disp[i] * beam[i].powi(2)
                                / (4.0 * len[i] * d[i].powi(4) * what[i] * phi[i]);
                            out.extras.insert(format!("c_r_row_{}", rows[i]), c_r);
                        }
                        v.push(x);
                    }
                    Err(e) => {
                        note_point_error(&mut out, name, rows[i], &e);
                        v.push(f64::NAN);
                    }
                }
            }
            out.curves.insert(name.to_string(), v);
        }
        out.notes.push(
            "each section model as hydro::ikeda::IkedaShip (two equal stations at +-L/2, OG = 0, R as Table 1 or Ikeda's estimate when not given, rho = 1000 kg/m3, nu = NU_DEFAULT_M2_S); b_e0_hat: hydro::ikeda::eddy; bw_plus_bf_hat: sections::multipole_lateral::lateral on LewisForm(H0, sigma) at xi = omega_hat^2 (b44 about the waterline, times L) + hydro::ikeda::friction (Kato, laminar); all B-hat with Ikeda's measured Disp".into(),
        );
        Ok(out)
    }
}

mod lewis {
    use super::*;
    use sections::LewisForm;

    /// Lewis a1, a3 and scale factor from each station's B, T, A.
    pub fn faust_testvectors(l: &LoadedCase) -> Result<Computed, ComputeError> {
        let name = "a1";
        let beams = l.curve_column(name, "bwl_m");
        let draughts = l.curve_column(name, "Ts_m");
        let areas = l.curve_column(name, "As_m2");
        let mut out = Computed::default();
        let (mut a1, mut a3, mut m) = (Vec::new(), Vec::new(), Vec::new());
        for ((&b, &t), &a) in beams.iter().zip(draughts).zip(areas) {
            let f = LewisForm::from_section(b, t, a)
                .map_err(|e| ComputeError::Failed(e.to_string()))?;
            a1.push(f.a1);
            a3.push(f.a3);
            m.push(f.scale_factor(b));
        }
        out.curves.insert("a1".into(), a1);
        out.curves.insert("a3".into(), a3);
        out.curves.insert("scale_factor_m".into(), m);
        out.notes.push(
            "sections::LewisForm::from_section(bwl_m, Ts_m, As_m2), scale_factor(bwl_m)".into(),
        );
        Ok(out)
    }

    /// C∞ of the semicircle and of the flat plate (as the limit of the
    /// a3 = 0 family of Lewis forms, the half-immersed ellipses).
    pub fn infinite_frequency_limits(l: &LoadedCase) -> Result<Computed, ComputeError> {
        let fail = |e: sections::SectionError| ComputeError::Failed(e.to_string());
        let mut out = Computed::default();
        let semi = LewisForm::from_h0_sigma(1.0, std::f64::consts::FRAC_PI_4).map_err(fail)?;
        out.scalars.insert("semicircle_a1".into(), semi.a1);
        out.scalars.insert("semicircle_a3".into(), semi.a3);
        out.scalars.insert(
            "semicircle_added_mass_coefficient_inf".into(),
            semi.added_mass_coefficient_infinite_frequency(),
        );
        let h0 = l.case.input_f64("flat_plate_limit_h0")?;
        let plate = LewisForm::from_h0_sigma(h0, std::f64::consts::FRAC_PI_4).map_err(fail)?;
        out.scalars.insert(
            "flat_plate_added_mass_coefficient_inf".into(),
            plate.added_mass_coefficient_infinite_frequency(),
        );
        out.extras.insert("flat_plate_limit_a1".into(), plate.a1);
        out.extras.insert("flat_plate_limit_a3".into(), plate.a3);
        Ok(out)
    }
}

/// Record a failed point of a curve (the point is compared as missing,
/// which fails the curve) instead of discarding the whole curve.
fn note_point_error(out: &mut Computed, curve: &str, x: f64, e: &ComputeError) {
    let msg = match e {
        ComputeError::Failed(m) | ComputeError::NotComputable(m) => m,
    };
    out.notes
        .push(format!("{curve}: no value at x = {x}: {msg}"));
}

fn failed(e: impl std::fmt::Display) -> ComputeError {
    ComputeError::Failed(e.to_string())
}

/// Gravity of the project (hydro::G_M_S2).
const G: f64 = hydro::G_M_S2;

mod sections2d {
    use super::*;
    use sections::{LewisForm, multipole};

    fn semicircle() -> Result<LewisForm, ComputeError> {
        LewisForm::from_h0_sigma(1.0, std::f64::consts::FRAC_PI_4).map_err(failed)
    }

    /// Semicircle coefficients in Castro's normalisation from C and Ā at
    /// ξ = ω_nd²: a33_nd = C, b33_nd = (2/π) Ā²/ω_nd³.
    fn semicircle_curves(
        l: &LoadedCase,
        solve: &dyn Fn(f64) -> Result<sections::HeaveCoefficients, ComputeError>,
        names: &[&str],
    ) -> Result<Computed, ComputeError> {
        let mut out = Computed::default();
        for &name in names {
            let mut v = Vec::new();
            for &w in l.curve_x(name) {
                let c = match solve(w * w) {
                    Ok(c) => c,
                    Err(e) => {
                        note_point_error(&mut out, name, w, &e);
                        v.push(f64::NAN);
                        continue;
                    }
                };
                v.push(match name {
                    n if n.starts_with("a33") => c.added_mass_coefficient,
                    n if n.starts_with("b33") => {
                        2.0 / std::f64::consts::PI * c.amplitude_ratio.powi(2) / w.powi(3)
                    }
                    _ => c.amplitude_ratio,
                });
            }
            out.curves.insert(name.to_string(), v);
        }
        Ok(out)
    }

    pub fn semicircle_ursell_multipole(l: &LoadedCase) -> Result<Computed, ComputeError> {
        let f = semicircle()?;
        let mut out = semicircle_curves(
            l,
            &|xi| multipole::heave(&f, xi).map_err(failed),
            &["a33_nd", "b33_nd", "A_ratio"],
        )?;
        out.notes
            .push("sections::multipole::heave on LewisForm(H0 = 1, sigma = pi/4)".into());
        Ok(out)
    }

    pub fn semicircle_ursell_closefit(l: &LoadedCase) -> Result<Computed, ComputeError> {
        let f = semicircle()?;
        let panels = l.case.input_f64("contour_points")? as usize;
        let contour = f.contour(2.0, panels);
        let opts = sections::closefit::CloseFitOptions::default();
        let mut out = semicircle_curves(
            l,
            &|xi| {
                sections::closefit::heave(&contour, xi, &opts)
                    .map(|r| r.coefficients)
                    .map_err(failed)
            },
            &["a33_nd", "b33_nd", "A_ratio"],
        )?;
        out.notes.push(format!(
            "sections::closefit::heave on the semicircle contour (R = 1 m, {panels} contour points from LewisForm::contour), default CloseFitOptions (lid)"
        ));
        Ok(out)
    }

    /// Sway of the semicircle by `sections::multipole_lateral` (curves
    /// `a22_nd`, `b22_nd`) and `sections::closefit_lateral` (`…_closefit`,
    /// 160 panels on the mapped contour): a22/(ρπR²/2) = (8/π) a22/(ρB²),
    /// b22/(ρπR²/2)·√(R/g) = (8/π) ω* b22/(ρB²ω) with B = 2R, ξ = ω*².
    pub fn semicircle_sway_vugts(l: &LoadedCase) -> Result<Computed, ComputeError> {
        use sections::LateralCoefficients;
        let f = semicircle()?;
        let contour = f.contour(1.0, 801);
        let opts = sections::closefit::CloseFitOptions {
            panels: Some(160),
            ..sections::closefit::CloseFitOptions::default()
        };
        let solve = |name: &str, xi: f64| -> Result<LateralCoefficients, ComputeError> {
            if name.ends_with("_closefit") {
                sections::closefit_lateral::lateral(&contour, xi, &opts)
                    .map(|r| r.coefficients)
                    .map_err(failed)
            } else {
                sections::multipole_lateral::lateral(&f, xi).map_err(failed)
            }
        };
        let pick = |name: &str, w: f64, c: &LateralCoefficients| {
            let k = 8.0 / std::f64::consts::PI;
            if name.starts_with("a22") {
                k * c.a22_over_rho_b2
            } else {
                k * w * c.b22_over_rho_b2_omega
            }
        };
        let mut out = Computed::default();
        for spec in &l.case.curve {
            let name = spec.name.as_str();
            let mut v = Vec::new();
            for &w in l.curve_x(name) {
                match solve(name, w * w) {
                    Ok(c) => v.push(pick(name, w, &c)),
                    Err(e) => {
                        note_point_error(&mut out, name, w, &e);
                        v.push(f64::NAN);
                    }
                }
            }
            out.curves.insert(name.to_string(), v);
            let dense: Vec<[f64; 2]> = (0..=60)
                .map(|i| 0.06 + 1.6 * i as f64 / 60.0)
                .filter_map(|w| solve(name, w * w).ok().map(|c| [w, pick(name, w, &c)]))
                .collect();
            out.dense.insert(name.to_string(), dense);
        }
        out.notes.push(
            "sections::multipole_lateral::lateral on LewisForm(H0 = 1, sigma = pi/4); sections::closefit_lateral::lateral on its contour (801 points, 160 panels, lid)".into(),
        );
        Ok(out)
    }

    pub fn semicircle_vugts(l: &LoadedCase) -> Result<Computed, ComputeError> {
        let f = semicircle()?;
        let names: Vec<&str> = l.case.curve.iter().map(|c| c.name.as_str()).collect();
        let mut out = semicircle_curves(l, &|xi| multipole::heave(&f, xi).map_err(failed), &names)?;
        for name in names {
            let dense: Vec<[f64; 2]> = (0..=60)
                .map(|i| 0.1 + 1.3 * i as f64 / 60.0)
                .filter_map(|w| {
                    multipole::heave(&f, w * w).ok().map(|c| {
                        let y = match name {
                            n if n.starts_with("a33") => c.added_mass_coefficient,
                            n if n.starts_with("b33") => {
                                2.0 / std::f64::consts::PI * c.amplitude_ratio.powi(2) / w.powi(3)
                            }
                            _ => c.amplitude_ratio,
                        };
                        [w, y]
                    })
                })
                .collect();
            out.dense.insert(name.to_string(), dense);
        }
        out.notes
            .push("deep-water multipole theory (sections::multipole) against experiments".into());
        Ok(out)
    }

    fn chart(
        l: &LoadedCase,
        pick: fn(&sections::HeaveCoefficients) -> f64,
    ) -> Result<Computed, ComputeError> {
        let beta = l.case.input_f64("beta")?;
        let mut out = Computed::default();
        for spec in &l.case.curve {
            let bt: f64 = spec
                .filter
                .get("b_over_t")
                .and_then(|v| v.parse().ok())
                .ok_or_else(|| {
                    failed(format!("curve {} has no numeric where.b_over_t", spec.name))
                })?;
            let form = LewisForm::from_b_over_t_beta(bt, beta).map_err(failed)?;
            let mut v = Vec::new();
            for &xi in l.curve_x(&spec.name) {
                match multipole::heave(&form, xi) {
                    Ok(c) => v.push(pick(&c)),
                    Err(e) => {
                        note_point_error(&mut out, &spec.name, xi, &failed(e));
                        v.push(f64::NAN);
                    }
                }
            }
            out.curves.insert(spec.name.clone(), v);
            let dense: Vec<[f64; 2]> = (1..=75)
                .map(|i| 0.02 * i as f64)
                .filter_map(|xi| multipole::heave(&form, xi).ok().map(|c| [xi, pick(&c)]))
                .collect();
            out.dense.insert(spec.name.clone(), dense);
            out.extras
                .insert(format!("{}_lewis_a1", spec.name), form.a1);
            out.extras
                .insert(format!("{}_lewis_a3", spec.name), form.a3);
        }
        out.notes.push(format!(
            "sections::multipole::heave on LewisForm::from_b_over_t_beta(B/T, {beta})"
        ));
        Ok(out)
    }

    pub fn chart_added_mass(l: &LoadedCase) -> Result<Computed, ComputeError> {
        chart(l, |c| c.added_mass_coefficient)
    }

    pub fn chart_amplitude_ratio(l: &LoadedCase) -> Result<Computed, ComputeError> {
        chart(l, |c| c.amplitude_ratio)
    }
}

mod seed_statements {
    use super::*;
    use hydro::oscillator;

    pub fn static_limit(l: &LoadedCase) -> Result<Computed, ComputeError> {
        let tuning = l.case.input_f64("tuning_factor")?;
        let mut out = Computed::default();
        for k in l.case.input_f64s("kappas")? {
            out.scalars.insert(
                format!("magnification_factor_kappa_{k}"),
                oscillator::magnification_factor(tuning, k),
            );
        }
        Ok(out)
    }

    /// Peak found numerically on μ(Λ) (golden-section search), compared
    /// with the closed forms; the closed-form helpers of hydro are
    /// reported as extras.
    pub fn resonance_peak(l: &LoadedCase) -> Result<Computed, ComputeError> {
        let mut out = Computed::default();
        for k in l.case.input_f64s("kappas")? {
            let f = |t: f64| oscillator::magnification_factor(t, k);
            let (mut a, mut b) = (0.0_f64, 1.5_f64);
            let r = 0.5 * (5f64.sqrt() - 1.0);
            for _ in 0..200 {
                let (c, d) = (b - r * (b - a), a + r * (b - a));
                if f(c) > f(d) { b = d } else { a = c }
            }
            let t = 0.5 * (a + b);
            out.scalars
                .insert(format!("peak_tuning_factor_kappa_{k}"), t);
            out.scalars
                .insert(format!("peak_magnification_kappa_{k}"), f(t));
            if let Some(p) = oscillator::peak_tuning(k) {
                out.extras.insert(format!("hydro_peak_tuning_kappa_{k}"), p);
            }
            if let Some(p) = oscillator::peak_magnification(k) {
                out.extras
                    .insert(format!("hydro_peak_magnification_kappa_{k}"), p);
            }
        }
        out.notes.push("maximum of hydro::oscillator::magnification_factor by golden-section search on 0 <= Lambda <= 1.5".into());
        Ok(out)
    }

    pub fn phase_undamped(l: &LoadedCase) -> Result<Computed, ComputeError> {
        let mut out = Computed::default();
        for t in l.case.input_f64s("tuning_factors")? {
            out.scalars.insert(
                format!("phase_lag_deg_tuning_{t}"),
                oscillator::phase_lag_rad(t, 0.0).to_degrees(),
            );
        }
        Ok(out)
    }

    pub fn damped_period(l: &LoadedCase) -> Result<Computed, ComputeError> {
        let (a, c) = (
            l.case.input_f64("virtual_mass_kg")?,
            l.case.input_f64("restoring_n_m")?,
        );
        let mut out = Computed::default();
        for k in l.case.input_f64s("kappas")? {
            let b = 2.0 * k * (a * c).sqrt();
            let wn = oscillator::natural_frequency(a, c);
            let wd = oscillator::damped_frequency(a, b, c)
                .ok_or_else(|| failed(format!("aperiodic at kappa = {k}")))?;
            out.scalars
                .insert(format!("damped_over_natural_period_kappa_{k}"), wn / wd);
            out.extras
                .insert(format!("kappa_back_kappa_{k}"), oscillator::kappa(a, b, c));
        }
        Ok(out)
    }
}

mod operability {
    use super::*;
    use hydro::operability::{
        CriteriaSet, ScatterDiagram, ScatterPeriod, ShipTransfer, Spreading, evaluate,
        resolve_criteria,
    };
    use hydro::points::SixMotions;
    use num_complex::Complex64;

    pub fn still_ship_deck_wetness(l: &LoadedCase) -> Result<Computed, ComputeError> {
        let c = &l.case;
        let f = c.input_f64("freeboard_m")?;
        let tz = c.input_f64("tz_s")?;
        let hull = hydro::Hull::from_toml_str(
            "name = \"box\"\nlength_m = 100.0\ndraught_m = 5.0\nrho_kg_m3 = 1025.0\nkg_m = 5.0\n\
             [[stations]]\nx_m = -50.0\npoints_m = [[8.0, 0.0], [8.0, -5.0], [0.0, -5.0]]\n\
             [[stations]]\nx_m = 0.0\npoints_m = [[8.0, 0.0], [8.0, -5.0], [0.0, -5.0]]\n\
             [[stations]]\nx_m = 50.0\npoints_m = [[8.0, 0.0], [8.0, -5.0], [0.0, -5.0]]\n",
        )
        .map_err(failed)?;
        let text = format!(
            "[[criteria]]\nname = \"wet005\"\nquantity = \"deck_wetness\"\npoint = [0.0, 0.0, {f}]\nstatistic = \"probability_per_cycle\"\nlimit = 0.05\nunit = \"1\"\n\
             [[criteria]]\nname = \"wet001\"\nquantity = \"deck_wetness\"\npoint = [0.0, 0.0, {f}]\nstatistic = \"probability_per_cycle\"\nlimit = 0.01\nunit = \"1\"\n\
             [[criteria]]\nname = \"rel05\"\nquantity = \"relative_vertical_motion\"\npoint = [0.0, 0.0, {f}]\nstatistic = \"rms\"\nlimit = 0.5\nunit = \"m\"\n"
        );
        let set = CriteriaSet::parse_toml(&text, "case", hull.length_m).map_err(failed)?;
        let (criteria, _) = resolve_criteria(&set, &hull, &[], false, "").map_err(failed)?;
        let omegas: Vec<f64> = (0..800).map(|i| 0.05 + 9.95 * i as f64 / 799.0).collect();
        let zero = Complex64::new(0.0, 0.0);
        let motions = omegas
            .iter()
            .map(|&w| {
                Some(SixMotions {
                    surge: zero,
                    sway: zero,
                    heave: zero,
                    roll: zero,
                    pitch: zero,
                    yaw: zero,
                    omega_e_rad_s: w,
                    wave_number_rad_m: w * w / hydro::G_M_S2,
                    heading_deg: 180.0,
                })
            })
            .collect();
        let transfer = ShipTransfer::from_motions(vec![0.0], vec![180.0], omegas, motions, false)
            .map_err(failed)?;
        let (scatter, _) = ScatterDiagram::new(
            "4 cells",
            vec![1.0, 2.0, 3.0, 4.0],
            vec![tz],
            ScatterPeriod::ZeroCrossing,
            vec![vec![0.4], vec![0.3], vec![0.2], vec![0.1]],
            false,
        )
        .map_err(failed)?;
        let r = evaluate(
            &transfer,
            &scatter,
            &criteria,
            &[180.0],
            None,
            &Spreading::LongCrested,
        )
        .map_err(failed)?;
        let lim = &r.cells[0].periods[0].criterion_limiting_hs_m;
        let get = |i: usize| lim[i].ok_or_else(|| failed(format!("criterion {i} not reached")));
        let mut out = Computed::default();
        out.scalars
            .insert("limiting_hs_deck_wetness_p005_m".into(), get(0)?);
        out.scalars
            .insert("limiting_hs_deck_wetness_p001_m".into(), get(1)?);
        out.scalars
            .insert("limiting_hs_relative_motion_rms_05_m".into(), get(2)?);
        // operability with the P <= 0.05 criterion alone
        let r1 = evaluate(
            &transfer,
            &scatter,
            &criteria[..1],
            &[180.0],
            None,
            &Spreading::LongCrested,
        )
        .map_err(failed)?;
        out.scalars.insert(
            "operability_deck_wetness_p005_percent".into(),
            r1.cells[0].operability_percent,
        );
        out.extras.insert(
            "wave_variance_outside_grid_fraction".into(),
            r.wave_variance_outside_grid_fraction[0],
        );
        out.notes.push(
            "hydro::operability::evaluate on ShipTransfer::from_motions with all six motions zero (800 frequencies 0.05 .. 10 rad/s), long-crested head seas, U = 0".into(),
        );
        Ok(out)
    }
}

mod closed_form {
    use super::*;
    use hydro::seed::{SeedModel, SeedOptions};
    use hydro::{ConstantCoefficient, Hull, SectionMethod};
    use std::sync::Arc;

    pub fn box_barge(l: &LoadedCase) -> Result<Computed, ComputeError> {
        let c = &l.case;
        let (len, beam, t, rho) = (
            c.input_f64("length_m")?,
            c.input_f64("beam_m")?,
            c.input_f64("draught_m")?,
            c.input_f64("rho_kg_m3")?,
        );
        let kyy = c.input_f64("kyy_m")?;
        let n = c.input_f64("stations")? as usize;
        let cadd = c.input_f64("added_mass_coefficient")?;
        let mut toml = format!(
            "name = \"box barge\"\nlength_m = {len}\ndraught_m = {t}\nrho_kg_m3 = {rho}\nkg_m = {}\nkyy_m = {kyy}\n",
            t
        );
        for i in 0..n {
            let x = -0.5 * len + len * i as f64 / (n - 1) as f64;
            toml.push_str(&format!(
                "[[stations]]\nx_m = {x}\npoints_m = [[{h}, 0.0], [{h}, {z}], [0.0, {z}]]\n",
                h = 0.5 * beam,
                z = -t
            ));
        }
        let hull = Hull::from_toml_str(&toml).map_err(failed)?;
        let method = SectionMethod::Chart {
            added_mass: Arc::new(ConstantCoefficient(cadd)),
            amplitude_ratio: Arc::new(ConstantCoefficient(0.0)),
        };
        let model = SeedModel::new(&hull, method, SeedOptions::default()).map_err(failed)?;
        let np = model.natural_periods().map_err(failed)?;
        let mut out = Computed::default();
        out.scalars
            .insert("heave_natural_period_s".into(), np.heave.natural_period_s);
        out.scalars
            .insert("pitch_natural_period_s".into(), np.pitch.natural_period_s);
        out.extras
            .insert("heave_added_mass_kg".into(), np.heave.added_inertia);
        out.extras
            .insert("pitch_added_inertia_kg_m2".into(), np.pitch.added_inertia);
        out.extras
            .insert("mass_kg".into(), model.hydrostatics().mass_kg);
        out.notes.push(format!(
            "hydro::seed::SeedModel with SectionMethod::Chart(ConstantCoefficient(C = {cadd}), A-bar = 0), {n} stations, natural_periods()"
        ));
        Ok(out)
    }
}

mod bhattacharyya {
    use super::*;
    use sections::{LewisForm, multipole};

    const RHO: f64 = 1025.0;

    fn damping(b_over_t: f64, beta: f64, beam_m: f64, omega: f64) -> Result<f64, ComputeError> {
        let form = LewisForm::from_b_over_t_beta(b_over_t, beta).map_err(failed)?;
        let xi = omega * omega * beam_m / (2.0 * G);
        let c = multipole::heave(&form, xi).map_err(failed)?;
        Ok(c.damping_kg_per_m_s(RHO, G, beam_m))
    }

    /// (a): at fixed ω, draught and β, double the beam: b ratio vs 4.
    pub fn damping_beam_square(l: &LoadedCase) -> Result<Computed, ComputeError> {
        let c = &l.case;
        let (t, beta, b1) = (
            c.input_f64("draught_m")?,
            c.input_f64("beta")?,
            c.input_f64("beam_m")?,
        );
        let mut out = Computed::default();
        for xi in c.input_f64s("xi_of_narrow_section")? {
            let omega = (2.0 * G * xi / b1).sqrt();
            let r =
                damping(2.0 * b1 / t, beta, 2.0 * b1, omega)? / damping(b1 / t, beta, b1, omega)?;
            out.scalars
                .insert(format!("damping_ratio_double_beam_xi_{xi}"), r);
        }
        out.notes
            .push("2D sections (multipole), fixed T and beta, beam doubled at fixed omega".into());
        Ok(out)
    }

    /// (b): equal B and T, V (low β) vs U (high β) sections.
    pub fn v_damps_more(l: &LoadedCase) -> Result<Computed, ComputeError> {
        let c = &l.case;
        let (bt, bv, bu) = (
            c.input_f64("b_over_t")?,
            c.input_f64("beta_v")?,
            c.input_f64("beta_u")?,
        );
        let mut out = Computed::default();
        for xi in c.input_f64s("xis")? {
            let omega = (2.0 * G * xi / 1.0).sqrt();
            let r = damping(bt, bv, 1.0, omega)? / damping(bt, bu, 1.0, omega)?;
            out.scalars
                .insert(format!("damping_ratio_v_over_u_xi_{xi}"), r);
        }
        out.notes
            .push("2D sections (multipole) of equal beam and draught, B = 1 m".into());
        Ok(out)
    }

    /// (c): non-dimensional heave damping of Wigley III (strip sum) against ω√(L/g).
    pub fn damping_maximum(l: &LoadedCase) -> Result<Computed, ComputeError> {
        use hydro::seed::{SeedModel, SeedOptions};
        let c = &l.case;
        let n = c.input_f64("stations")? as usize;
        let hull = hydro::Hull::wigley(hydro::WigleyVariant::III, n).map_err(failed)?;
        let model = SeedModel::new(
            &hull,
            hydro::SectionMethod::Multipole,
            SeedOptions::default(),
        )
        .map_err(failed)?;
        let len = hull.length_m;
        let vol = model.hydrostatics().volume_m3;
        let rho = hull.rho_kg_m3;
        let nd = |w: f64| -> Result<f64, ComputeError> {
            let r = model
                .response(w * (G / len).sqrt(), 0.0, 180.0)
                .map_err(failed)?;
            Ok(r.heave.damping / (rho * vol) * (len / G).sqrt())
        };
        let grid: Vec<f64> = (0..=60).map(|i| 0.25 + 0.1 * i as f64).collect();
        let vals = grid.iter().map(|&w| nd(w)).collect::<Result<Vec<_>, _>>()?;
        let (imax, &bmax) = vals
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .ok_or_else(|| failed("empty grid"))?;
        out_curve(
            grid,
            vals.clone(),
            imax,
            bmax,
            vals[0],
            vals[vals.len() - 1],
        )
    }

    fn out_curve(
        grid: Vec<f64>,
        vals: Vec<f64>,
        imax: usize,
        bmax: f64,
        first: f64,
        last: f64,
    ) -> Result<Computed, ComputeError> {
        let mut out = Computed::default();
        out.scalars
            .insert("max_over_low_frequency_end".into(), bmax / first);
        out.scalars
            .insert("max_over_high_frequency_end".into(), bmax / last);
        out.extras.insert("omega_nd_at_maximum".into(), grid[imax]);
        out.extras.insert("b33_nd_maximum".into(), bmax);
        out.dense.insert(
            "b33_nd".into(),
            grid.into_iter().zip(vals).map(|(x, y)| [x, y]).collect(),
        );
        out.notes.push("Wigley III, hydro::seed::SeedModel (multipole sections), Fn = 0: B33/(rho Vol) sqrt(L/g) on omega sqrt(L/g) = 0.25 ..= 6.25".into());
        Ok(out)
    }
}

mod wigley {
    use super::*;
    use hydro::seed::{SeedModel, SeedOptions};
    use hydro::{Hull, Hydrostatics, SectionMethod, WigleyVariant};

    fn hull(l: &LoadedCase) -> Result<Hull, ComputeError> {
        let n = l.case.input_f64("stations")? as usize;
        Hull::wigley(WigleyVariant::III, n).map_err(failed)
    }

    pub fn hydrostatics(l: &LoadedCase) -> Result<Computed, ComputeError> {
        let h = hull(l)?;
        let hs = Hydrostatics::of(&h).map_err(failed)?;
        let mut out = Computed::default();
        out.scalars.insert("volume_m3".into(), hs.volume_m3);
        out.scalars
            .insert("block_coefficient".into(), hs.block_coefficient);
        out.scalars
            .insert("midship_coefficient".into(), hs.midship_coefficient);
        out.extras
            .insert("waterplane_area_m2".into(), hs.waterplane_area_m2);
        out.extras.insert("i_l_m4".into(), hs.i_l_m4);
        out.extras.insert("kb_m".into(), hs.kb_m);
        out.notes.push(format!(
            "hydro::Hull::wigley(III, {} stations), hydro::Hydrostatics::of",
            h.stations.len()
        ));
        Ok(out)
    }

    pub fn zero_speed_seed(l: &LoadedCase) -> Result<Computed, ComputeError> {
        let h = hull(l)?;
        let model =
            SeedModel::new(&h, SectionMethod::Multipole, SeedOptions::default()).map_err(failed)?;
        let len = h.length_m;
        let at = |lam: f64| -> Result<(f64, f64), ComputeError> {
            let k = 2.0 * std::f64::consts::PI / (lam * len);
            let r = model.response((G * k).sqrt(), 0.0, 180.0).map_err(failed)?;
            Ok((
                r.heave_amplitude_per_wave_amplitude,
                r.pitch_amplitude_l_over_2pi_per_wave_amplitude,
            ))
        };
        let mut out = Computed::default();
        for spec in &l.case.curve {
            let v = l
                .curve_x(&spec.name)
                .iter()
                .map(|&lam| {
                    at(lam).map(|(z, p)| if spec.name.starts_with("heave") { z } else { p })
                })
                .collect::<Result<Vec<_>, _>>()?;
            out.curves.insert(spec.name.clone(), v);
        }
        let grid: Vec<f64> = (0..=64).map(|i| 0.4 + 0.025 * i as f64).collect();
        let vals = grid
            .iter()
            .map(|&lam| at(lam))
            .collect::<Result<Vec<_>, _>>()?;
        for spec in &l.case.curve {
            let heave = spec.name.starts_with("heave");
            let [lo, hi] = spec.x_range.unwrap_or([0.4, 2.0]);
            out.dense.insert(
                spec.name.clone(),
                grid.iter()
                    .zip(&vals)
                    .filter(|(x, _)| (lo..=hi).contains(*x))
                    .map(|(&x, &(z, p))| [x, if heave { z } else { p }])
                    .collect(),
            );
        }
        out.notes.push(format!(
            "hydro::seed::SeedModel, uncoupled heave and pitch, multipole sections, Smith effect on, {} stations, U = 0, mu = 180 deg",
            h.stations.len()
        ));
        Ok(out)
    }
}
