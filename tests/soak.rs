//! A randomized soak of the app: kittest steps of random edits, in a test binary of its own so
//! that its memory figures are its own. `cargo test` runs 3000 steps (about a minute on a 2-core
//! machine without a GPU); `SPECULAR_LAB_SOAK_STEPS=10000 cargo test --test soak` runs a long
//! soak. Every check scales with the run: warm-up and stretches are fractions of it.

mod common;

use eframe::egui;
use egui_kittest::Harness;
use specular_lab::app::SpecularApp;
use specular_lab::shading::Model;

/// The app in a harness, and the queue of egui's device. kittest's `step` uploads the frame's
/// texture changes (the viewport's frames among them) without the submit that eframe's paint
/// makes every frame, so their staging memory would pile up until the next `render`; the soak
/// submits once a step, as eframe does, to measure the app rather than that difference.
fn harness(size: egui::Vec2) -> (Harness<'static, SpecularApp>, wgpu::Queue) {
    let queue = std::sync::Arc::new(std::sync::OnceLock::new());
    let slot = std::sync::Arc::clone(&queue);
    let harness = Harness::builder()
        .with_size(size)
        .wgpu_setup(common::app_wgpu_setup())
        .build_eframe(move |cc| {
            if let Some(state) = &cc.wgpu_render_state {
                let _ = slot.set(state.queue.clone());
            }
            let mut app = SpecularApp::with_scene(cc, specular_lab::scene::Scene::default());
            // Random clicks may press a dialog button: as in every test, it returns nothing.
            app.dialogs =
                specular_lab::app::FileDialogs::with_chooser(std::sync::Arc::new(|_| None));
            app
        });
    let queue = queue.get().expect("kittest's wgpu renderer").clone();
    (harness, queue)
}

/// Steps `cargo test` runs: enough for every kind of edit hundreds of times over and ten
/// stretches of 300 steps to measure growth in, short enough for CI.
const DEFAULT_STEPS: usize = 3000;

/// The run's length: `SPECULAR_LAB_SOAK_STEPS`, or [`DEFAULT_STEPS`].
fn soak_steps() -> usize {
    match std::env::var("SPECULAR_LAB_SOAK_STEPS") {
        Ok(value) => {
            let steps: usize = value
                .parse()
                .unwrap_or_else(|_| panic!("SPECULAR_LAB_SOAK_STEPS={value:?}: not a step count"));
            assert!(
                steps >= 1000,
                "SPECULAR_LAB_SOAK_STEPS={steps}: at least 1000 steps, so that each of the ten stretches holds 100"
            );
            steps
        }
        Err(_) => DEFAULT_STEPS,
    }
}

/// How many times the viewport has rendered so far; 0 while there is none.
fn render_count(harness: &Harness<'static, SpecularApp>) -> u64 {
    harness
        .state()
        .viewport()
        .map_or(0, specular_lab::app::Viewport::render_count)
}

/// Current resident memory of this process, MiB.
fn rss_mib() -> f64 {
    let status = std::fs::read_to_string("/proc/self/status").expect("proc");
    let line = status
        .lines()
        .find(|l| l.starts_with("VmRSS:"))
        .expect("VmRSS");
    line.split_whitespace()
        .nth(1)
        .and_then(|v| v.parse::<f64>().ok())
        .expect("a number")
        / 1024.0
}

/// Makes resident memory measure what the process holds. glibc raises its mmap threshold each
/// time a large block is freed, so after the first few frames the viewport's 4 MiB frame copies
/// (readback, egui image, upload) come from malloc's arenas on whichever thread allocates them,
/// and each arena's high-water mark then shows in RSS as a step of tens of MiB that no later
/// step frees or repeats: not a leak, but indistinguishable from one in a flat-memory check.
/// A fixed threshold keeps large blocks in mmap, returned to the system when freed.
#[allow(unsafe_code)]
fn measure_live_memory() {
    // SAFETY: mallopt only sets a malloc tunable; called before the test allocates anything big.
    let set = unsafe { libc::mallopt(libc::M_MMAP_THRESHOLD, 256 << 10) };
    assert_eq!(set, 1, "mallopt(M_MMAP_THRESHOLD)");
}

#[test]
#[allow(clippy::too_many_lines)] // One scripted run: setup, the random steps, the verdict.
fn soak_of_random_steps() {
    measure_live_memory();
    let dir = tempfile::tempdir().expect("tempdir");
    // Random clicks may press "Save as" with a preset's name in the path field: relative paths
    // land in the temporary folder, never in the checkout. This binary holds only this test, so
    // changing the process's folder affects nothing else.
    std::env::set_current_dir(dir.path()).expect("into the temporary folder");
    let scene_file = dir.path().join("soak.toml");
    specular_lab::scene_io::scene_file::save_scene(&scene_file, &common::a_changed_scene(), false)
        .expect("save");
    let (mut harness, egui_queue) = harness(egui::vec2(900.0, 560.0));
    harness.state_mut().screenshot_folder = dir.path().to_path_buf();
    harness.run();
    // A small deterministic generator: the same steps on every run.
    let mut seed = 0x9E37_79B9_7F4A_7C15_u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    };
    let sizes = [
        egui::vec2(900.0, 560.0),
        egui::vec2(1280.0, 800.0),
        egui::vec2(640.0, 400.0),
        // So narrow that the viewport gets 0×0 or 1×1 points.
        egui::vec2(560.0, 300.0),
        egui::vec2(1.0, 1.0),
    ];
    let keys = [
        egui::Key::B,
        egui::Key::Num1,
        egui::Key::Num2,
        egui::Key::Num3,
        egui::Key::Num4,
        egui::Key::W,
        egui::Key::A,
    ];
    let steps = soak_steps();
    // Memory is read after the early part (a fifth of the run), after warm-up (seven tenths) and
    // after each tenth (a stretch).
    let early_step = steps / 5;
    let warm_step = steps * 7 / 10;
    let stretch = steps / 10;
    let mut warm_rss = 0.0;
    let mut per_stretch: Vec<f64> = Vec::new();
    let mut early_rss = 0.0;
    let mut renders_per_stretch: Vec<u64> = Vec::new();
    let mut renders_before = render_count(&harness);
    for step in 0..steps {
        let r = next();
        match r % 10 {
            0 => {
                let s = &mut harness.state_mut().scene;
                s.light.position.x = ((r >> 8) % 4000) as f32 / 100.0 - 20.0;
                s.light.position.y = ((r >> 20) % 2200) as f32 / 100.0 - 2.0;
            }
            1 => {
                // A typed shininess anywhere in the accepted range, 0 and 1e7 included.
                let e = ((r >> 8) % 15) as i32 - 7;
                let n = if r % 7 == 0 { 0.0 } else { 10f32.powi(e) };
                *harness
                    .state_mut()
                    .scene
                    .material
                    .shininess_mut(Model::ALL[(r >> 4) as usize % 2]) = n;
            }
            2 => harness.key_press(keys[(r >> 8) as usize % keys.len()]),
            3 => {
                harness.set_size(sizes[(r >> 8) as usize % sizes.len()]);
            }
            4 => {
                let arg = if r % 3 == 0 {
                    scene_file.display().to_string()
                } else {
                    [
                        "cutoff",
                        "shininess-0.5",
                        "phong8-vs-blinn32",
                        "chapter-default",
                    ][(r >> 8) as usize % 4]
                        .to_owned()
                };
                let app = harness.state_mut();
                let mut scene = app.scene.clone();
                app.files.open(&arg, &mut scene).expect("opens");
                app.scene = scene;
            }
            5 => {
                let s = &mut harness.state_mut().scene;
                s.view.wipe_position = ((r >> 8) % 1001) as f32 / 1000.0;
                s.material.normalized = r % 2 == 0;
                s.color_mode = specular_lab::scene::ColorMode::ALL[(r >> 12) as usize % 2];
            }
            6 => {
                let pos = egui::pos2(((r >> 8) % 900) as f32, ((r >> 20) % 560) as f32);
                harness.drag_at(pos);
                harness.step();
                harness.drop_at(pos + egui::vec2(((r >> 30) % 40) as f32 - 20.0, 5.0));
            }
            7 => harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z),
            _ => {}
        }
        harness.step();
        egui_queue.submit([]);
        let scene = &harness.state().scene;
        assert!(
            scene.validate().is_ok(),
            "step {step}: {:?}",
            scene.validate()
        );
        // Warm-up: every kind of edit, load and resize has been seen many times over, and
        // one-time growth (egui's glyph atlas doubling, a new target size class) is behind us.
        if step == warm_step {
            warm_rss = rss_mib();
        }
        if step == early_step {
            early_rss = rss_mib();
        }
        if step % stretch == stretch - 1 {
            let rss = rss_mib();
            let rendered = render_count(&harness);
            eprintln!(
                "soak: step {}: RSS {rss:.1} MiB, {} viewport renders in the stretch",
                step + 1,
                rendered - renders_before
            );
            per_stretch.push(rss);
            renders_per_stretch.push(rendered - renders_before);
            renders_before = rendered;
        }
    }
    // The viewport keeps rendering through the run: most steps change the scene, the view or
    // the size, and about two thirds of them render (measured: 63 to 75 a 100 steps), whatever
    // sizes a stretch passes through (a 1×1 or 0×0 window included). A tenth is the floor (a
    // busy machine holds renders back while earlier ones are in flight); a viewport that froze
    // after some step (a tiny size, a load, a fault) renders nothing in every later stretch.
    let least = (stretch / 10) as u64;
    for (i, &renders) in renders_per_stretch.iter().enumerate() {
        assert!(
            renders >= least,
            "stretch {} ({stretch} steps): {renders} viewport renders, under {least} \
             ({renders_per_stretch:?})",
            i + 1
        );
    }
    let end_rss = rss_mib();
    let renders = harness.state().viewport().expect("viewport").render_count();
    eprintln!(
        "soak: {steps} steps, {renders} viewport renders, RSS {warm_rss:.1} MiB after warm-up, {end_rss:.1} MiB at the end"
    );
    // Bounded over the whole run: each changed frame travels from the viewport's own device
    // through a readback buffer and an egui upload (up to 4 MiB each at 1280×800, sized anew
    // whenever the window size changes), and memory grows in a few one-off steps with them
    // (measured: up to 83 MiB in all, each step at a random point of the run).
    assert!(
        end_rss - early_rss < 128.0,
        "memory grew {:.1} MiB after step {early_step}",
        end_rss - early_rss
    );
    // A leak grows in every stretch of the run; a one-off step (a new high-water mark, the
    // glyph atlas doubling) in one. So most stretches after the first fifth must be flat: the
    // median growth per stretch under 1000 bytes a step, which a leak of even 1 KiB a step
    // exceeds in all of them.
    let flat = stretch as f64 * 1000.0 / (1024.0 * 1024.0);
    let mut growth: Vec<f64> = per_stretch[2..]
        .windows(2)
        .map(|pair| pair[1] - pair[0])
        .collect();
    growth.sort_by(f64::total_cmp);
    let median = growth[growth.len() / 2];
    assert!(
        median < flat,
        "memory grows {median:.2} MiB per {stretch} steps, over {flat:.2} (median of {growth:?})"
    );
    assert!(
        end_rss - warm_rss < 48.0,
        "memory grew {:.1} MiB over the last {} steps",
        end_rss - warm_rss,
        steps - warm_step
    );
}
