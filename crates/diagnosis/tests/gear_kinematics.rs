//! The diagnosis crate's base frequencies against a second implementation
//! in the code base: `epicyclic_gear::Kinematics` (general 2K-H solver for
//! any fixed member).

use epicyclic_diagnosis::{BaseFrequencies, PlanetaryTrain};
use epicyclic_gear::{Kinematics, Member};

#[test]
fn base_frequencies_agree_with_the_gear_crate() {
    for (teeth, planets, sun_rpm) in [
        ([28, 36, 100], 4, 600.0),
        ([28, 36, 100], 4, 52.2),
        ([17, 31, 79], 3, 1450.0),
        ([20, 40, 100], 5, 300.0),
    ] {
        let [zs, zp, zr] = teeth;
        let train = PlanetaryTrain::new(zs, zp, zr, planets).unwrap();
        let ours = BaseFrequencies::new(&train, &train.speeds_fixed_ring(sun_rpm).unwrap());
        let reference =
            Kinematics::new(teeth, planets as usize, Member::Ring, Member::Sun, sun_rpm)
                .unwrap()
                .frequencies();
        let pairs = [
            ("carrier", ours.carrier_hz, reference.carrier),
            ("mesh", ours.mesh_hz, reference.mesh),
            ("planet pass", ours.planet_pass_hz, reference.planet_pass),
            ("f_gs", ours.sun_fault_hz, reference.sun_fault_per_planet),
            ("planet fault", ours.planet_fault_hz, reference.planet_fault),
            ("sun at sensor", ours.sun_at_sensor_hz, reference.sun),
        ];
        for (name, a, b) in pairs {
            assert!(
                (a - b).abs() <= 1e-12 * b.abs(),
                "{teeth:?} {name}: {a} vs {b}"
            );
        }
    }
}

/// The sun-fault cycle in planet passes against the gear crate's
/// Chinese-remainder derivation of the seed paper's Eq. 9
/// (`FaultCycle::any_planet_s`, equally spaced planets).
#[test]
fn sun_fault_cycle_agrees_with_the_gear_crate() {
    for (teeth, planets, passes, classes) in [
        ([28, 36, 100], 4, 7, 4),
        ([17, 31, 79], 3, 17, 1),
        ([20, 40, 100], 5, 5, 4),
    ] {
        let [zs, zp, zr] = teeth;
        let train = PlanetaryTrain::new(zs, zp, zr, planets).unwrap();
        let kinematics =
            Kinematics::new(teeth, planets as usize, Member::Ring, Member::Sun, 600.0).unwrap();
        let angles: Vec<f64> = (0..planets)
            .map(|i| 2.0 * std::f64::consts::PI * f64::from(i) / f64::from(planets))
            .collect();
        let cycle_s = kinematics.fault_cycle(&angles).any_planet_s.unwrap();
        let from_gear = cycle_s * kinematics.frequencies().planet_pass;
        let ours = train.sun_fault_cycle_planet_passes();
        assert!(
            (from_gear - f64::from(ours)).abs() < 1e-9,
            "{teeth:?}: {from_gear} vs {ours}"
        );
        assert_eq!(ours, passes, "{teeth:?}");
        assert_eq!(train.sun_crack_classes(), classes, "{teeth:?}");
    }
}
