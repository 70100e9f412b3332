//! The CPU side of every comparison: the f64 reference renderer of the floor, which tests, the
//! report and the error readout hold the GPU against.

pub mod reference;
