//! Spatial serial chains of revolute flexible joints (URDF arms): spatial
//! algebra, the model (constants) apart from the workspace (scratch), the
//! articulated-body algorithm on the hot path, its analytical partial
//! derivatives, and CRBA / RNEA / energy as independent cross-checks.

mod aba;
pub mod algebra;
mod derivatives;
mod model;
mod rigid;
mod urdf;
mod urdf_xml;

pub use aba::{spatial_derivatives, spatial_directional_derivative, InputSeeds, SpatialWorkspace};
pub use derivatives::{
    aba_derivatives, mass_matrix_inverse, rnea_derivatives, spatial_jacobian, AbaDerivatives,
    DerivativeWorkspace, StateJacobian,
};
pub use model::{check_tensor, Drive, Inertial, Payload, SpatialJoint, SpatialRobot};
pub use rigid::{
    spatial_energy, spatial_gravity, spatial_mass_matrix, spatial_rnea, spatial_rnea_along_path,
};
pub use urdf::{arm_from_urdf, UrdfArm, MAX_URDF_BYTES};
pub use urdf_xml::MAX_URDF_DEPTH;
