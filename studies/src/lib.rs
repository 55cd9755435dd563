//! The closed-loop studies: `src/bin/study.rs` (the paper's robot, docs/STUDY.md),
//! `src/bin/multi_link.rs` (robot files with n >= 3, docs/STUDY.md section I),
//! `src/bin/paper_steps.rs` (the paper's law at larger steps), `src/bin/arm7.rs`
//! (the derived controllers on FlexJointArm7, docs/robots.md), `src/bin/realloop.rs`
//! (the controllers in a real loop, docs/realloop-study.md), and what they share:
//! the key=value arguments, the plants, the harness of the control laws and the
//! in-process loop of the FMUs' pipeline (`cosim`). They print to standard
//! output; a saved output goes under `target/`.

pub mod args;
pub mod cosim;
pub mod families;
pub mod harness;
pub mod plants;
