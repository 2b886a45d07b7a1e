//! Integration tests, one binary: the solver against independent references and properties,
//! and the HTTP service driven over a real socket.

mod helpers;

mod browser;
mod control_http;
mod figures;
mod gait_http;
mod hostile;
mod properties;
mod reach_http;
mod readme;
mod reference;
mod service;
mod walk_http;
