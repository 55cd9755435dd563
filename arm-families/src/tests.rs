use super::*;
use flexjoint_dynamics::spatial::spatial_gravity;

#[test]
fn an_arm_is_a_function_of_its_seed() {
    assert_eq!(generate(42, 1.0), generate(42, 1.0));
    assert_ne!(generate(42, 1.0).urdf, generate(43, 1.0).urdf);
}

/// Every arm of both families, with and without each standard payload, is
/// read and accepted by the plant's robot-file reader, with the joint count
/// and the payload the generator meant; the validation family spans every
/// joint count and both kinds of axes.
#[test]
fn every_arm_of_both_families_is_a_valid_robot_file() {
    for family in [Family::Tuning, Family::Validation] {
        for payload in [0.0].into_iter().chain(PAYLOADS) {
            let mut counts = [0usize; 8];
            for arm in family.arms(payload) {
                let robot = arm.check().unwrap_or_else(|e| panic!("{e}"));
                assert_eq!(robot.n(), arm.n);
                assert!((2..=7).contains(&arm.n));
                assert_eq!(robot.payload.m, payload, "{}", arm.id);
                let q0 = arm.start_angles();
                assert!(q0.len() == arm.n && q0.iter().all(|q| q.abs() <= 1.0));
                counts[arm.n] += 1;
            }
            if family == Family::Validation {
                assert!(
                    counts[2..].iter().all(|&c| c > 0),
                    "joint counts {counts:?}"
                );
            }
        }
    }
    let axes: Vec<bool> = Family::Validation
        .arms(0.0)
        .iter()
        .flat_map(|a| a.check().unwrap().joints)
        .map(|j| j.axis.iter().filter(|x| x.abs() == 1.0).count() == 1)
        .collect();
    assert!(axes.iter().any(|&c| c) && axes.iter().any(|&c| !c));
}

/// The sizing rule's bound holds: at random configurations each joint's
/// gravity torque (with the payload) stays within its drive's limit torque
/// T2, unless the largest size was needed.
#[test]
fn every_drive_holds_its_static_gravity_torque() {
    let mut rng = Rng(9);
    for payload in [0.0, 2.0] {
        for arm in Family::Validation.arms(payload) {
            let robot = arm.check().unwrap();
            for _ in 0..20 {
                let q: Vec<f64> = (0..arm.n).map(|_| rng.range(-3.2, 3.2)).collect();
                let g = spatial_gravity(&robot, &q);
                for (i, d) in arm.drives.iter().enumerate() {
                    let largest = *d == CATALOGUE[CATALOGUE.len() - 1];
                    assert!(
                        largest || g[i].abs() <= d.t2,
                        "{} joint {}: |G| = {} > T2 = {} of {}",
                        arm.id,
                        i + 1,
                        g[i].abs(),
                        d.t2,
                        d.name
                    );
                }
            }
            // The robot file carries each drive's K1, J and B.
            for (d, c) in robot.drives.iter().zip(&arm.drives) {
                assert_eq!((d.k, d.j, d.b), (c.k1, c.j, c.b), "{}", arm.id);
            }
        }
    }
}

#[test]
fn the_catalogue_is_ordered_and_physical() {
    for w in CATALOGUE.windows(2) {
        assert!(w[0].t2 < w[1].t2 && w[0].k1 < w[1].k1 && w[0].j <= w[1].j);
    }
    for d in CATALOGUE {
        assert!(
            d.k1 < d.k2 && d.t1 < d.t2 && d.j > 0.0 && d.b >= 0.0,
            "{}",
            d.name
        );
    }
}

#[test]
fn written_files_are_what_the_bundler_reads() {
    let dir = std::env::temp_dir().join(format!("arm-families-test-{}", std::process::id()));
    let arm = &Family::Tuning.arms(1.0)[0];
    let toml = arm.write(&dir).unwrap();
    let file = RobotFile::parse(&std::fs::read_to_string(&toml).unwrap()).unwrap();
    let urdf = dir.join(file.urdf.as_deref().unwrap());
    let robot = file
        .spatial(&std::fs::read_to_string(urdf).unwrap())
        .unwrap();
    assert_eq!(robot, arm.check().unwrap());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_four_families_are_declared_disjoint_and_large_enough() {
    let ds = [
        Family::Tuning.declaration(),
        Family::Validation.declaration(),
        PlanarFamily::Tuning.declaration(),
        PlanarFamily::Validation.declaration(),
    ];
    for (a, da) in ds.iter().enumerate() {
        for db in &ds[a + 1..] {
            let (ra, rb) = (
                da.first_seed..da.first_seed + da.count,
                db.first_seed..db.first_seed + db.count,
            );
            assert!(
                ra.end <= rb.start || rb.end <= ra.start,
                "{ra:?} and {rb:?} overlap"
            );
            assert_ne!(da.id_prefix, db.id_prefix);
        }
    }
    assert!(
        ds[1].count >= 40,
        "the validation family has {} arms",
        ds[1].count
    );
    assert!(ds[0].count >= 1 && ds[2].count >= 1 && ds[3].count >= 20);
}

/// Every chain of both planar families is a valid robot file of 2-4 links
/// within the declared ranges, each joint count present; held straight out
/// (q_1 = pi/2, the others 0) its first joint's gravity torque, from the
/// dynamics crate, is within the declared share of the torque limit; and a
/// chain is a function of its seed.
#[test]
fn every_planar_chain_is_a_valid_robot_file_within_its_ranges() {
    for family in [PlanarFamily::Tuning, PlanarFamily::Validation] {
        let mut counts = [0usize; 5];
        for chain in family.chains() {
            let robot = chain.check().unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(robot.n(), chain.n);
            assert!((2..=4).contains(&chain.n), "{}", chain.id);
            counts[chain.n] += 1;
            for l in &robot.links {
                assert!((STIFFNESS.0..=STIFFNESS.1).contains(&l.k), "{}", chain.id);
                assert!((MOTOR_INERTIA.0..=MOTOR_INERTIA.1).contains(&l.j));
                assert!((LINK_LENGTH.0..LINK_LENGTH.1).contains(&l.l));
                assert!(l.m > 0.0 && l.m < LINK_MASS.1 && l.fc == 0.0);
                assert!((l.inertia - l.m * l.l * l.l / 12.0).abs() < 1e-12 && l.lc == l.l / 2.0);
            }
            let mut q = vec![0.0; chain.n];
            q[0] = std::f64::consts::FRAC_PI_2;
            let g = flexjoint_dynamics::gravity_vector(&robot, &q);
            assert!(
                g[0].abs() <= GRAVITY_SHARE * PLANAR_U_MAX * (1.0 + 1e-12),
                "{}: {}",
                chain.id,
                g[0]
            );
            assert_eq!(generate_planar_named(&chain.id, chain.seed), chain);
        }
        assert!(
            counts[2..].iter().all(|&c| c > 0),
            "joint counts {counts:?}"
        );
    }
}
