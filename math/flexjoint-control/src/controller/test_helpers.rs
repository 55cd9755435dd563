//! What the controller's tests and its predictor's share: an independent
//! integration of a joint state and the comparison of two joint states.

/// `steps` classical RK4 steps of `dt` of `x' = f(x)` from `x`.
pub(super) fn rk4_steps(
    f: impl Fn([f64; 4]) -> [f64; 4],
    mut x: [f64; 4],
    dt: f64,
    steps: usize,
) -> [f64; 4] {
    for _ in 0..steps {
        let add = |a: [f64; 4], b: [f64; 4], s: f64| std::array::from_fn(|m| a[m] + s * b[m]);
        let k1 = f(x);
        let k2 = f(add(x, k1, dt / 2.0));
        let k3 = f(add(x, k2, dt / 2.0));
        let k4 = f(add(x, k3, dt));
        x = std::array::from_fn(|m| x[m] + dt / 6.0 * (k1[m] + 2.0 * k2[m] + 2.0 * k3[m] + k4[m]));
    }
    x
}

/// Each component of the joint state `got` within `tol (1 + |want|)` of
/// `want`'s; `what` names the case in a failure.
pub(super) fn assert_state_near(got: &[f64], want: &[f64; 4], tol: f64, what: &str) {
    for m in 0..4 {
        assert!(
            (got[m] - want[m]).abs() < tol * (1.0 + want[m].abs()),
            "{what}, component {m}: {} against {}",
            got[m],
            want[m]
        );
    }
}
