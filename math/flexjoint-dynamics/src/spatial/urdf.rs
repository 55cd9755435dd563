//! A [`SpatialRobot`]'s kinematics and inertias from URDF (parsed by the
//! `urdf-rs` crate), as URDF loaders do it: revolute and continuous joints
//! move, fixed joints are merged into their parent body, the root link is the
//! fixed base, gravity acts along -z of the root link's frame. Anything the
//! model does not cover is refused with the joint or link named.

use super::algebra::Transform;
use super::model::{check_tensor, Inertial, SpatialJoint};
use super::urdf_xml;
use nalgebra::{Matrix3, Rotation3, Vector3};
use std::collections::HashMap;

/// The part of an arm a URDF fixes: joints (kinematics) and link inertias
/// (their start values), chain order, base first.
#[derive(Debug, Clone, PartialEq)]
pub struct UrdfArm {
    /// The robot's name in the URDF.
    pub name: String,
    pub joints: Vec<SpatialJoint>,
    pub links: Vec<Inertial>,
    /// The root (base) link's name.
    pub base: String,
}

/// A pose `p_parent = R p_child + t`.
#[derive(Clone, Copy)]
struct Pose {
    rot: Matrix3<f64>,
    t: Vector3<f64>,
}

impl Pose {
    fn identity() -> Pose {
        Pose {
            rot: Matrix3::identity(),
            t: Vector3::zeros(),
        }
    }
    fn from_urdf(p: &urdf_rs::Pose) -> Pose {
        let [r, pi, y] = p.rpy.0;
        Pose {
            // URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll), as nalgebra's Euler angles.
            rot: *Rotation3::from_euler_angles(r, pi, y).matrix(),
            t: Vector3::from(p.xyz.0),
        }
    }
    /// `self * child`: the child's pose in self's parent frame.
    fn then(&self, child: &Pose) -> Pose {
        Pose {
            rot: self.rot * child.rot,
            t: self.rot * child.t + self.t,
        }
    }
}

/// Mass, centre of mass and inertia about it, in one frame.
#[derive(Clone, Copy)]
struct Body {
    m: f64,
    c: Vector3<f64>,
    i: Matrix3<f64>,
}

impl Body {
    fn zero() -> Body {
        Body {
            m: 0.0,
            c: Vector3::zeros(),
            i: Matrix3::zeros(),
        }
    }
    /// Sum of two bodies (parallel-axis theorem about the common centre of mass).
    fn merge(&self, o: &Body) -> Body {
        let m = self.m + o.m;
        if m == 0.0 {
            return Body::zero();
        }
        let c = (self.c * self.m + o.c * o.m) / m;
        let shift = |b: &Body| {
            let d = b.c - c;
            b.i + b.m * (Matrix3::identity() * d.dot(&d) - d * d.transpose())
        };
        Body {
            m,
            c,
            i: shift(self) + shift(o),
        }
    }
}

fn fmt_v(v: [f64; 3]) -> String {
    format!("({}, {}, {})", v[0], v[1], v[2])
}

/// The inertial of `link`, checked, in the link's own frame (`None` for a
/// massless frame link without an `<inertial>`).
fn link_body(link: &urdf_rs::Link) -> Result<Option<Body>, String> {
    let inl = &link.inertial;
    let t = &inl.inertia;
    let tensor = [
        [t.ixx, t.ixy, t.ixz],
        [t.ixy, t.iyy, t.iyz],
        [t.ixz, t.iyz, t.izz],
    ];
    let m = inl.mass.value;
    if m == 0.0 && tensor.iter().flatten().all(|x| *x == 0.0) {
        return Ok(None);
    }
    if !(m.is_finite() && m > 0.0) {
        return Err(format!(
            "link {}: mass must be finite and > 0 (got {m})",
            link.name
        ));
    }
    check_tensor(&tensor).map_err(|e| format!("link {}: {e}", link.name))?;
    let pose = Pose::from_urdf(&inl.origin);
    let i = Matrix3::from_fn(|r, c| tensor[r][c]);
    Ok(Some(Body {
        m,
        c: pose.t,
        i: pose.rot * i * pose.rot.transpose(),
    }))
}

/// The largest URDF the reader takes: 4 MiB. A 7-joint arm is about 5 kB
/// and a description with meshes named (not embedded) rarely passes
/// 1 MB; a longer text is refused before it is parsed.
pub const MAX_URDF_BYTES: usize = 4 << 20;

/// Reads a URDF document into the chain of revolute joints it describes.
pub fn arm_from_urdf(text: &str) -> Result<UrdfArm, String> {
    if text.len() > MAX_URDF_BYTES {
        return Err(format!(
            "URDF of {} bytes exceeds the bound of {MAX_URDF_BYTES} bytes",
            text.len()
        ));
    }
    urdf_xml::check(text)?;
    let robot = urdf_rs::read_from_string(text).map_err(|e| format!("not a valid URDF: {e}"))?;
    let links: HashMap<&str, &urdf_rs::Link> =
        robot.links.iter().map(|l| (l.name.as_str(), l)).collect();
    if links.len() != robot.links.len() {
        return Err("two links have the same name".into());
    }
    let mut children: HashMap<&str, Vec<&urdf_rs::Joint>> = HashMap::new();
    let mut has_parent: HashMap<&str, &str> = HashMap::new();
    for j in &robot.joints {
        for end in [&j.parent.link, &j.child.link] {
            if !links.contains_key(end.as_str()) {
                return Err(format!("joint {}: no link named {end}", j.name));
            }
        }
        if let Some(other) = has_parent.insert(&j.child.link, &j.name) {
            return Err(format!(
                "link {} is the child of two joints ({other}, {})",
                j.child.link, j.name
            ));
        }
        children.entry(&j.parent.link).or_default().push(j);
    }
    let roots: Vec<&str> = robot
        .links
        .iter()
        .map(|l| l.name.as_str())
        .filter(|l| !has_parent.contains_key(l))
        .collect();
    let base = match roots.as_slice() {
        [one] => *one,
        [] => return Err("the links form a loop: no root link".into()),
        many => {
            return Err(format!(
                "the URDF has several root links ({}); an arm is one tree",
                many.join(", ")
            ))
        }
    };

    let mut joints: Vec<SpatialJoint> = Vec::new();
    let mut bodies: Vec<Body> = Vec::new();
    // Pose of the current link in the frame of the current moving body (the
    // base before the first revolute joint).
    let mut pose = Pose::identity();
    let mut link = base;
    let mut visited = 0usize;
    loop {
        visited += 1;
        if visited > robot.links.len() {
            return Err("the joints form a loop".into());
        }
        let l = links[link];
        if let Some(b) = link_body(l)? {
            if let Some(body) = bodies.last_mut() {
                let moved = Body {
                    m: b.m,
                    c: pose.rot * b.c + pose.t,
                    i: pose.rot * b.i * pose.rot.transpose(),
                };
                *body = body.merge(&moved);
            }
        }
        let next = children.get(link).map(Vec::as_slice).unwrap_or(&[]);
        let j = match next {
            [] => break,
            [one] => *one,
            many => {
                let names: Vec<&str> = many.iter().map(|j| j.name.as_str()).collect();
                return Err(format!(
                    "link {link} branches into joints {}: only serial chains are supported",
                    names.join(", ")
                ));
            }
        };
        let joint_pose = pose.then(&Pose::from_urdf(&j.origin));
        match j.joint_type {
            urdf_rs::JointType::Fixed => pose = joint_pose,
            urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => {
                let a = Vector3::from(j.axis.xyz.0);
                let norm = a.norm();
                if !(norm.is_finite() && norm > 1e-9) {
                    return Err(format!(
                        "joint {}: axis {} has no direction",
                        j.name,
                        fmt_v(j.axis.xyz.0)
                    ));
                }
                let a = a / norm;
                let e = joint_pose.rot.transpose();
                joints.push(SpatialJoint {
                    name: j.name.clone(),
                    link: j.child.link.clone(),
                    tree: Transform {
                        e: [
                            [e[(0, 0)], e[(0, 1)], e[(0, 2)]],
                            [e[(1, 0)], e[(1, 1)], e[(1, 2)]],
                            [e[(2, 0)], e[(2, 1)], e[(2, 2)]],
                        ],
                        r: [joint_pose.t[0], joint_pose.t[1], joint_pose.t[2]],
                    },
                    axis: [a[0], a[1], a[2]],
                });
                bodies.push(Body::zero());
                pose = Pose::identity();
            }
            ref other => {
                let kind = match other {
                    urdf_rs::JointType::Prismatic => "prismatic",
                    urdf_rs::JointType::Floating => "floating",
                    urdf_rs::JointType::Planar => "planar",
                    _ => "spherical",
                };
                return Err(format!(
                    "joint {}: {kind} joints are not supported (revolute, continuous and fixed are)",
                    j.name
                ));
            }
        }
        link = &j.child.link;
    }
    if joints.is_empty() {
        return Err("the URDF has no revolute or continuous joint".into());
    }
    let mut inertials = Vec::with_capacity(joints.len());
    for (j, b) in joints.iter().zip(&bodies) {
        if b.m <= 0.0 {
            return Err(format!(
                "link {} (moved by joint {}): no <inertial>, the body would be massless",
                j.link, j.name
            ));
        }
        let inertia = [
            b.i[(0, 0)],
            b.i[(0, 1)],
            b.i[(0, 2)],
            b.i[(1, 1)],
            b.i[(1, 2)],
            b.i[(2, 2)],
        ];
        let inertial = Inertial {
            m: b.m,
            com: [b.c[0], b.c[1], b.c[2]],
            inertia,
        };
        inertial
            .check()
            .map_err(|e| format!("link {} (moved by joint {}): {e}", j.link, j.name))?;
        inertials.push(inertial);
    }
    Ok(UrdfArm {
        name: robot.name.clone(),
        joints,
        links: inertials,
        base: base.to_string(),
    })
}
