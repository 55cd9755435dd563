//! `derivatives` and `Rk4::step` must not allocate after construction.
//! (bench-support/counting_alloc.rs counts the allocations.)

use flexjoint_dynamics::*;

#[path = "../../../bench-support/counting_alloc.rs"]
mod counting_alloc;
#[path = "../../../bench-support/plant_fixture.rs"]
mod plant_fixture;
use counting_alloc::allocations_during;
use plant_fixture::ConstantTorque;

#[test]
fn hot_path_does_not_allocate() {
    for n in [1usize, 2, 7, 32] {
        let mut robot = Robot::two_link_preset();
        let link = robot.links[1];
        robot.links.resize(n, link);
        robot.links[0].fc = 0.3; // exercise the Coulomb branch too
        let mut ws = Workspace::new(n);
        let mut rk = Rk4::new(4 * n);
        let mut x: Vec<f64> = (0..4 * n).map(|i| 0.1 * i as f64).collect();
        let mut dx = vec![0.0; 4 * n];
        let torque = ConstantTorque::new(n, 0.5);
        let inp = torque.inputs();
        let allocated = allocations_during(|| {
            for _ in 0..100 {
                derivatives(&robot, &mut ws, &x, &inp, &mut dx);
                rk.step(&robot, &mut ws, &mut x, &inp, 1e-3);
            }
        });
        assert_eq!(allocated, 0, "n={n}: hot path allocated");
        assert!(x.iter().all(|v| v.is_finite()));
    }
}
