//! rotmath's tests, in one binary (one link instead of seven), one module per subject; each is
//! checked against an independent source: glam, an SVD, or a literal derived by hand.

mod convert;
mod errata;
mod essay_cases;
mod glam_agreement;
mod nearest_rotation;
mod properties;
mod robustness;
