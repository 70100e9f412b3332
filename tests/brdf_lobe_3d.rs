//! The lobe in 3D: its mesh's largest radius lies along the mirror direction for Phong (and for
//! Blinn-Phong at normal incidence), within the grid's angular resolution; the chapter's
//! models as files give the f64 mirror's values within 1/1024; the app's window opens from the
//! panel, says what it shows, draws a view per side, follows the light, costs nothing while
//! nothing changes, and exports a PNG and a CSV. With `SPECULAR_LAB_DOCS_BRDF` naming a folder
//! (docs/brdf), the pair's exported PNG is kept there as `lobe-3d-window-export.png`, the
//! picture docs/guide.md shows.

use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use glam::DVec3;
use specular_lab::analysis::brdf_lobe::BrdfLobe;
use specular_lab::analysis::lobe_surface::{
    LightAt, LobeLight, PHI_STEPS, THETA_STEPS, lobe_caption, lobe_light, lobe_surface,
};
use specular_lab::app::SpecularApp;
use specular_lab::experiments::lobe_view::{ARROW_COLOURS, LobeOrbit, lobe_mesh, render_lobe};
use specular_lab::scene::{ModelChoice, ViewMode};
use specular_lab::shading::Model;

use crate::common;

/// A unit direction at polar angle θ and azimuth φ (degrees) about +Z, written out here.
fn unit(theta_deg: f64, phi_deg: f64) -> DVec3 {
    let (t, p) = (theta_deg.to_radians(), phi_deg.to_radians());
    DVec3::new(t.sin() * p.cos(), t.sin() * p.sin(), t.cos())
}

/// The angle between two directions, degrees.
fn angle_deg(a: DVec3, b: DVec3) -> f64 {
    a.cross(b).length().atan2(a.dot(b)).to_degrees()
}

/// Half the diagonal of the grid's cell at polar angle θ: no direction is farther than this
/// from the grid's nearest vertex.
fn resolution_deg(theta_deg: f64) -> f64 {
    let d_theta = 90.0 / THETA_STEPS as f64;
    let d_phi = 360.0 / PHI_STEPS as f64 * theta_deg.to_radians().sin();
    0.5 * d_theta.hypot(d_phi) + 1e-9
}

/// The direction of the mesh's surface vertex farthest from the origin (the surface's
/// vertices come first, one per grid point), and that radius.
fn farthest_surface_vertex(light: DVec3, lobe: &BrdfLobe<'_>) -> (DVec3, f64) {
    let surface = lobe_surface(lobe, light).expect("evaluates");
    let mesh = lobe_mesh(&surface);
    let count = surface.theta_deg.len() * surface.phi_deg.len();
    mesh.vertices[..count]
        .iter()
        .map(|v| {
            DVec3::new(
                v.position[0].into(),
                v.position[1].into(),
                v.position[2].into(),
            )
        })
        .fold((DVec3::ZERO, 0.0), |(best, r), p| {
            if p.length() > r {
                (p, p.length())
            } else {
                (best, r)
            }
        })
}

#[test]
fn the_phong_lobe_is_largest_along_the_mirror_direction() {
    for (theta, phi) in [(33.3, 47.1), (71.565, 90.0), (60.0, 200.0), (5.0, 310.0)] {
        let l = unit(theta, phi);
        // R = 2(N·L)N − L with N = +Z.
        let r = DVec3::new(-l.x, -l.y, l.z);
        for n in [8.0, 64.0] {
            let phong = BrdfLobe::Builtin {
                model: Model::Phong,
                shininess: n,
                normalized: false,
            };
            let (peak, radius) = farthest_surface_vertex(l, &phong);
            let off = angle_deg(peak, r);
            eprintln!("Phong {n}, L θ {theta}° φ {phi}°: peak {off:.3}° from R");
            assert!(
                off <= resolution_deg(theta),
                "θ {theta} φ {phi} n {n}: {off}°"
            );
            assert!(
                (radius - 1.0).abs() < 1e-6,
                "the largest radius is 1: {radius}"
            );
        }
    }
}

#[test]
fn the_blinn_phong_lobe_at_normal_incidence_is_largest_along_the_normal() {
    let blinn = BrdfLobe::Builtin {
        model: Model::BlinnPhong,
        shininess: 32.0,
        normalized: true,
    };
    let (peak, radius) = farthest_surface_vertex(DVec3::Z, &blinn);
    // At normal incidence R = N.
    assert!(angle_deg(peak, DVec3::Z) <= resolution_deg(0.0), "{peak}");
    assert!((radius - 1.0).abs() < 1e-6);
}

#[test]
fn the_chapters_models_as_files_give_the_f64_lobe_within_1_1024() {
    common::for_each_shipped_lobe_pair(&[8.0, 64.0], |file, n, on_gpu, mirror| {
        for l in [unit(71.565, 90.0), unit(20.0, 10.0)] {
            let a = lobe_surface(on_gpu, l).expect("evaluates");
            let b = lobe_surface(mirror, l).expect("f64");
            let worst = common::max_abs_difference(&a.values, &b.values);
            eprintln!(
                "{file} n {n} L {l}: worst {worst:.2e} over {}",
                a.values.len()
            );
            assert!(worst < 1.0 / 1024.0, "{file} n {n}: {worst}");
        }
    });
}

fn harness() -> Harness<'static, SpecularApp> {
    common::app_harness(eframe::egui::vec2(1400.0, 900.0))
}

/// The window's job is done and every view shows its frame.
fn shown(app: &SpecularApp) -> bool {
    !app.lobe_3d.is_running() && app.lobe_3d.frames().is_some()
}

/// The app with the window opened from the panel's button and its first lobe shown.
fn opened() -> Harness<'static, SpecularApp> {
    let mut harness = harness();
    harness.run();
    harness.get_by_label("BRDF lobe 3D…").click();
    harness.step();
    harness.step();
    assert!(harness.state().lobe_3d.open);
    common::run_until(&mut harness, "the lobe", shown);
    harness
}

#[test]
fn the_lobe_window_opens_says_what_it_shows_and_costs_nothing_unchanged() {
    let mut harness = opened();
    // The chapter's light from its mirror point: θ = atan 3 from the normal.
    let light = lobe_light(&harness.state().scene, None).expect("above the floor");
    assert_eq!(light.at, LightAt::MirrorPoint);
    let expected = LobeLight {
        l: light.l,
        at: LightAt::MirrorPoint,
    };
    harness.get_by_label(&lobe_caption(&expected));
    assert!(lobe_caption(&expected).contains("L at θ 71.6°"));
    let took = harness
        .state()
        .lobe_3d
        .result()
        .and_then(|r| r.as_ref().ok())
        .map(|r| r.took)
        .expect("computed");
    eprintln!(
        "3D lobe of Phong (f64 mirror, {} directions) in the background: {:.3} s",
        (THETA_STEPS + 1) * PHI_STEPS,
        took.as_secs_f64()
    );
    // The view's name line gives the radius 1's value: Phong's factor peaks at 1 on R, and the
    // grid's vertex nearest R lies within its resolution of it.
    let largest = (resolution_deg(71.6).to_radians().cos()).powi(8);
    assert!(
        harness
            .query_all_by_label_contains("Phong 8 (f64 mirror), largest ")
            .filter_map(|n| n.accesskit_node().value())
            .any(|text| {
                let value: f64 = text
                    .split("largest ")
                    .nth(1)
                    .and_then(|t| t.split(' ').next())
                    .and_then(|t| t.parse().ok())
                    .unwrap_or(0.0);
                text.ends_with("(specular factor)") && value >= largest - 5e-5 && value <= 1.0
            }),
        "the largest value named over the view"
    );
    // An unchanged frame starts nothing.
    let runs = harness.state().lobe_3d.runs();
    for _ in 0..3 {
        harness.step();
    }
    assert_eq!(harness.state().lobe_3d.runs(), runs, "nothing changed");
    // The view is lit where the lobe is: some pixels are far from the background.
    let frames = harness.state().lobe_3d.frames().expect("shown");
    assert_eq!(frames.len(), 1);
    let lit = frames[0]
        .pixels()
        .filter(|p| p[0].abs_diff(30) > 40 || p[1].abs_diff(30) > 40)
        .count();
    assert!(lit > 2000, "{lit} lit pixels");
    common::mask_live_text(&mut harness);
    harness.snapshot("brdf_lobe_3d_window");
}

#[test]
fn a_drag_orbits_the_view_and_the_light_slider_moves_the_lobe() {
    let mut harness = opened();
    let runs = harness.state().lobe_3d.runs();
    let light = lobe_light(&harness.state().scene, None).expect("above the floor");
    // A drag over the view orbits it (and redraws it), with no new job: the values are the
    // same.
    let view = harness
        .get_by_label(&format!(
            "{}Phong 8 (f64 mirror)",
            specular_lab::app::LOBE_VIEW_PREFIX
        ))
        .rect()
        .center();
    let before_orbit = harness.state().lobe_3d.settings.orbit;
    harness.hover_at(view);
    harness.drag_at(view);
    harness.hover_at(view + eframe::egui::vec2(40.0, -20.0));
    harness.drop_at(view + eframe::egui::vec2(40.0, -20.0));
    common::run_until(&mut harness, "the orbited view", shown);
    let orbit = harness.state().lobe_3d.settings.orbit;
    assert!(
        (orbit.yaw_deg - before_orbit.yaw_deg).abs() > 5.0,
        "{before_orbit:?} then {orbit:?}"
    );
    assert!(orbit.pitch_deg < before_orbit.pitch_deg, "{orbit:?}");
    assert_eq!(
        harness.state().lobe_3d.runs(),
        runs,
        "an orbit is no new job"
    );

    // The light slider moves L: a new job, a new caption.
    let before = harness.state().lobe_3d.result_key().cloned();
    harness.state_mut().scene.light.position.x += 1.0;
    common::run_until(&mut harness, "the moved light's lobe", |app| {
        shown(app) && app.lobe_3d.result_key() != before.as_ref()
    });
    let moved = lobe_light(&harness.state().scene, None).expect("above the floor");
    assert!(angle_deg(moved.l, light.l) > 1.0);
    harness.get_by_label(&lobe_caption(&moved));
    // A light under the floor lights no lobe: the window says so, and starts nothing.
    let runs = harness.state().lobe_3d.runs();
    let floor = harness.state().scene.floor.height;
    harness.state_mut().scene.light.position.y = floor - 1.0;
    // Steps, not run(): the viewport and the window may still be drawing under load.
    harness.step();
    harness.step();
    harness.get_by_label(specular_lab::app::NO_LIGHT);
    assert_eq!(harness.state().lobe_3d.runs(), runs);
}

#[test]
fn a_pair_shows_a_view_per_side_and_exports_both() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut harness = opened();
    let app = harness.state_mut();
    app.screenshot_folder = dir.path().to_path_buf();
    app.scene.view.mode = ViewMode::SideBySide;
    app.scene.view.left = ModelChoice::Builtin(Model::Phong);
    app.scene.view.right = ModelChoice::Builtin(Model::BlinnPhong);
    common::run_until(&mut harness, "the pair", |app| {
        shown(app) && app.lobe_3d.frames().is_some_and(|f| f.len() == 2)
    });
    harness.get_by_label("Export PNG + CSV").click();
    // Steps, not run(): the viewport and the window may still be drawing under load.
    harness.step();
    harness.step();
    let names = common::files_in(dir.path());
    let export = |ext: &str| {
        names
            .iter()
            .find(|n| {
                let path = std::path::Path::new(n.as_str());
                n.starts_with(specular_lab::app::LOBE_EXPORT)
                    && path
                        .extension()
                        .is_some_and(|e| e.eq_ignore_ascii_case(ext))
            })
            .unwrap_or_else(|| panic!("a .{ext} in {names:?}"))
    };
    let (png, csv) = (export("png"), export("csv"));
    if let Some(folder) = std::env::var_os("SPECULAR_LAB_DOCS_BRDF") {
        std::fs::copy(
            dir.path().join(png),
            std::path::Path::new(&folder).join("lobe-3d-window-export.png"),
        )
        .expect("kept for the docs");
    }
    let image = image::open(dir.path().join(png)).expect("decodes");
    assert!(
        image.width() >= 600,
        "two views side by side: {}",
        image.width()
    );
    let text = std::fs::read_to_string(dir.path().join(csv)).expect("reads");
    let header = text.lines().next().expect("a header");
    eprintln!("{csv}: {header}");
    assert!(header.starts_with("theta_deg,phi_deg,Phong 8"), "{header}");
    assert!(header.contains("Blinn-Phong 32"), "{header}");
    assert_eq!(text.lines().count(), 1 + (THETA_STEPS + 1) * PHI_STEPS);
    // The first row is ω = N: Phong's factor there is (R·N)^8 = cos^8 θL, θL from the scene.
    let first: Vec<f64> = text
        .lines()
        .nth(1)
        .expect("a row")
        .split(',')
        .map(|f| f.parse().expect("a number"))
        .collect();
    let l = lobe_light(&harness.state().scene, None)
        .expect("above the floor")
        .l;
    assert_eq!(&first[..2], &[0.0, 0.0]);
    assert!((first[2] - l.z.powi(8)).abs() < 1e-12, "{first:?}");
}

#[test]
fn a_model_file_in_the_3d_view_runs_on_the_gpu_within_1_1024_of_the_f64_mirror() {
    let mut harness = harness();
    let app = harness.state_mut();
    app.models
        .add(&common::shipped_model("phong.wgsl"), &mut app.scene)
        .expect("loads");
    app.scene.shown_model_file = Some(0);
    app.lobe_3d.open = true;
    harness.step();
    common::run_until(&mut harness, "the file's lobe", shown);
    let result = harness
        .state()
        .lobe_3d
        .result()
        .cloned()
        .expect("a result")
        .expect("computed");
    let panel = &result.panels[0];
    assert!(panel.title.contains("GPU f32"), "{}", panel.title);
    eprintln!(
        "3D lobe of phong.wgsl (GPU f32) in the background: {:.3} s",
        result.took.as_secs_f64()
    );
    // The file's default exponent, 8, from the f64 mirror at the window's own L.
    let mirror = BrdfLobe::Builtin {
        model: Model::Phong,
        shininess: 8.0,
        normalized: false,
    };
    let expected = lobe_surface(&mirror, result.light.l).expect("f64");
    let worst = common::max_abs_difference(&panel.surface.values, &expected.values);
    eprintln!("phong.wgsl in the 3D window: worst {worst:.2e}");
    assert!(worst < 1.0 / 1024.0, "{worst}");
}

/// Dragging the light x slider with the window open: the lobe follows during the drag (new
/// results for new L while the button is held) and the UI thread never waits on the GPU.
#[test]
fn the_lobe_follows_a_light_slider_drag_without_a_blocking_wait() {
    let mut harness = opened();
    let waits = |h: &Harness<'_, SpecularApp>| {
        h.state()
            .viewport()
            .expect("a viewport")
            .gpu()
            .blocking_waits()
    };
    let waits_before = waits(&harness);
    let slider = harness
        .get_by_role_and_label(eframe::egui::accesskit::Role::Slider, "light x")
        .rect();
    let start = slider.center();
    let mut keys = vec![harness.state().lobe_3d.result_key().cloned()];
    harness.drag_at(start);
    harness.step();
    for i in 1..=20 {
        harness.hover_at(start + eframe::egui::vec2(2.0 * i as f32, 0.0));
        std::thread::sleep(std::time::Duration::from_millis(20));
        harness.step();
        keys.push(harness.state().lobe_3d.result_key().cloned());
    }
    harness.drop_at(start + eframe::egui::vec2(40.0, 0.0));
    keys.dedup();
    eprintln!(
        "the lobe followed the drag {} times in 20 steps",
        keys.len() - 1
    );
    // How often depends on the machine's speed (one job at a time): at least once while held.
    assert!(
        keys.len() >= 2,
        "the lobe followed the drag only {} times",
        keys.len() - 1
    );
    assert_eq!(waits(&harness) - waits_before, 0, "blocking GPU waits");
    common::run_until(&mut harness, "the last light's lobe", |app| {
        shown(app)
            && app
                .lobe_3d
                .result()
                .and_then(|r| r.as_ref().ok())
                .is_some_and(|r| Some(r.light) == lobe_light(&app.scene, None))
    });
    let light = lobe_light(&harness.state().scene, None).expect("above the floor");
    harness.get_by_label(&lobe_caption(&light));
}

/// The pixel (x right, y down) where `p` lands in a `side` × `side` view through `orbit`.
fn projected(orbit: LobeOrbit, p: DVec3, side: u32) -> [u32; 2] {
    let clip = orbit.view_proj(1.0) * p.as_vec3().extend(1.0);
    let ndc = clip.truncate() / clip.w;
    let s = side as f32;
    [
        ((ndc.x + 1.0) * 0.5 * s) as u32,
        ((1.0 - ndc.y) * 0.5 * s) as u32,
    ]
}

/// The side of the rendered test view, pixels.
const SIDE: u32 = 400;

#[test]
fn the_view_draws_the_arrows_of_n_l_and_r_where_they_point() {
    let l = unit(60.0, 90.0);
    let phong = BrdfLobe::Builtin {
        model: Model::Phong,
        shininess: 8.0,
        normalized: false,
    };
    let surface = lobe_surface(&phong, l).expect("f64");
    let orbit = LobeOrbit::default();
    let start = std::time::Instant::now();
    let image =
        render_lobe(common::gpu(), &lobe_mesh(&surface), &orbit, SIDE, SIDE).expect("renders");
    eprintln!(
        "a 3D lobe view of {SIDE}×{SIDE} drawn and read back in {:.3} s",
        start.elapsed().as_secs_f64()
    );
    // Just short of each arrow's tip (1.25 long): N up, L, and R = L mirrored about N.
    let r = DVec3::new(-l.x, -l.y, l.z);
    for (d, rgb) in [DVec3::Z, l, r].into_iter().zip(ARROW_COLOURS) {
        let [x, y] = projected(orbit, d * 1.2, SIDE);
        // The arrow's colour, lit by some share, at or next to the pixel.
        let near = (x.saturating_sub(2)..=x + 2)
            .flat_map(|x| (y.saturating_sub(2)..=y + 2).map(move |y| (x, y)))
            .map(|(x, y)| image.get_pixel(x, y).0)
            .any(|p| {
                let [pr, pg, pb] = [p[0], p[1], p[2]].map(f64::from);
                let [cr, cg, cb] = rgb.map(f64::from);
                let share = (pr + pg + pb) / (cr + cg + cb);
                share > 0.3
                    && (pr - share * cr).abs() < 40.0
                    && (pg - share * cg).abs() < 40.0
                    && (pb - share * cb).abs() < 40.0
            });
        assert!(near, "no {rgb:?} arrow near ({x}, {y}) along {d}");
    }
    // Below the floor there is nothing: the bottom corners are the background.
    for (x, y) in [(2, SIDE - 3), (SIDE - 3, SIDE - 3)] {
        assert_eq!(image.get_pixel(x, y).0, [30, 30, 30, 255]);
    }
}

#[test]
fn an_inspected_point_gives_the_lobe_its_light() {
    let mut harness = opened();
    let height = f64::from(harness.state().scene.floor.height);
    harness.state_mut().inspector.point = Some(DVec3::new(0.5, height, 1.0));
    // Steps, not run(): the viewport and the window may still be drawing under load.
    harness.step();
    harness.step();
    let inspection = harness
        .state()
        .inspector
        .inspection(&harness.state().scene)
        .expect("inspected");
    // The inspector's L, from the floor's frame (normal +y) to the lobe's (normal +z).
    let l = DVec3::new(inspection.l.x, -inspection.l.z, inspection.l.y);
    common::run_until(&mut harness, "the inspected point's lobe", |app| {
        shown(app)
            && app
                .lobe_3d
                .result()
                .and_then(|r| r.as_ref().ok())
                .is_some_and(|r| r.light.at == LightAt::Inspected)
    });
    let light = harness
        .state()
        .lobe_3d
        .result()
        .and_then(|r| r.as_ref().ok())
        .map(|r| r.light)
        .expect("computed");
    assert!((light.l - l).length() < 1e-12, "{} vs {l}", light.l);
    let caption = lobe_caption(&light);
    assert!(caption.ends_with("(from the inspected point)"), "{caption}");
    harness.get_by_label(&caption);
}
