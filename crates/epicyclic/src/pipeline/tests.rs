//! End-to-end checks of `epicyclic run` on the seed paper's gearbox with the
//! lumped dynamics, on the ring mesher's refinement 1 (a quarter of the
//! default DOFs) and short runs to keep the suite fast. One pipeline (with
//! its caches) is shared by the tests of the `wind-testbench` ring.

use super::*;
use crate::config::{Config, ConfigSource, CrackConfig, GaugeSelection, load};
use epicyclic_gear::{Kinematics, Member};
use epicyclic_ring::eigen::EigenPairs;
use epicyclic_ring::mesh::FlankSide;
use epicyclic_ring::transient::TransientMethod;
use epicyclic_stiffness::CrackedGear;
use std::f64::consts::PI;
use std::sync::{Arc, Mutex, OnceLock};

/// Gauges shared by the `wind-testbench` tests (1-based ring teeth).
const GAUGES: [usize; 4] = [1, 5, 11, 14];

fn preset(name: &str) -> Config {
    let mut config = load(&ConfigSource::Preset(name.to_string())).unwrap();
    config.ring.mesh_refinement = 1;
    config.sensor.gauges = GaugeSelection::Teeth(GAUGES.to_vec());
    config
}

fn no_progress(_: usize, _: usize) {}

/// The load sharing of `config` (its crack included).
fn sharing_of(config: &Config) -> LoadSharing {
    LoadSharing::new(&StiffnessModels::new(config, config.crack.as_ref()).unwrap())
}

/// The kinematics of `config` at its operating point.
fn kinematics_of(config: &Config) -> Kinematics {
    let speed = config.operating.as_ref().unwrap().input_speed_rpm;
    config.gearbox.as_ref().unwrap().kinematics(speed).unwrap()
}

/// The shared pipeline of the `wind-testbench` tests.
fn pipeline() -> std::sync::MutexGuard<'static, Pipeline> {
    static PIPELINE: OnceLock<Mutex<Pipeline>> = OnceLock::new();
    PIPELINE
        .get_or_init(|| Mutex::new(Pipeline::default()))
        .lock()
        .unwrap_or_else(|e| e.into_inner())
}

fn run(config: &Config) -> RunOutcome {
    pipeline().run(config, &no_progress).unwrap()
}

/// Angular distance (rad) of the planet nearest to the root-space centre of
/// 1-based ring tooth `tooth` at sample time `t` (s, on the force time base).
fn nearest_planet_rad(outcome: &RunOutcome, tooth: usize, t: f64) -> f64 {
    let setup = &outcome.ring;
    let omega = outcome.kinematics.speed_rad_s(Member::Carrier);
    let z = setup.ring.teeth() as f64;
    let gauge = 2.0 * PI * (tooth as f64 - 0.5) / z;
    setup
        .train
        .planet_angles_rad()
        .iter()
        .map(|psi| {
            let d = (psi + omega * (outcome.forces.start_time_s + t) - gauge).rem_euclid(2.0 * PI);
            d.min(2.0 * PI - d)
        })
        .fold(f64::INFINITY, f64::min)
}

fn gauge_row(outcome: &RunOutcome, tooth: usize) -> &[f64] {
    let g = outcome
        .strain
        .gauge_teeth
        .iter()
        .position(|&t| t == tooth)
        .unwrap();
    &outcome.strain.strain[g]
}

fn rms(values: impl Iterator<Item = f64>) -> f64 {
    let (sum, n) = values.fold((0.0, 0usize), |(s, n), v| (s + v * v, n + 1));
    (sum / n.max(1) as f64).sqrt()
}

#[test]
fn ring_fe_contacts_and_stiffness_pairs_are_the_same_pairs() {
    // The FE contact geometry (Litvin's involute relation on the ring mesh)
    // and the stiffness model's mesh phasing (Parker & Lin 2004) are two
    // independent descriptions of the same contacts: every FE contact must
    // find a stiffness pair within a tenth of a base pitch, with the same
    // tooth offset at every instant and for every planet.
    let mut config = preset("wind-testbench");
    config.operating.as_mut().unwrap().duration_s = 0.03;
    let outcome = run(&config);
    let models = StiffnessModels::new(&config, None).unwrap();
    let sharing = LoadSharing::new(&models);
    let model = sharing.model();
    let geometry = &models.ring_contacts;
    let base_pitch = geometry.base_pitch_m();
    let mut mismatched = 0;
    let mut worst: f64 = 0.0;
    for planet in 0..4 {
        for k in 0..40 {
            let t = k as f64 * outcome.strain.mesh_period_s / 10.0;
            let mut pairs = Vec::new();
            model
                .ring_planet_mesh(planet)
                .for_each_pair(model.ring_planet_phase(planet, t), |p| pairs.push(p));
            for c in outcome.ring.contacts(&outcome.kinematics, planet, t) {
                let u = c.ring_roll_m - geometry.start_roll_m();
                let nearest = pairs
                    .iter()
                    .map(|p| (p.position_m - u).abs())
                    .fold(f64::INFINITY, f64::min);
                if u > 0.1 * base_pitch && u < 1.5 * base_pitch {
                    worst = worst.max(nearest);
                }
                let pair = sharing.pair_index(planet, t, &c);
                mismatched += usize::from(models.numbering.fe_tooth(pair) != c.tooth);
            }
        }
    }
    eprintln!(
        "largest FE-to-stiffness contact distance {:.3} base pitches",
        worst / base_pitch
    );
    assert!(worst < 0.1 * base_pitch, "{worst} m");
    assert_eq!(
        mismatched, 0,
        "the numbering found at t = 0 holds at every instant and for every planet"
    );
}

#[test]
fn shares_follow_the_pair_stiffness_and_a_cracked_ring_tooth_carries_less() {
    // Equal deflection of the pairs along the line of action: the share of
    // pair j is k_j / Σ k with k_j the single-pair stiffness at its contact
    // position (the healthy pair table of the stiffness crate, evaluated
    // here directly).
    let mut config = preset("wind-testbench");
    config.operating.as_mut().unwrap().duration_s = 0.03;
    let outcome = run(&config);
    let healthy = sharing_of(&config);
    let start_roll_m = outcome.ring.contact_geometry.start_roll_m();
    let table = healthy.model().ring_planet_mesh(0).healthy_table().clone();
    let mut cracked_config = config.clone();
    cracked_config.crack = Some(CrackConfig {
        tooth: 3,
        side: FlankSide::Right,
        ..CrackConfig::new(CrackedGear::Ring, 4.0)
    });
    let cracked = sharing_of(&cracked_config);
    let mut double_contacts = 0;
    let mut cracked_seen = 0;
    let mut cracked_less = 0;
    let mut largest_drop: f64 = 0.0;
    for k in 0..400 {
        let t = k as f64 * 5e-5;
        let contacts = outcome.ring.contacts(&outcome.kinematics, 0, t);
        let shares = healthy.shares(0, t, &contacts);
        let k_direct: Vec<f64> = contacts
            .iter()
            .map(|c| table.stiffness_at(c.ring_roll_m - start_roll_m))
            .collect();
        let total: f64 = k_direct.iter().sum();
        for (s, k) in shares.iter().zip(&k_direct) {
            assert!(
                (s.share - k / total).abs() < 1e-9,
                "{} vs {}",
                s.share,
                k / total
            );
        }
        if contacts.len() == 2 {
            double_contacts += 1;
            let with_crack = cracked.shares(0, t, &contacts);
            for (h, c) in shares.iter().zip(&with_crack) {
                // FE tooth index 2 is ring tooth 3
                // (a contact low on the ring tooth barely bends the crack
                // open, and a closed crack takes the load as the healthy
                // tooth does, so the share may stay the same there)
                if c.contact.tooth == 2 {
                    cracked_seen += 1;
                    assert!(c.share <= h.share + 1e-12, "{} vs {}", c.share, h.share);
                    if c.share < h.share - 1e-3 {
                        cracked_less += 1;
                    }
                    largest_drop = largest_drop.max(h.share - c.share);
                }
            }
        }
    }
    eprintln!(
        "largest share drop of the cracked tooth: {largest_drop:.4}; \
         {cracked_less} of its {cracked_seen} double contacts carry less by > 1e-3"
    );
    assert!(
        double_contacts > 50 && cracked_seen > 10 && 2 * cracked_less > cracked_seen,
        "{double_contacts} {cracked_seen} {cracked_less}"
    );
    assert!(largest_drop > 0.005, "{largest_drop}");
}

#[test]
fn healthy_root_strain_is_one_pulse_per_planet_pass_and_near_zero_between() {
    let mut config = preset("wind-testbench");
    config.operating.as_mut().unwrap().duration_s = 0.25;
    let outcome = run(&config);
    let s = &outcome.strain;
    let pass = s.planet_pass_period_s;
    // 600 r/min: 4 planets, f_c = 600/60 · 28/128 Hz, pass period 1/(4 f_c)
    assert!((pass - 0.1143).abs() < 5e-4, "{pass}");
    let e = gauge_row(&outcome, 1);
    let peak = e.iter().fold(0.0f64, |a, &b| a.max(b.abs()));
    let pitch = 2.0 * PI / 100.0;
    // No planet within ±8 teeth (beyond the loaded tooth's neighbours and
    // the supports 12.5 teeth apart): the strain stays below 20 % of the
    // pulse peak; what remains is the mesh-frequency ripple of the other
    // planets' dynamic mesh force felt through the rim.
    let mut far_max: f64 = 0.0;
    for (t, v) in s.time_s.iter().zip(e) {
        if nearest_planet_rad(&outcome, 1, *t) > 8.0 * pitch {
            far_max = far_max.max(v.abs());
        }
    }
    eprintln!(
        "peak {:.1} µε, largest far from the planets {:.1} µε",
        peak * 1e6,
        far_max * 1e6
    );
    assert!(far_max < 0.2 * peak, "{far_max} vs peak {peak}");
    // one compressive pulse per pass, preceded by a tensile lobe (the
    // planets roll counter-clockwise towards the gauge), one period apart:
    // look within ±0.3 passes of each planet passage over the gauge
    let first_passage = s
        .time_s
        .iter()
        .copied()
        .filter(|t| *t < pass)
        .fold((0.0, f64::MAX), |a, t| {
            let d = nearest_planet_rad(&outcome, 1, t);
            if d < a.1 { (t, d) } else { a }
        })
        .0;
    let compressive: Vec<(f64, f64)> = (0..2)
        .map(|k| {
            let centre = first_passage + k as f64 * pass;
            s.time_s
                .iter()
                .zip(e)
                .filter(|(t, _)| (**t - centre).abs() < 0.3 * pass)
                .map(|(t, v)| (*t, *v))
                .fold((0.0, f64::MAX), |a, b| if b.1 < a.1 { b } else { a })
        })
        .collect();
    for &(t, v) in &compressive {
        assert!(
            v < -0.6 * peak,
            "compressive pulse {v} at {t} s, peak {peak}"
        );
        let before = s
            .time_s
            .iter()
            .zip(e)
            .filter(|(u, _)| **u < t && **u > t - 0.2 * pass)
            .fold(f64::MIN, |a, (_, v)| a.max(*v));
        assert!(before > 0.3 * peak, "tensile lobe {before} before {t} s");
    }
    let period = compressive[1].0 - compressive[0].0;
    assert!((period - pass).abs() < 0.02 * pass, "{period} vs {pass}");
}

/// How far the modal methods are from the direct time integration (the
/// reference: the full sparse system, every mode) at one gauge.
struct MethodErrors {
    /// RMS(modal + static − direct)/RMS(direct).
    modal_static: f64,
    /// RMS(plain modal − direct)/RMS(direct).
    modal: f64,
    /// Share of the modal + static difference that alternates from sample to
    /// sample: RMS of (d_n − d_{n−1})/2 over RMS of d.
    alternating_share: f64,
}

/// The method errors at gauges 11 and 14 over the first 0.03 s (a planet
/// rolls over both), at 40 steps per mesh period, with `modes` retained and
/// the generalized-α spectral radius `rho` for every method.
fn method_errors(modes: usize, rho: f64) -> Vec<MethodErrors> {
    let mut config = preset("wind-testbench");
    config.operating.as_mut().unwrap().duration_s = 0.03;
    config.ring.modes = modes;
    config.ring.spectral_radius_at_infinity = rho;
    let outcome = run(&config);
    let sharing = sharing_of(&config);
    let solve = |setup: &RingSide| {
        root_strain(
            setup,
            &outcome.kinematics,
            &outcome.forces,
            &sharing,
            &config,
            &no_progress,
        )
        .unwrap()
    };
    let mut direct = (*outcome.ring).clone();
    direct.method = TransientMethod::Direct;
    let reference = solve(&direct);
    let mut plain = (*outcome.ring).clone();
    if let Some(p) = plain.projection.as_mut() {
        p.static_correction = None;
    }
    plain.method = TransientMethod::Modal;
    let modal = solve(&plain);
    [11, 14]
        .iter()
        .map(|tooth| {
            let g = GAUGES.iter().position(|t| t == tooth).unwrap();
            let r = &reference.strain[g];
            let scale = rms(r.iter().copied());
            let difference = |e: &[f64]| -> Vec<f64> { e.iter().zip(r).map(|(a, b)| a - b).collect() };
            let d = difference(&outcome.strain.strain[g]);
            let alternating = rms(d.windows(2).map(|w| 0.5 * (w[1] - w[0])));
            let errors = MethodErrors {
                modal_static: rms(d.iter().copied()) / scale,
                modal: rms(difference(&modal.strain[g]).into_iter()) / scale,
                alternating_share: alternating / rms(d.iter().copied()),
            };
            eprintln!(
                "{modes} modes, ρ∞ = {rho}, tooth {tooth}: modal-static {:.2} % ({:.0} % of it alternating), modal {:.1} % (RMS difference / RMS of direct)",
                100.0 * errors.modal_static,
                100.0 * errors.alternating_share,
                100.0 * errors.modal
            );
            errors
        })
        .collect()
}

#[test]
fn modal_with_static_correction_agrees_with_direct_time_integration() {
    // Issue #5 method check at the defaults (50 modes, ρ∞ = 0.8): within 2 %,
    // and plain 50-mode superposition far off.
    let default = method_errors(50, 0.8);
    for e in &default {
        assert!(e.modal_static < 0.02, "{}", e.modal_static);
        assert!(
            e.modal > 5.0 * e.modal_static,
            "{} vs {}",
            e.modal,
            e.modal_static
        );
    }
    // With Newmark average acceleration (ρ∞ = 1) the gap is larger and almost
    // all of it alternates sign from sample to sample: the modes too fast for
    // the step ring on undamped at the Nyquist frequency in the direct
    // solution, which the static correction rightly holds quasi-static.
    let undamped = method_errors(50, 1.0);
    for (u, d) in undamped.iter().zip(&default) {
        assert!(
            u.modal_static > 1.5 * d.modal_static,
            "{} vs {}",
            u.modal_static,
            d.modal_static
        );
        assert!(u.alternating_share > 0.9, "{}", u.alternating_share);
    }
}

#[test]
fn sun_crack_changes_the_strain_most_while_its_planet_is_over_the_gauge() {
    // Seed paper, conclusion 1. The cracked sun tooth k meets planet i when
    // its sun-mesh phase τ_s,i ≡ k (mod Z_s) (it stays in mesh for ε_α < 2
    // cycles); the largest change of the strain must fall in a window where
    // that planet is also within ±6 teeth of the gauge. Outside those
    // windows the change is smaller but not absent: while the cracked tooth
    // meshes, the softer sun mesh changes every planet's mesh force through
    // the lumped dynamics, so a gauge under another planet sees it too (the
    // static load sharing of the nearly floating sun alone moves the
    // neighbours by 69 % and the opposite planet by 37 % of the cracked
    // planet's change, dynamics/tests/integration/statics.rs); away from these crack
    // events the change stays below 30 % of the largest. By energy (3 mm,
    // 0.25 s): 77.6 % of the change is in the strict windows and 93.7 % in
    // the crack events under a planet; the rest is the train's free
    // vibration after an event, which outlasts the 5-cycle event window.
    let mut config = preset("wind-testbench");
    config.operating.as_mut().unwrap().duration_s = 0.25;
    let healthy = run(&config);
    let model = sharing_of(&config);
    let model = model.model();
    let z_s = 28.0;
    let t0 = healthy.forces.start_time_s;
    let omega = healthy.kinematics.speed_rad_s(Member::Carrier);
    let pitch = 2.0 * PI / 100.0;
    let psi = |i: usize, t: f64| healthy.ring.train.planet_angles_rad()[i] + omega * (t0 + t);
    // choose the cracked sun tooth so that planet 3 meshes with it while
    // it passes gauge 14 (at t ≈ 0.126 s)
    let gauge_angle = |tooth: usize| 2.0 * PI * (tooth as f64 - 0.5) / 100.0;
    let passage = ((gauge_angle(14) - psi(3, 0.0)).rem_euclid(2.0 * PI)) / omega;
    let cracked_tooth = model
        .sun_planet_phase(3, t0 + passage)
        .floor()
        .rem_euclid(z_s);
    let mut cracked_config = config.clone();
    cracked_config.crack = Some(CrackConfig {
        tooth: cracked_tooth as usize + 1,
        ..CrackConfig::new(CrackedGear::Sun, 3.0)
    });
    let cracked = run(&cracked_config);
    for tooth in [14, 1] {
        let (h, c) = (gauge_row(&healthy, tooth), gauge_row(&cracked, tooth));
        let gauge = gauge_angle(tooth);
        // strict windows: a planet meshing with the cracked tooth (or up to 3
        // mesh cycles after) is over the gauge; crack-event windows: the
        // cracked tooth meshes with any planet while any planet is over it
        let (mut inside, mut outside): (f64, f64) = (0.0, 0.0);
        let mut outside_events: f64 = 0.0;
        let (mut energy, mut energy_in_events, mut energy_strict) = (0.0, 0.0, 0.0);
        for (n, t) in cracked.strain.time_s.iter().enumerate() {
            let meshing = |i: usize| {
                (model.sun_planet_phase(i, t0 + t) - cracked_tooth).rem_euclid(z_s) < 5.0
            };
            let near = |i: usize| {
                let d = (psi(i, *t) - gauge).rem_euclid(2.0 * PI);
                d.min(2.0 * PI - d) < 6.0 * pitch
            };
            let d = (c[n] - h[n]).abs();
            energy += d * d;
            if (0..4).any(|i| meshing(i) && near(i)) {
                inside = inside.max(d);
                energy_strict += d * d;
            } else {
                outside = outside.max(d);
            }
            if (0..4).any(meshing) && (0..4).any(near) {
                energy_in_events += d * d;
            } else {
                outside_events = outside_events.max(d);
            }
        }
        eprintln!(
            "tooth {tooth}: difference {:.2} µε inside the windows, {:.2} µε outside; {:.2} µε outside every crack event under a planet",
            inside * 1e6,
            outside * 1e6,
            outside_events * 1e6
        );
        eprintln!(
            "tooth {tooth}: {:.1} % of the difference's energy in the strict windows, {:.1} % in the crack events under a planet",
            100.0 * energy_strict / energy,
            100.0 * energy_in_events / energy
        );
        if tooth == 14 {
            assert!(outside < inside, "tooth {tooth}: {outside} vs {inside}");
            assert!(
                outside_events < 0.3 * inside,
                "tooth {tooth}: {outside_events} vs {inside}"
            );
            assert!(energy_strict > 0.7 * energy && energy_in_events > 0.9 * energy);
        }
    }
}

fn ring_cracked(depth_mm: f64) -> RunOutcome {
    let mut config = preset("wind-testbench");
    config.operating.as_mut().unwrap().duration_s = 0.12;
    config.crack = (depth_mm > 0.0).then(|| CrackConfig {
        tooth: 6,
        side: FlankSide::Right,
        ..CrackConfig::new(CrackedGear::Ring, depth_mm)
    });
    run(&config)
}

#[test]
fn ring_crack_changes_its_root_strain_with_or_without_a_planet_and_lowers_the_amplitude() {
    // Seed paper, Sec. 6.2 and Fig. 27. The crack on the right fillet of
    // ring tooth 6 opens into the root space of gauge 5 (between teeth 5 and 6).
    let healthy = ring_cracked(0.0);
    let amplitude = |o: &RunOutcome| {
        let e = gauge_row(o, 5);
        (e.iter().fold(f64::MIN, |a, &b| a.max(b)) - e.iter().fold(f64::MAX, |a, &b| a.min(b)))
            * 1e6
    };
    let shallow = ring_cracked(2.0);
    let deep = ring_cracked(4.0);
    let (a0, a2, a4) = (amplitude(&healthy), amplitude(&shallow), amplitude(&deep));
    eprintln!(
        "tension-compression amplitude at the cracked root: healthy {a0:.1} µε, 2 mm {a2:.1} µε, 4 mm {a4:.1} µε"
    );
    assert!(a2 < a0 && a4 < a2, "{a0} {a2} {a4}");
    // with and without a planet over the cracked root the strain differs
    let pitch = 2.0 * PI / 100.0;
    let (h, c) = (gauge_row(&healthy, 5), gauge_row(&deep, 5));
    let (mut near, mut far) = (Vec::new(), Vec::new());
    for (n, t) in healthy.strain.time_s.iter().enumerate() {
        let d = c[n] - h[n];
        if nearest_planet_rad(&healthy, 5, *t) < 4.0 * pitch {
            near.push(d);
        } else {
            far.push(d);
        }
    }
    let (near_rms, far_rms) = (rms(near.into_iter()), rms(far.into_iter()));
    let far_healthy = rms(healthy
        .strain
        .time_s
        .iter()
        .zip(h)
        .filter(|(t, _)| nearest_planet_rad(&healthy, 5, **t) >= 4.0 * pitch)
        .map(|(_, v)| *v));
    eprintln!(
        "difference RMS: planet near {:.2} µε, far {:.2} µε (healthy far RMS {:.2} µε)",
        near_rms * 1e6,
        far_rms * 1e6,
        far_healthy * 1e6
    );
    assert!(
        near_rms > 0.0 && far_rms > 0.05 * far_healthy,
        "{near_rms} {far_rms} {far_healthy}"
    );
}

#[test]
fn experimental_condition_gives_tens_of_microstrain() {
    // Seed paper, Sec. 5: 29 µε simulated, 26 µε measured maximum tensile
    // root strain at 52.2 r/min and 59 N·m; gauges on teeth 1–25.
    let mut config = preset("wind-testbench-experiment");
    config.sensor.gauges = GaugeSelection::Teeth((1..=25).collect());
    let kinematics = kinematics_of(&config);
    config.operating.as_mut().unwrap().duration_s = 1.05 / kinematics.frequencies().planet_pass;
    let outcome = Pipeline::default().run(&config, &no_progress).unwrap();
    let (tooth, max) = outcome
        .strain
        .gauge_teeth
        .iter()
        .zip(&outcome.strain.strain)
        .map(|(t, e)| (*t, e.iter().fold(f64::MIN, |a, &b| a.max(b)) * 1e6))
        .fold((0, f64::MIN), |a, b| if b.1 > a.1 { b } else { a });
    eprintln!("max tensile {max:.1} µε at tooth {tooth} (paper: 29 simulated, 26 measured)");
    assert!((10.0..=100.0).contains(&max), "{max} µε");
}

#[test]
fn gauge_list_changes_reuse_the_dynamics_and_the_ring_modes_in_memory_and_on_disk() {
    let dir = tempfile::tempdir().unwrap();
    let cache = DiskCache::new(dir.path());
    let mut config = preset("wind-testbench");
    config.operating.as_mut().unwrap().duration_s = 0.01;
    let mut first = Pipeline::with_disk_cache(cache.clone());
    let a = first.run(&config, &no_progress).unwrap();
    assert_eq!(a.dynamics_source, DynamicsSource::Computed);
    let stored: EigenPairs = cache
        .load(modes_key(&config))
        .expect("the modes are stored");
    assert_eq!(stored, a.ring.modes);
    config.sensor.gauges = GaugeSelection::Teeth(vec![1, 5, 11]);
    let b = first.run(&config, &no_progress).unwrap();
    assert_eq!(b.dynamics_source, DynamicsSource::MemoryCache);
    assert_eq!(first.cache_hits().0, 1);
    assert_eq!(b.timings.dynamics, 0.0);
    let mut second = Pipeline::with_disk_cache(cache.clone());
    let c = second.run(&config, &no_progress).unwrap();
    assert_eq!(c.dynamics_source, DynamicsSource::DiskCache);
    assert_eq!(c.forces, a.forces, "the disk cache gives the same bits");
    assert_eq!(c.strain.strain, b.strain.strain);
    // the cached modes give the bits of a run that solves for them itself
    let fresh = Pipeline::default().run(&config, &no_progress).unwrap();
    assert_eq!(strain_bits(&fresh.strain), strain_bits(&c.strain));
    // and they are what a run reads: a stored record changed on purpose
    // comes back in the next ring side
    let mut altered = stored.clone();
    altered.eigenvalues.iter_mut().for_each(|l| *l *= 4.0);
    cache.store(modes_key(&config), &altered).unwrap();
    config.sensor.gauges = GaugeSelection::Teeth(vec![2]);
    let d = Pipeline::with_disk_cache(cache)
        .run(&config, &no_progress)
        .unwrap();
    assert_eq!(d.ring.modes.eigenvalues, altered.eigenvalues);
}

/// The strain histories of `run` as bits, so that equal means bit-identical.
fn strain_bits(run: &StrainRun) -> Vec<Vec<u64>> {
    run.strain
        .iter()
        .map(|row| row.iter().map(|v| v.to_bits()).collect())
        .collect()
}

#[test]
fn another_speed_and_torque_reuse_the_ring_side_and_match_a_fresh_build() {
    // The ring side does not depend on the operating point: a run at a
    // second speed and torque takes the ring side of the first from the cache
    // (the same allocation, no ring-modes time) and gives the same bits as
    // a fresh pipeline that builds its own ring at that operating point.
    let mut config = preset("wind-testbench");
    config.operating.as_mut().unwrap().duration_s = 0.01;
    let mut other = config.clone();
    let operating = other.operating.as_mut().unwrap();
    operating.input_speed_rpm = 750.0;
    operating.input_torque_nm *= 0.6;
    let (first, reused, hits) = {
        let mut shared = pipeline();
        let first = shared.run(&config, &no_progress).unwrap();
        let hits_before = shared.cache_hits().1;
        let reused = shared.run(&other, &no_progress).unwrap();
        (first, reused, shared.cache_hits().1 - hits_before)
    };
    assert!(Arc::ptr_eq(&first.ring, &reused.ring));
    assert_eq!(hits, 1);
    assert_eq!(reused.timings.ring_modes, 0.0);
    assert_ne!(reused.strain.mesh_period_s, first.strain.mesh_period_s);
    let fresh = Pipeline::default().run(&other, &no_progress).unwrap();
    assert!(!Arc::ptr_eq(&fresh.ring, &reused.ring));
    assert!(fresh.timings.ring_modes > 0.0);
    assert_eq!(fresh.strain.time_s, reused.strain.time_s);
    assert_eq!(strain_bits(&fresh.strain), strain_bits(&reused.strain));
}

#[test]
fn the_reverse_rotation_sense_builds_a_ring_side_for_the_other_flank() {
    // Rule of `loaded_flank`: planets going round clockwise load the flank
    // facing −θ. A validated configuration cannot turn backwards (speeds
    // are > 0), so the reverse kinematics come from the same gearbox at a
    // negative input speed: the pipeline must build a second setup for the
    // right flank (not reuse the left-flank one), reuse that one the next
    // time, and give the strain of a setup built on its own.
    let mut config = preset("wind-testbench");
    config.operating.as_mut().unwrap().duration_s = 0.01;
    let forward = kinematics_of(&config);
    let mut reverse_config = config.clone();
    reverse_config.operating.as_mut().unwrap().input_speed_rpm *= -1.0;
    let reverse = kinematics_of(&reverse_config);
    assert!(reverse.speed_rad_s(Member::Carrier) < 0.0);
    let mut shared = pipeline();
    let left = shared
        .ring_side(&config, &forward, &mut StageTimings::default())
        .unwrap();
    let mut timings = StageTimings::default();
    let right = shared
        .ring_side(&reverse_config, &reverse, &mut timings)
        .unwrap();
    assert_eq!(left.contact_geometry.flank(), FlankSide::Left);
    assert_eq!(right.contact_geometry.flank(), FlankSide::Right);
    assert!(!Arc::ptr_eq(&left, &right));
    assert!(timings.ring_modes > 0.0, "the right-flank setup is built");
    let again = shared
        .ring_side(&reverse_config, &reverse, &mut StageTimings::default())
        .unwrap();
    drop(shared);
    assert!(Arc::ptr_eq(&right, &again));
    // the contacts of the reverse sense lie on the right flanks
    let contacts = right.contacts(&reverse, 0, 0.0);
    assert!(!contacts.is_empty());
    let fresh = RingSide::build(&reverse_config, FlankSide::Right, None).unwrap();
    assert_eq!(fresh.contact_geometry.flank(), FlankSide::Right);
    assert_eq!(fresh.contacts(&reverse, 0, 0.0), contacts);
    let sharing = sharing_of(&reverse_config);
    let forces = forces::constant_forces(
        forces::quasi_static_force_n(&config).unwrap(),
        right.train.planets(),
    );
    let strain = |setup: &RingSide| {
        root_strain(
            setup,
            &reverse,
            &forces,
            &sharing,
            &reverse_config,
            &no_progress,
        )
        .unwrap()
    };
    let (cached, built) = (strain(&right), strain(&fresh));
    assert!(cached.strain.iter().flatten().any(|v| v.abs() > 1e-6));
    assert_eq!(strain_bits(&cached), strain_bits(&built));
    let forward_strain = root_strain(
        &left,
        &forward,
        &forces,
        &sharing_of(&config),
        &config,
        &no_progress,
    )
    .unwrap();
    assert_ne!(strain_bits(&forward_strain), strain_bits(&cached));
}

#[test]
fn a_driving_carrier_is_refused_by_the_run() {
    let mut config = preset("wind-testbench");
    config.gearbox.as_mut().unwrap().input_member = crate::config::Member::Carrier;
    let err = Pipeline::default()
        .run(&config, &no_progress)
        .unwrap_err()
        .to_string();
    assert!(err.contains("gearbox.input_member"), "{err}");
}

#[test]
fn a_run_too_large_for_memory_is_refused_before_anything_is_built() {
    // 0.3.0 aborted on "memory allocation of 3528000168 bytes failed"
    // (SIGABRT) for 2000 s with one gauge: 2000 s · 218.75 Hz · 40 steps
    // = 17.5 M samples, over 4 GiB of response.
    let mut config = preset("wind-testbench");
    config.sensor.gauges = GaugeSelection::Teeth(vec![1]);
    config.operating.as_mut().unwrap().duration_s = 2000.0;
    let err = Pipeline::default()
        .run(&config, &no_progress)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("operating.duration_s") && err.contains("GiB"),
        "{err}"
    );
}
