//! The solver against reference values computed independently (tests/reference/).
