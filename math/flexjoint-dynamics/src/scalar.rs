//! A minimal scalar abstraction (f64 and forward-mode dual numbers) so that the
//! composite-rigid-body algorithm can be differentiated exactly for the
//! Christoffel-symbol Coriolis matrix, plus the planar spatial-algebra helpers
//! shared by the non-hot-path algorithms.

use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

/// The scalars the dynamics algorithms run on: `f64`, or the forward-mode
/// [`Dual`] so that the same code gives exact directional derivatives.
pub trait Scalar:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + std::fmt::Debug
{
    fn cst(x: f64) -> Self;
    fn sin_cos(self) -> (Self, Self);
    fn tanh(self) -> Self;
    /// The value (real part).
    fn re(self) -> f64;
}

impl Scalar for f64 {
    #[inline(always)]
    fn cst(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        f64::sin_cos(self)
    }
    #[inline(always)]
    fn tanh(self) -> Self {
        f64::tanh(self)
    }
    #[inline(always)]
    fn re(self) -> f64 {
        self
    }
}

/// `+=` and `-=` of a scalar type from its `+` and `-`.
macro_rules! assign_from_binary_ops {
    ($t:ty) => {
        impl AddAssign for $t {
            #[inline]
            fn add_assign(&mut self, o: $t) {
                *self = *self + o;
            }
        }
        impl SubAssign for $t {
            #[inline]
            fn sub_assign(&mut self, o: $t) {
                *self = *self - o;
            }
        }
    };
}

/// Dual number `re + du * eps`, `eps^2 = 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Dual {
    pub re: f64,
    pub du: f64,
}

impl Add for Dual {
    type Output = Dual;
    #[inline]
    fn add(self, o: Dual) -> Dual {
        Dual {
            re: self.re + o.re,
            du: self.du + o.du,
        }
    }
}
impl Sub for Dual {
    type Output = Dual;
    #[inline]
    fn sub(self, o: Dual) -> Dual {
        Dual {
            re: self.re - o.re,
            du: self.du - o.du,
        }
    }
}
impl Mul for Dual {
    type Output = Dual;
    #[inline]
    fn mul(self, o: Dual) -> Dual {
        Dual {
            re: self.re * o.re,
            du: self.re * o.du + self.du * o.re,
        }
    }
}
impl Neg for Dual {
    type Output = Dual;
    #[inline]
    fn neg(self) -> Dual {
        Dual {
            re: -self.re,
            du: -self.du,
        }
    }
}
impl Div for Dual {
    type Output = Dual;
    #[inline]
    fn div(self, o: Dual) -> Dual {
        let re = self.re / o.re;
        Dual {
            re,
            du: (self.du - re * o.du) / o.re,
        }
    }
}
assign_from_binary_ops!(Dual);
impl Scalar for Dual {
    #[inline]
    fn cst(x: f64) -> Self {
        Dual { re: x, du: 0.0 }
    }
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = self.re.sin_cos();
        (
            Dual {
                re: s,
                du: c * self.du,
            },
            Dual {
                re: c,
                du: -s * self.du,
            },
        )
    }
    #[inline]
    fn tanh(self) -> Self {
        let t = self.re.tanh();
        Dual {
            re: t,
            du: (1.0 - t * t) * self.du,
        }
    }
    #[inline]
    fn re(self) -> f64 {
        self.re
    }
}

/// A quantity along a path with its first two time derivatives,
/// `[x, x', x'']`: the arithmetic of second-order Taylor series, so that an
/// algorithm run on such values gives its result's exact time derivatives
/// along the path (product rule `(ab)'' = a'' b + 2 a' b' + a b''`, and so on).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Jet2(pub [f64; 3]);

impl Add for Jet2 {
    type Output = Jet2;
    #[inline]
    fn add(self, o: Jet2) -> Jet2 {
        let [a, b] = [self.0, o.0];
        Jet2([a[0] + b[0], a[1] + b[1], a[2] + b[2]])
    }
}
impl Sub for Jet2 {
    type Output = Jet2;
    #[inline]
    fn sub(self, o: Jet2) -> Jet2 {
        let [a, b] = [self.0, o.0];
        Jet2([a[0] - b[0], a[1] - b[1], a[2] - b[2]])
    }
}
impl Mul for Jet2 {
    type Output = Jet2;
    #[inline]
    fn mul(self, o: Jet2) -> Jet2 {
        let [a, b] = [self.0, o.0];
        Jet2([
            a[0] * b[0],
            a[1] * b[0] + a[0] * b[1],
            a[2] * b[0] + 2.0 * a[1] * b[1] + a[0] * b[2],
        ])
    }
}
impl Div for Jet2 {
    type Output = Jet2;
    #[inline]
    fn div(self, o: Jet2) -> Jet2 {
        // c = a / b from a = c b differentiated twice.
        let [a, b] = [self.0, o.0];
        let c0 = a[0] / b[0];
        let c1 = (a[1] - c0 * b[1]) / b[0];
        let c2 = (a[2] - 2.0 * c1 * b[1] - c0 * b[2]) / b[0];
        Jet2([c0, c1, c2])
    }
}
impl Neg for Jet2 {
    type Output = Jet2;
    #[inline]
    fn neg(self) -> Jet2 {
        Jet2(self.0.map(|x| -x))
    }
}
assign_from_binary_ops!(Jet2);
impl Scalar for Jet2 {
    #[inline]
    fn cst(x: f64) -> Self {
        Jet2([x, 0.0, 0.0])
    }
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        let [x, dx, ddx] = self.0;
        let (s, c) = x.sin_cos();
        (
            Jet2([s, c * dx, c * ddx - s * dx * dx]),
            Jet2([c, -s * dx, -s * ddx - c * dx * dx]),
        )
    }
    #[inline]
    fn tanh(self) -> Self {
        let [x, dx, ddx] = self.0;
        let t = x.tanh();
        let d = 1.0 - t * t;
        Jet2([t, d * dx, d * ddx - 2.0 * t * d * dx * dx])
    }
    #[inline]
    fn re(self) -> f64 {
        self.0[0]
    }
}

/// Planar spatial transform from the parent frame (i-1) to the frame of link i:
/// a translation by `(rx, 0)` along the parent link (`rx = l_{i-1}`, 0 for the
/// first link) followed by a rotation by the joint angle (sine `s`, cosine `c`).
///
/// Motion vectors are `[w, vx, vy]`, force vectors `[n, fx, fy]`, both in link
/// coordinates whose x axis runs along the link from joint i towards joint i+1.
#[derive(Clone, Copy)]
pub(crate) struct PlanarX<T> {
    pub s: T,
    pub c: T,
    pub rx: T,
}

impl<T: Scalar> PlanarX<T> {
    /// `X v`: motion vector from parent to child coordinates.
    #[inline(always)]
    pub fn motion(&self, v: [T; 3]) -> [T; 3] {
        let (s, c) = (self.s, self.c);
        let p = s * self.rx;
        let t = c * self.rx;
        [
            v[0],
            p * v[0] + c * v[1] + s * v[2],
            t * v[0] - s * v[1] + c * v[2],
        ]
    }

    /// `X^T f`: force vector from child to parent coordinates.
    #[inline(always)]
    pub fn force_to_parent(&self, f: [T; 3]) -> [T; 3] {
        let (s, c) = (self.s, self.c);
        let p = s * self.rx;
        let t = c * self.rx;
        [
            f[0] + p * f[1] + t * f[2],
            c * f[1] - s * f[2],
            s * f[1] + c * f[2],
        ]
    }

    /// `X^T I X`: (symmetric) inertia from child to parent coordinates.
    pub fn inertia_to_parent(&self, m: &[[T; 3]; 3]) -> [[T; 3]; 3] {
        // A = X^T I column by column; then row r of A X is X^T applied to row r of A.
        let cols = [
            self.force_to_parent([m[0][0], m[1][0], m[2][0]]),
            self.force_to_parent([m[0][1], m[1][1], m[2][1]]),
            self.force_to_parent([m[0][2], m[1][2], m[2][2]]),
        ];
        let mut out = [[T::cst(0.0); 3]; 3];
        for (r, row) in out.iter_mut().enumerate() {
            *row = self.force_to_parent([cols[0][r], cols[1][r], cols[2][r]]);
        }
        out
    }
}

/// Spatial inertia of link i about joint i in link coordinates (centre of mass
/// at `(lc, 0)`): `[[I + m lc^2, 0, m lc], [0, m, 0], [m lc, 0, m]]`.
pub(crate) fn link_inertia<T: Scalar>(m: f64, lc: f64, inertia: f64) -> [[T; 3]; 3] {
    let z = T::cst(0.0);
    let io = T::cst(inertia + m * lc * lc);
    let mlc = T::cst(m * lc);
    let mm = T::cst(m);
    [[io, z, mlc], [z, mm, z], [mlc, z, mm]]
}

#[inline(always)]
pub(crate) fn mat_vec<T: Scalar>(m: &[[T; 3]; 3], v: [T; 3]) -> [T; 3] {
    [
        m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
        m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
        m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2],
    ]
}

/// Planar motion cross product `v x m`.
#[inline(always)]
pub(crate) fn cross_motion<T: Scalar>(v: [T; 3], m: [T; 3]) -> [T; 3] {
    [
        T::cst(0.0),
        v[2] * m[0] - v[0] * m[2],
        v[0] * m[1] - v[1] * m[0],
    ]
}

/// Planar force cross product `v x* f`.
#[inline(always)]
pub(crate) fn cross_force<T: Scalar>(v: [T; 3], f: [T; 3]) -> [T; 3] {
    [v[1] * f[2] - v[2] * f[1], -(v[0] * f[2]), v[0] * f[1]]
}
