//! The plant's per-link and per-joint parameters, each declared once: its
//! FMU name, unit, meaning and the model field it sets. The variable table,
//! get/set, the FMU state and the robot-file reader all go through these
//! tables.

use flexjoint_dynamics::spatial::{Drive, Inertial};
use flexjoint_dynamics::Link;

/// One per-link (or per-joint) parameter: `name[i]` sets `field` of entry i.
pub struct Param<L> {
    /// The FMU variable's name without the index, e.g. `"K"`.
    pub name: &'static str,
    pub unit: &'static str,
    /// What it is (the variable's description, before ", link i").
    pub what: &'static str,
    /// The field of the model's entry it designates.
    pub field: fn(&mut L) -> &mut f64,
}

impl<L> Param<L> {
    /// The value of this parameter in `entry`.
    pub fn get(&self, entry: &L) -> f64
    where
        L: Clone,
    {
        let mut e = entry.clone();
        *(self.field)(&mut e)
    }
}

/// The planar chain's link parameters, in the contract's order.
pub const LINK: [Param<Link>; 9] = [
    Param {
        name: "m",
        unit: "kg",
        what: "link mass",
        field: |l| &mut l.m,
    },
    Param {
        name: "l",
        unit: "m",
        what: "link length, joint i to joint i+1",
        field: |l| &mut l.l,
    },
    Param {
        name: "lc",
        unit: "m",
        what: "joint i to the link's centre of mass",
        field: |l| &mut l.lc,
    },
    Param {
        name: "I",
        unit: "kg.m2",
        what: "link inertia about its centre of mass",
        field: |l| &mut l.inertia,
    },
    Param {
        name: "K",
        unit: "N.m/rad",
        what: "joint stiffness",
        field: |l| &mut l.k,
    },
    Param {
        name: "J",
        unit: "kg.m2",
        what: "motor inertia (link side)",
        field: |l| &mut l.j,
    },
    Param {
        name: "B",
        unit: "N.m.s/rad",
        what: "motor-side viscous damping",
        field: |l| &mut l.b,
    },
    Param {
        name: "Fv",
        unit: "N.m.s/rad",
        what: "link-side viscous friction",
        field: |l| &mut l.fv,
    },
    Param {
        name: "Fc",
        unit: "N.m",
        what: "link-side Coulomb friction (smoothed by tanh(dq/coulomb_velocity))",
        field: |l| &mut l.fc,
    },
];

/// The flexible-joint drive of a spatial arm's joint (the same quantities
/// as the planar chain's last five).
pub const DRIVE: [Param<Drive>; 5] = [
    Param {
        name: "K",
        unit: "N.m/rad",
        what: "joint stiffness",
        field: |d| &mut d.k,
    },
    Param {
        name: "J",
        unit: "kg.m2",
        what: "motor inertia (link side)",
        field: |d| &mut d.j,
    },
    Param {
        name: "B",
        unit: "N.m.s/rad",
        what: "motor-side viscous damping",
        field: |d| &mut d.b,
    },
    Param {
        name: "Fv",
        unit: "N.m.s/rad",
        what: "link-side viscous friction",
        field: |d| &mut d.fv,
    },
    Param {
        name: "Fc",
        unit: "N.m",
        what: "link-side Coulomb friction (smoothed by tanh(dq/coulomb_velocity))",
        field: |d| &mut d.fc,
    },
];

/// The inertial parameters of a spatial arm's link (start values from the
/// URDF), in the link's frame.
pub const INERTIAL: [Param<Inertial>; 10] = [
    Param {
        name: "m",
        unit: "kg",
        what: "link mass",
        field: |l| &mut l.m,
    },
    Param {
        name: "com_x",
        unit: "m",
        what: "centre of mass, x in the link frame",
        field: |l| &mut l.com[0],
    },
    Param {
        name: "com_y",
        unit: "m",
        what: "centre of mass, y in the link frame",
        field: |l| &mut l.com[1],
    },
    Param {
        name: "com_z",
        unit: "m",
        what: "centre of mass, z in the link frame",
        field: |l| &mut l.com[2],
    },
    Param {
        name: "Ixx",
        unit: "kg.m2",
        what: "inertia about the centre of mass, xx (link-frame axes)",
        field: |l| &mut l.inertia[0],
    },
    Param {
        name: "Ixy",
        unit: "kg.m2",
        what: "inertia about the centre of mass, xy (link-frame axes)",
        field: |l| &mut l.inertia[1],
    },
    Param {
        name: "Ixz",
        unit: "kg.m2",
        what: "inertia about the centre of mass, xz (link-frame axes)",
        field: |l| &mut l.inertia[2],
    },
    Param {
        name: "Iyy",
        unit: "kg.m2",
        what: "inertia about the centre of mass, yy (link-frame axes)",
        field: |l| &mut l.inertia[3],
    },
    Param {
        name: "Iyz",
        unit: "kg.m2",
        what: "inertia about the centre of mass, yz (link-frame axes)",
        field: |l| &mut l.inertia[4],
    },
    Param {
        name: "Izz",
        unit: "kg.m2",
        what: "inertia about the centre of mass, zz (link-frame axes)",
        field: |l| &mut l.inertia[5],
    },
];
