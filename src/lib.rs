//! compass-gait: the gait computations of a point-mass compass-gait walker controlled by
//! ankle push-off and foot placement, as a library and an HTTP/JSON service.
//!
//! # Layout
//! - [`gait`]: the solver. Pure and exact; no HTTP.

pub mod gait;
