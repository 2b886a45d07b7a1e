//! Property tests of the solver (proptest).
