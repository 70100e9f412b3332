//! Camera input in the app as the README's Controls table documents it: a drag in the viewport
//! orbits the camera about the floor point in view, the wheel zooms toward that point, W A S D
//! fly as in the chapter. Each expectation is written out here from the camera's angles (the
//! chapter's front vector), not taken from `camera_control`.

use crate::common;
use eframe::egui;
use egui_kittest::Harness;
use glam::DVec3;
use specular_lab::app::SpecularApp;
use specular_lab::scene::Camera;

/// The app's orbit rate, degrees per point of drag (`ORBIT_DEG_PER_POINT` in
/// src/app/viewport.rs): right turns the yaw up, down turns the pitch down.
const ORBIT_DEG_PER_POINT: f64 = 0.3;
/// The app's fly speed, units per second (`FLY_SPEED` in src/app/viewport.rs).
const FLY_SPEED: f64 = 2.5;
/// One frame's time step as the app takes it: kittest steps 0.25 s, and the app clamps egui's
/// `stable_dt` to 0.1 s so that a stalled frame does not jump the camera.
const FLY_DT: f64 = 0.1;
/// One wheel step: 50 points of scroll move the camera 10 % of its distance to the pivot.
const POINTS_PER_ZOOM_STEP: f64 = 50.0;

/// The chapter's camera front from yaw and pitch: (cos yaw cos pitch, sin pitch, sin yaw cos
/// pitch).
fn front(yaw_deg: f64, pitch_deg: f64) -> DVec3 {
    let (yaw, pitch) = (yaw_deg.to_radians(), pitch_deg.to_radians());
    DVec3::new(
        yaw.cos() * pitch.cos(),
        pitch.sin(),
        yaw.sin() * pitch.cos(),
    )
}

/// A camera off every axis, above the floor and looking down at it, so that the floor point in
/// view (the pivot) is well defined and a swapped axis or sign moves it somewhere else.
fn oblique_camera() -> Camera {
    Camera {
        position: glam::Vec3::new(0.7, 1.0, 3.0),
        yaw_deg: -80.0,
        pitch_deg: -30.0,
        ..Camera::default()
    }
}

fn harness_with(camera: &Camera) -> Harness<'static, SpecularApp> {
    let mut harness = common::app_harness(egui::vec2(1280.0, 800.0));
    harness.state_mut().scene.camera = camera.clone();
    harness.run();
    harness
}

/// Where the camera's view ray meets the floor plane y = `floor`, by hand.
fn floor_point_in_view(camera: &Camera, floor: f64) -> DVec3 {
    let eye = camera.position.as_dvec3();
    let f = front(f64::from(camera.yaw_deg), f64::from(camera.pitch_deg));
    let t = (floor - eye.y) / f.y;
    assert!(t > 0.0, "the camera looks down at the floor");
    eye + t * f
}

fn viewport_centre(harness: &Harness<'_, SpecularApp>) -> egui::Pos2 {
    harness
        .state()
        .viewport()
        .expect("a viewport")
        .rect()
        .center()
}

#[test]
fn a_drag_orbits_the_camera_about_the_floor_point_in_view_at_the_documented_rate() {
    let start = oblique_camera();
    let mut harness = harness_with(&start);
    let floor = f64::from(harness.state().scene.floor.height);
    let pivot = floor_point_in_view(&start, floor);
    let distance = (start.position.as_dvec3() - pivot).length();
    // A drag of 120 points right and 40 down, in steps, the button held throughout.
    let from = viewport_centre(&harness);
    let moves = [
        egui::vec2(30.0, 10.0),
        egui::vec2(60.0, 20.0),
        egui::vec2(90.0, 30.0),
        egui::vec2(120.0, 40.0),
    ];
    harness.hover_at(from);
    harness.drag_at(from);
    harness.step();
    for m in moves {
        harness.hover_at(from + m);
        harness.step();
    }
    harness.drop_at(from + moves[3]);
    harness.run();
    let camera = harness.state().scene.camera.clone();
    let expected_yaw = f64::from(start.yaw_deg) + ORBIT_DEG_PER_POINT * 120.0;
    let expected_pitch = f64::from(start.pitch_deg) - ORBIT_DEG_PER_POINT * 40.0;
    eprintln!("after the drag: {camera:?}, pivot {pivot}");
    // The angles are f32 sums of a few f32 steps: a few ulps of ~100°, far below the 0.3° one
    // point of drag is worth.
    assert!(
        (f64::from(camera.yaw_deg) - expected_yaw).abs() < 1e-3,
        "yaw {} where 120 points at {ORBIT_DEG_PER_POINT}°/pt give {expected_yaw}",
        camera.yaw_deg
    );
    assert!(
        (f64::from(camera.pitch_deg) - expected_pitch).abs() < 1e-3,
        "pitch {} where 40 points down give {expected_pitch}",
        camera.pitch_deg
    );
    // It orbits the pivot: the same distance from it, on the line from the pivot back along
    // the new front, so that the pivot stays in the middle of the view. f32 positions a few
    // units from the origin: 1e-4 is ~100 ulps and ~1e-4 of a pixel's floor span here.
    let expected_position = pivot - distance * front(expected_yaw, expected_pitch);
    let position = camera.position.as_dvec3();
    assert!(
        (position - expected_position).length() < 1e-4,
        "position {position} where orbiting {pivot} gives {expected_position}"
    );
}

#[test]
fn the_wheel_zooms_toward_the_floor_point_in_view_ten_percent_a_step() {
    let start = oblique_camera();
    let mut harness = harness_with(&start);
    let floor = f64::from(harness.state().scene.floor.height);
    let pivot = floor_point_in_view(&start, floor);
    let eye = start.position.as_dvec3();
    harness.hover_at(viewport_centre(&harness));
    harness.step();
    // 100 points of scroll up (away from the user) in twenty 5-point events: two steps in.
    for _ in 0..20 {
        common::wheel(&mut harness, 5.0);
    }
    harness.run();
    let camera = harness.state().scene.camera.clone();
    let steps = 100.0 / POINTS_PER_ZOOM_STEP;
    let expected = pivot + (eye - pivot) * 0.9f64.powf(steps);
    let position = camera.position.as_dvec3();
    eprintln!("zoomed in: {position}, expected {expected}");
    // Twenty f32 rescalings of a ~2.3-unit offset: ~1e-6 of error; 1e-4 is far below the 0.19
    // units one wheel step moves here.
    assert!(
        (position - expected).length() < 1e-4,
        "zoomed to {position} where 2 steps toward {pivot} give {expected}"
    );
    assert_eq!(
        (camera.yaw_deg, camera.pitch_deg),
        (start.yaw_deg, start.pitch_deg),
        "zooming does not turn the camera"
    );
    // Scrolling down as far moves back out to where it started.
    for _ in 0..20 {
        common::wheel(&mut harness, -5.0);
    }
    harness.run();
    let back = harness.state().scene.camera.position.as_dvec3();
    assert!((back - eye).length() < 1e-4, "zoomed back out to {back}");
}

/// Holds `key` down for `frames` frames (the frame of the press included), then lets go.
fn hold(harness: &mut Harness<'_, SpecularApp>, key: egui::Key, frames: usize) {
    harness.key_down(key);
    harness.step();
    for _ in 1..frames {
        harness.step();
    }
    harness.key_up(key);
    harness.step();
    harness.run();
}

#[test]
fn w_a_s_d_fly_along_the_front_and_the_right_vector_at_the_documented_speed() {
    let start = oblique_camera();
    let f = front(f64::from(start.yaw_deg), f64::from(start.pitch_deg));
    // The chapter's right vector: normalize(front × world up) = (−f.z, 0, f.x) normalized.
    let right = DVec3::new(-f.z, 0.0, f.x).normalize();
    let frames = 4;
    let step = FLY_SPEED * FLY_DT * frames as f64;
    for (key, direction, name) in [
        (egui::Key::W, f, "W: forward along the front"),
        (egui::Key::S, -f, "S: back along the front"),
        (egui::Key::D, right, "D: right"),
        (egui::Key::A, -right, "A: left"),
    ] {
        let mut harness = harness_with(&start);
        hold(&mut harness, key, frames);
        let camera = harness.state().scene.camera.clone();
        let moved = camera.position.as_dvec3() - start.position.as_dvec3();
        let expected = step * direction;
        eprintln!("{name}: moved {moved}, expected {expected}");
        // f32 positions of a few units after four f32 steps: ~1e-6 off; 1e-4 is far below the
        // 0.25 units one frame of flight moves.
        assert!(
            (moved - expected).length() < 1e-4,
            "{name}: moved {moved} where {frames} frames at {FLY_SPEED}/s give {expected}"
        );
        assert_eq!(
            (camera.yaw_deg, camera.pitch_deg),
            (start.yaw_deg, start.pitch_deg),
            "{name}: flying does not turn the camera"
        );
    }
}
