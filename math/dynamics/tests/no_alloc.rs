//! `derivatives` and `Rk4::step` must not allocate after construction.
//! A counting global allocator that counts only on the measuring thread
//! (the test harness's own threads may allocate at any time).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

use flexjoint_dynamics::*;

#[path = "../../../bench-support/plant_fixture.rs"]
mod plant_fixture;
use plant_fixture::ConstantTorque;

struct Counting;

static ALLOCS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// Set on the thread whose allocations are counted.
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}

fn count() {
    if COUNTING.with(Cell::get) {
        ALLOCS.fetch_add(1, Ordering::SeqCst);
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        System.realloc(ptr, layout, new_size)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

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
        let before = ALLOCS.load(Ordering::SeqCst);
        COUNTING.with(|c| c.set(true));
        for _ in 0..100 {
            derivatives(&robot, &mut ws, &x, &inp, &mut dx);
            rk.step(&robot, &mut ws, &mut x, &inp, 1e-3);
        }
        COUNTING.with(|c| c.set(false));
        let after = ALLOCS.load(Ordering::SeqCst);
        assert_eq!(after - before, 0, "n={n}: hot path allocated");
        assert!(x.iter().all(|v| v.is_finite()));
    }
}
