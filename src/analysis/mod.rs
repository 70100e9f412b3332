//! The analyses behind the plots, the fit and the inspector: pure f64 math on a scene and the
//! shading mirror, no UI; only a model file's curves touch the GPU.
//!
//! - [`falloff`]: the lobe against the angle to the mirror direction (the falloff plot).
//! - [`profile`]: the specular term along the floor's centre line (the profile plot).
//! - [`polar`]: both lobes in the plane of incidence (the polar plot).
//! - [`matching`]: the exponent of one model that best matches the other (the Match fit).
//! - [`scene_fit`]: that fit for a scene, over the plane of incidence or its floor pixels, with
//!   what it was computed from (the Match section's result).
//! - [`model_curves`]: a model file's falloff, profile and polar curves, GPU f32 (no f64
//!   mirror of a user's code), one compute dispatch per curve.
//! - [`inspector`]: every quantity of the shading at one floor point.
//! - [`setup`]: set-ups that leave the plots or the view empty, and the line that says why.
//! - [`numeric`]: the sampling and search helpers they share.
//! - [`decimate`]: a curve cut down to a plot's resolution, every pixel column's extremes kept.
//! - [`half_diff`]: Rusinkiewicz's half/difference angles of a pair (L, V), both ways.
//! - [`brdf_lobe`]: the lobe the BRDF views analyse, a built-in (f64) or a model file (GPU).
//! - [`slice`]: the BRDF image slice over (θh, θd) at one φd, and the difference of two.
//! - [`lobe_surface`]: the lobe f(L, ω) over the hemisphere for one L (the 3D lobe view), and
//!   which L the views take.

pub mod brdf_lobe;
pub mod decimate;
pub mod falloff;
pub mod half_diff;
pub mod inspector;
pub mod lobe_surface;
pub mod matching;
pub mod model_curves;
pub mod numeric;
pub mod polar;
pub mod profile;
pub mod scene_fit;
pub mod setup;
pub mod slice;

/// The most points one plotted curve has: the plots' built-in curves and a model file's alike.
pub const PLOT_POINTS: usize = 2000;
