//! Sinusoidal reference trajectory.

/// `q_d(t) = offset + amplitude sin(omega t + phase)` for one joint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SineReference {
    /// Amplitude (rad).
    pub amplitude: f64,
    /// Angular frequency (rad/s).
    pub omega: f64,
    /// Phase (rad).
    pub phase: f64,
    /// Offset (rad).
    pub offset: f64,
}

impl Default for SineReference {
    /// The paper's reference `q_d = sin(2 t)`.
    fn default() -> Self {
        Self {
            amplitude: 1.0,
            omega: 2.0,
            phase: 0.0,
            offset: 0.0,
        }
    }
}

impl SineReference {
    /// Returns `(q_d, q_d', q_d'')` at time `t`.
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        let arg = self.omega * t + self.phase;
        let (s, c) = arg.sin_cos();
        (
            self.offset + self.amplitude * s,
            self.amplitude * self.omega * c,
            -self.amplitude * self.omega * self.omega * s,
        )
    }

    /// Fills per-joint slices for a set of references at time `t`.
    pub fn eval_all(
        refs: &[SineReference],
        t: f64,
        q_d: &mut [f64],
        dq_d: &mut [f64],
        ddq_d: &mut [f64],
    ) {
        for (i, r) in refs.iter().enumerate() {
            let (a, b, c) = r.eval(t);
            q_d[i] = a;
            dq_d[i] = b;
            ddq_d[i] = c;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_and_derivatives() {
        let r = SineReference {
            amplitude: 0.5,
            omega: 2.0,
            phase: 1.0,
            offset: 0.1,
        };
        let t = 0.3;
        let (q, dq, ddq) = r.eval(t);
        assert!((q - (0.1 + 0.5 * (0.6f64 + 1.0).sin())).abs() < 1e-15);
        assert!((dq - (1.0 * (1.6f64).cos())).abs() < 1e-15);
        assert!((ddq + 2.0 * (1.6f64).sin()).abs() < 1e-15);
        // derivative consistency by central differences
        let e = 1e-6;
        let (qp, dqp, _) = r.eval(t + e);
        let (qm, dqm, _) = r.eval(t - e);
        assert!(((qp - qm) / (2.0 * e) - dq).abs() < 1e-8);
        assert!(((dqp - dqm) / (2.0 * e) - ddq).abs() < 1e-8);
    }

    #[test]
    fn default_is_sin_2t() {
        let (q, dq, _) = SineReference::default().eval(0.0);
        assert_eq!((q, dq), (0.0, 2.0));
    }
}
