//! The statistical machinery of `validate`: KS, χ², quadrature, multiple-test corrections.

pub mod chi2;
pub mod ks;
pub mod multi;
pub mod quad;
