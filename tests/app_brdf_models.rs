//! BRDF Explorer `.brdf` files in the app, as a user meets them: typed into the Model files
//! section, the Lambert + GGX joins the picker and shades the floor, the section says it is a
//! BRDF, its bool is a checkbox and its colour a colour picker, each changing the view, and it
//! reloads on save; chosen in the file dialog, it loads with a slider per float, a checkbox and a
//! colour picker showing the file's values, and lights the floor; a colour typed into the
//! picker's R, G, B fields sets its channels and tints the floor; dropped on the window,
//! phong.brdf loads, and its difference from built-in Phong is black on the floor.

use std::time::Instant;

use eframe::egui;
use egui_kittest::kittest::Queryable as _;

use crate::common;

#[test]
fn a_typed_brdf_file_shades_with_its_checkbox_and_colour_and_reloads() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("lambert-ggx.brdf");
    let shipped =
        std::fs::read_to_string(common::shipped_model("lambert-ggx.brdf")).expect("reads");
    std::fs::write(&path, &shipped).expect("write");
    let mut harness = common::app_harness(egui::vec2(1400.0, 1500.0));
    let before = common::settled_frame(&mut harness);
    common::load_model_typed(&mut harness, &path);
    assert_eq!(harness.state().scene.shown_model_file, Some(0));
    harness.get_by_label("BRDF Explorer .brdf · returns a BRDF (the floor adds f · N·L · light)");
    assert!(
        harness
            .query_all_by_label("lambert-ggx.brdf: roughness")
            .next()
            .is_some(),
        "a slider per float"
    );
    harness.get_by_label("lambert-ggx.brdf: diffuse_color");
    let lit = common::settled_frame(&mut harness);
    assert_ne!(before, lit, "the .brdf file shades the floor");

    // The bool is a checkbox: unticked, the Lambertian base goes.
    harness.get_by_label("lambert-ggx.brdf: diffuse").click();
    harness.run();
    let params = |h: &egui_kittest::Harness<'_, specular_lab::app::SpecularApp>, name: &str| {
        h.state().scene.model_files[0].params.get(name).copied()
    };
    assert_eq!(params(&harness, "diffuse"), Some(0.0));
    let unticked = common::settled_frame(&mut harness);
    assert_ne!(lit, unticked, "the checkbox changes the view");

    // The colour's channels are parameters: a darker green darkens the base.
    harness.get_by_label("lambert-ggx.brdf: diffuse").click();
    harness.run();
    common::set_first_file_param(&mut harness, "diffuse_color_g", 0.0);
    let darker = common::settled_frame(&mut harness);
    assert_ne!(lit, darker, "the colour changes the view");

    // An editor's save reloads it; a broken one is named in the .brdf file.
    std::fs::write(
        &path,
        shipped.replace("base + vec3(specular)", "base + vec3(4.0 * specular)"),
    )
    .expect("write");
    let (latency, _) = common::until_viewport_changes(&mut harness, &darker, Instant::now());
    println!(
        ".brdf reload: viewport changed {:.0} ms after the save",
        latency.as_secs_f64() * 1000.0
    );
    std::fs::write(
        &path,
        shipped.replace("bool diffuse 1", "bool diffuse maybe"),
    )
    .expect("write");
    let error = common::until_model_error(&mut harness, 0);
    assert!(
        error.contains("lambert-ggx.brdf:11:14: 'diffuse': a bool's default is 0 or 1"),
        "{error}"
    );
}

#[test]
fn a_dropped_phong_brdf_loads_and_its_difference_from_built_in_phong_is_black() {
    let (floor, brightest, pixels) = common::dropped_phong_twin_difference("phong.brdf");
    assert!(floor.len() > pixels / 4);
    assert!(brightest <= 1, "brightest floor pixel {brightest}");
}

/// The `float NAME MIN MAX DEFAULT` lines of a .brdf file's parameter block, read here apart
/// from the app's parser: each name with its range and default.
fn float_params(source: &str) -> Vec<(String, f64, f64, f64)> {
    source
        .lines()
        .filter_map(|line| {
            let words: Vec<&str> = line.split('#').next()?.split_whitespace().collect();
            match words.as_slice() {
                ["float", name, min, max, default] => Some((
                    (*name).to_owned(),
                    min.parse().ok()?,
                    max.parse().ok()?,
                    default.parse().ok()?,
                )),
                _ => None,
            }
        })
        .collect()
}

/// The sRGB encoding of a linear channel, as a byte.
fn srgb_byte(linear: f64) -> u8 {
    (common::encode_srgb(linear) * 255.0).round() as u8
}

#[test]
fn a_brdf_file_chosen_in_the_dialog_loads_with_its_controls_and_shades_the_floor() {
    use egui::accesskit::{Role, Toggled};
    use egui_kittest::kittest::NodeT as _;
    use specular_lab::app::{DialogPurpose, FileDialogs};
    let shipped = common::shipped_model("lambert-ggx.brdf");
    let source = std::fs::read_to_string(&shipped).expect("reads");
    let mut harness = common::app_harness(egui::vec2(1400.0, 1500.0));
    let built_in = common::settled_frame(&mut harness);
    // The person at the dialog picks the shipped file.
    let (requests, asked) = std::sync::mpsc::channel();
    let answer = shipped.clone();
    harness.state_mut().dialogs = FileDialogs::with_chooser(std::sync::Arc::new(move |request| {
        let _ = requests.send(request.purpose);
        Some(answer.clone())
    }));
    harness.get_by_label_contains("Model files (").click();
    harness.run();
    harness.get_by_label("Browse…").click();
    harness.step();
    common::until_dialog_answered(&mut harness);
    assert_eq!(asked.try_recv(), Ok(DialogPurpose::ModelFile));
    let scene = &harness.state().scene;
    assert_eq!(scene.model_files.len(), 1, "the chosen file is loaded");
    assert_eq!(scene.model_files[0].path, shipped);
    assert_eq!(scene.shown_model_file, Some(0));

    // Its name in the section's list and, chosen, in the picker.
    harness.get_by_label("1. lambert-ggx.brdf");
    assert!(
        harness
            .query_all_by_label("lambert-ggx.brdf")
            .any(|n| n.accesskit_node().toggled() == Some(Toggled::True)),
        "the picker shows it chosen"
    );
    harness.get_by_label("BRDF Explorer .brdf · returns a BRDF (the floor adds f · N·L · light)");
    // A slider per float, over the file's range from its default.
    let floats = float_params(&source);
    assert_eq!(floats.len(), 2, "{floats:?}");
    for (name, min, max, default) in &floats {
        let label = format!("lambert-ggx.brdf: {name}");
        let slider = harness.get_by_role_and_label(Role::Slider, &label);
        let node = slider.accesskit_node();
        assert_eq!(node.min_numeric_value(), Some(*min), "{name}");
        assert_eq!(node.max_numeric_value(), Some(*max), "{name}");
        assert_eq!(node.numeric_value(), Some(*default), "{name}");
    }
    // The bool a checkbox, ticked as `bool diffuse 1` says.
    let checkbox = harness.get_by_role_and_label(Role::CheckBox, "lambert-ggx.brdf: diffuse");
    assert_eq!(checkbox.accesskit_node().toggled(), Some(Toggled::True));
    // The colour a colour picker on its name's row, showing `color diffuse_color 0.8 0.3 0.2`
    // (linear channels) in sRGB bytes.
    let well = harness.get_by_role(Role::ColorWell);
    let name = harness.get_by_label("lambert-ggx.brdf: diffuse_color");
    assert!(
        well.rect().y_range().intersects(name.rect().y_range()),
        "the picker {:?} beside its name {:?}",
        well.rect(),
        name.rect()
    );
    let shown = well.value().expect("the picker shows its colour");
    let bytes: Vec<u8> = (0..3)
        .map(|k| u8::from_str_radix(&shown[1 + 2 * k..3 + 2 * k], 16).expect("hex"))
        .collect();
    for (k, linear) in [0.8, 0.3, 0.2].into_iter().enumerate() {
        assert!(
            bytes[k].abs_diff(srgb_byte(linear)) <= 1,
            "channel {k}: {shown} against {}",
            srgb_byte(linear)
        );
    }

    // The floor renders it: not the built-in's image, and lit.
    let lit = common::settled_frame(&mut harness);
    assert_ne!(built_in, lit, "the .brdf file shades the floor");
    let floor = common::floor_brightness(&lit);
    let mean = floor.iter().map(|&b| f64::from(b)).sum::<f64>() / floor.len().max(1) as f64;
    println!("lambert-ggx.brdf from the dialog: floor mean brightness {mean:.1} of 255");
    assert!(floor.len() > lit.pixels().len() / 4, "the floor is in view");
    assert!(
        mean > 20.0,
        "the floor is not black: mean brightness {mean}"
    );
}

/// The linear value of an sRGB byte (IEC 61966-2-1).
fn linear_of_srgb_byte(byte: u8) -> f64 {
    let encoded = f64::from(byte) / 255.0;
    if encoded <= 0.040_45 {
        encoded / 12.92
    } else {
        ((encoded + 0.055) / 1.055).powf(2.4)
    }
}

/// The mean of each channel over the floor pixels of `image` (every pixel but the clear grey).
fn floor_channel_means(image: &image::RgbaImage) -> [f64; 3] {
    let grey = (specular_lab::scene::CLEAR_GREY * 255.0).round() as u8;
    let mut sums = [0.0; 3];
    let mut count = 0.0;
    for pixel in image.pixels().filter(|p| p.0[..3] != [grey, grey, grey]) {
        for (sum, &channel) in sums.iter_mut().zip(&pixel.0[..3]) {
            *sum += f64::from(channel);
        }
        count += 1.0;
    }
    sums.map(|s| s / count)
}

#[test]
fn the_colour_picked_in_the_colour_picker_sets_the_channels_and_tints_the_floor() {
    use egui::accesskit::Role;
    // egui's picker has a copy button labelled "📋", a glyph none of egui's bundled fonts has:
    // for users eframe finds it in the desktop's fonts (its system font fallback), kittest has
    // none and would panic on the box drawn instead.
    let mut harness = common::app_harness_from(
        egui_kittest::Harness::builder()
            .with_size(egui::vec2(1400.0, 1500.0))
            .allow_missing_glyphs(),
    );
    common::load_model_typed(&mut harness, &common::shipped_model("lambert-ggx.brdf"));
    let before = common::settled_frame(&mut harness);
    let old = ["r", "g", "b"]
        .map(|c| harness.state().scene.model_files[0].params[&format!("diffuse_color_{c}")]);
    // A user opens the picker and types a green into its R, G and B fields (sRGB bytes).
    let picked: [u8; 3] = [40, 200, 90];
    harness.get_by_role(Role::ColorWell).click();
    harness.run();
    for (label, byte) in ["R", "G", "B"].into_iter().zip(picked) {
        harness
            .get_by_role_and_label(Role::SpinButton, label)
            .click();
        harness.run();
        harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
        harness.event(egui::Event::Text(byte.to_string()));
        harness.key_press(egui::Key::Enter);
        harness.run();
    }
    let new = picked.map(linear_of_srgb_byte);
    let params = &harness.state().scene.model_files[0].params;
    for (c, expected) in ["r", "g", "b"].into_iter().zip(new) {
        let value = params[&format!("diffuse_color_{c}")];
        // The picker holds the colour in f32 through HSV: a few 1e-4 off.
        assert!(
            (value - expected).abs() <= 1e-3,
            "diffuse_color_{c} = {value}, the picked byte's linear value {expected}"
        );
    }
    // The floor's colour moves toward the picked one. The base adds colour · N·L / π · light to
    // every floor pixel, the same factor for each channel: each channel's mean goes the way the
    // colour's channel went, and the floor's green-to-red ratio rises with the colour's.
    let after = common::settled_frame(&mut harness);
    let (was, now) = (floor_channel_means(&before), floor_channel_means(&after));
    println!("floor channel means {was:.1?} -> {now:.1?}; colour {old:.3?} -> {new:.3?}");
    for k in 0..3 {
        assert!(
            (now[k] - was[k]) * (new[k] - old[k]) > 0.0,
            "channel {k}: floor mean {} -> {}, colour {} -> {}",
            was[k],
            now[k],
            old[k],
            new[k]
        );
    }
    assert!(new[1] / new[0] > old[1] / old[0]);
    assert!(
        now[1] / now[0] > was[1] / was[0],
        "the floor's G/R {} -> {}",
        was[1] / was[0],
        now[1] / now[0]
    );
}
