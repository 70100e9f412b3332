//! Camera moves the app offers: orbit about a pivot, dolly zoom, and the chapter's WASD flight.
//! Plain math on [`Camera`], no egui types, so that tests can drive it.

use glam::Vec3;

use crate::scene::Camera;

/// The distance to orbit about when the view ray misses the floor.
const DEFAULT_PIVOT_DISTANCE: f32 = 3.0;

/// The point the camera orbits about: where its view ray meets the floor plane, if that is
/// reasonably near, else a point straight ahead.
#[must_use]
pub fn pivot(camera: &Camera, floor_height: f32) -> Vec3 {
    let front = camera.front();
    if front.y < -1e-3 {
        let t = (floor_height - camera.position.y) / front.y;
        if t > 0.0 && t < 50.0 {
            return camera.position + t * front;
        }
    }
    camera.position + DEFAULT_PIVOT_DISTANCE * front
}

/// Turns the camera about `pivot` by the given angles (degrees), keeping it aimed at the pivot.
pub fn orbit(camera: &mut Camera, pivot: Vec3, d_yaw_deg: f32, d_pitch_deg: f32) {
    let offset = camera.position - pivot;
    let distance = offset.length().max(1e-3);
    // The camera looks from its position toward the pivot: its angles are those of -offset.
    let yaw = camera.yaw_deg + d_yaw_deg;
    let pitch =
        (camera.pitch_deg + d_pitch_deg).clamp(-Camera::MAX_PITCH_DEG, Camera::MAX_PITCH_DEG);
    camera.yaw_deg = wrap_degrees(yaw);
    camera.pitch_deg = pitch;
    camera.position = pivot - distance * camera.front();
}

/// Moves the camera toward (positive `steps`) or away from `pivot`, by 10 % of the distance a step.
pub fn zoom(camera: &mut Camera, pivot: Vec3, steps: f32) {
    let offset = camera.position - pivot;
    let distance = offset.length();
    let new_distance = (distance * 0.9f32.powf(steps)).clamp(0.05, 500.0);
    if distance > 0.0 {
        camera.position = pivot + offset * (new_distance / distance);
    }
}

/// The chapter's fly controls: `forward` along the view direction, `right` sideways, `up` along
/// world +y, each in [-1, 1], for `dt` seconds at `speed` units per second.
pub fn fly(camera: &mut Camera, forward: f32, right: f32, up: f32, dt: f32, speed: f32) {
    let front = camera.front();
    let side = front.cross(Vec3::Y).normalize_or_zero();
    let step = speed * dt;
    camera.position += step * (forward * front + right * side + up * Vec3::Y);
    let limit = crate::scene::MAX_COORDINATE;
    camera.position = camera
        .position
        .clamp(Vec3::splat(-limit), Vec3::splat(limit));
}

fn wrap_degrees(deg: f32) -> f32 {
    (deg + 180.0).rem_euclid(360.0) - 180.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orbit_keeps_distance_and_aim() {
        let mut camera = Camera {
            pitch_deg: -20.0,
            ..Camera::default()
        };
        let p = pivot(&camera, -0.5);
        let d0 = (camera.position - p).length();
        orbit(&mut camera, p, 30.0, -10.0);
        assert!(((camera.position - p).length() - d0).abs() < 1e-4);
        let aim = (p - camera.position).normalize();
        assert!((aim - camera.front()).length() < 1e-4);
        assert!((camera.pitch_deg + 30.0).abs() < 1e-4);
    }

    #[test]
    fn zoom_moves_toward_the_pivot() {
        let mut camera = Camera::default();
        let p = Vec3::ZERO;
        zoom(&mut camera, p, 1.0);
        assert!((camera.position.length() - 2.7).abs() < 1e-5);
    }

    #[test]
    fn fly_forward_follows_the_view() {
        let mut camera = Camera::default();
        fly(&mut camera, 1.0, 0.0, 0.0, 0.5, 2.0);
        assert!((camera.position - Vec3::new(0.0, 0.0, 2.0)).length() < 1e-5);
        fly(&mut camera, 0.0, 1.0, 0.0, 1.0, 1.0);
        assert!((camera.position - Vec3::new(1.0, 0.0, 2.0)).length() < 1e-5);
    }
}
