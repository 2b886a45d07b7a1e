//! Integration tests, one binary: the solver against independent references and properties,
//! and the HTTP service driven over a real socket.

mod properties;
mod reference;
