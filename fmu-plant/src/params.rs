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

/// Builds a parameter table, one `name unit what => field;` line an entry
/// (`field` a path in the entry, e.g. `com[0]`); `drive` appends the five
/// flexible-joint drive entries, whose fields are named alike in the planar
/// [`Link`] and the spatial [`Drive`].
macro_rules! table {
    (drive; $($entry:tt)*) => {
        table!(
            $($entry)*
            "K" "N.m/rad" "joint stiffness" => k;
            "J" "kg.m2" "motor inertia (link side)" => j;
            "B" "N.m.s/rad" "motor-side viscous damping" => b;
            "Fv" "N.m.s/rad" "link-side viscous friction" => fv;
            "Fc" "N.m" "link-side Coulomb friction (smoothed by tanh(dq/coulomb_velocity))" => fc;
        )
    };
    ($($name:literal $unit:literal $what:literal => $field:ident $([$i:literal])?;)*) => {
        [$(Param { name: $name, unit: $unit, what: $what, field: |e| &mut e.$field$([$i])? }),*]
    };
}

/// The planar chain's link parameters, in the contract's order.
pub const LINK: [Param<Link>; 9] = table!(drive;
    "m" "kg" "link mass" => m;
    "l" "m" "link length, joint i to joint i+1" => l;
    "lc" "m" "joint i to the link's centre of mass" => lc;
    "I" "kg.m2" "link inertia about its centre of mass" => inertia;
);

/// The flexible-joint drive of a spatial arm's joint (the same quantities
/// as the planar chain's last five).
pub const DRIVE: [Param<Drive>; 5] = table!(drive;);

/// The inertial parameters of a spatial arm's link (start values from the
/// URDF), in the link's frame.
pub const INERTIAL: [Param<Inertial>; 10] = table!(
    "m" "kg" "link mass" => m;
    "com_x" "m" "centre of mass, x in the link frame" => com[0];
    "com_y" "m" "centre of mass, y in the link frame" => com[1];
    "com_z" "m" "centre of mass, z in the link frame" => com[2];
    "Ixx" "kg.m2" "inertia about the centre of mass, xx (link-frame axes)" => inertia[0];
    "Ixy" "kg.m2" "inertia about the centre of mass, xy (link-frame axes)" => inertia[1];
    "Ixz" "kg.m2" "inertia about the centre of mass, xz (link-frame axes)" => inertia[2];
    "Iyy" "kg.m2" "inertia about the centre of mass, yy (link-frame axes)" => inertia[3];
    "Iyz" "kg.m2" "inertia about the centre of mass, yz (link-frame axes)" => inertia[4];
    "Izz" "kg.m2" "inertia about the centre of mass, zz (link-frame axes)" => inertia[5];
);
