//! Shared by the tests and the benchmarks.
pub mod inprocess;
