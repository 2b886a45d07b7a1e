//! Integration tests, one binary: the solver against independent references and properties,
//! and the HTTP service driven over a real socket.

mod helpers;

mod binary;
mod client;
mod connections;
mod control_http;
mod figures;
mod fuzz;
mod gait_http;
mod heavy;
mod horizon_http;
mod hostile;
mod memory;
mod observability;
mod properties;
mod reach_http;
mod readme;
mod reference;
mod resilience;
mod service;
mod terrain_http;
mod units_http;
mod walk_http;
