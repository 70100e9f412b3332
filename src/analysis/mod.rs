//! The analyses behind the plots, the fit and the inspector: pure f64 math on a scene and the
//! shading mirror, no UI and no GPU.
//!
//! - [`falloff`]: the lobe against the angle to the mirror direction (the falloff plot).
//! - [`profile`]: the specular term along the floor's centre line (the profile plot).
//! - [`polar`]: both lobes in the plane of incidence (the polar plot).
//! - [`matching`]: the exponent of one model that best matches the other (the Match fit).
//! - [`inspector`]: every quantity of the shading at one floor point.
//! - [`setup`]: set-ups that leave the plots or the view empty, and the line that says why.
//! - [`numeric`]: the sampling and search helpers they share.

pub mod falloff;
pub mod inspector;
pub mod matching;
pub mod numeric;
pub mod polar;
pub mod profile;
pub mod setup;
