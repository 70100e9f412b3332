//! Value parsers shared by the subcommands: each refuses what the contract refuses, so that a
//! bad value is named by its flag before any work starts.

use crate::scene::MAX_COORDINATE;
use crate::shading::validate_shininess;
use glam::Vec3;

/// A shininess in [0, 1e7].
///
/// # Errors
/// A message saying what was found.
pub fn parse_shininess(text: &str) -> Result<f32, String> {
    let value: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("expected a number, found '{text}'"))?;
    validate_shininess(value)
        .map(|n| n as f32)
        .map_err(|e| e.to_string())
}

/// Three finite coordinates `X,Y,Z` within the scene's bounds.
///
/// # Errors
/// A message saying what was found.
pub fn parse_vec3(text: &str) -> Result<Vec3, String> {
    let parts: Vec<&str> = text.split(',').collect();
    if parts.len() != 3 {
        return Err(format!("expected X,Y,Z, found '{text}'"));
    }
    let mut v = [0.0f32; 3];
    for (slot, part) in v.iter_mut().zip(parts) {
        let value: f32 = part
            .trim()
            .parse()
            .map_err(|_| format!("expected a number, found '{part}'"))?;
        if !value.is_finite() || value.abs() > MAX_COORDINATE {
            return Err(format!(
                "expected finite coordinates within ±{MAX_COORDINATE}, found {value}"
            ));
        }
        *slot = value;
    }
    Ok(Vec3::from_array(v))
}

/// A size in pixels, at least 1.
///
/// # Errors
/// A message saying what was found.
pub fn parse_size(text: &str) -> Result<u32, String> {
    let value: u32 = text
        .trim()
        .parse()
        .map_err(|_| format!("expected a whole number of pixels, found '{text}'"))?;
    if value == 0 {
        return Err("must be at least 1".to_owned());
    }
    Ok(value)
}
